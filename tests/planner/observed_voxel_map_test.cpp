#include "sightline/planner/observed_voxel_map.hpp"

#include <gtest/gtest.h>

namespace sightline::planner {
namespace {

TEST(ObservedVoxelMap, KeysFloorTowardNegativeInfinity) {
  ObservedVoxelMap map({0.2, 64, 0.125});
  EXPECT_EQ(map.key_of({0.0, 0.19, -0.01}), (VoxelKey{0, 0, -1}));
  EXPECT_EQ(map.key_of({-0.2, 0.2, -0.21}), (VoxelKey{-1, 1, -2}));
  EXPECT_TRUE(map.center_of({-1, 1, -2}).isApprox(Eigen::Vector3d(-0.1, 0.3, -0.3)));
}

TEST(ObservedVoxelMap, MarksAndKeepsTheLatestTime) {
  ObservedVoxelMap map({0.5, 64, 0.125});
  const VoxelKey k{3, -4, 5};
  EXPECT_FALSE(map.observed(k));
  map.mark(k, 2.0);
  map.mark(k, 1.0);  // an older observation does not make it older
  double t = 0.0;
  ASSERT_TRUE(map.last_observed_s(k, t));
  EXPECT_DOUBLE_EQ(t, 2.0);
  EXPECT_EQ(map.size(), 1U);
  EXPECT_EQ(map.counters().inserts, 1U);
  EXPECT_EQ(map.counters().marks, 2U);
}

TEST(ObservedVoxelMap, EvictsTheOldestWhenFullAndCountsIt) {
  ObservedVoxelMap map({1.0, 16, 0.25});
  for (int i = 0; i < 16; ++i) map.mark({i, 0, 0}, 100.0 + i);
  EXPECT_EQ(map.size(), 16U);
  EXPECT_EQ(map.counters().evictions, 0U);
  map.mark({99, 0, 0}, 200.0);  // full: the oldest quarter (4 voxels) goes
  EXPECT_EQ(map.counters().eviction_passes, 1U);
  EXPECT_EQ(map.counters().evictions, 4U);
  EXPECT_EQ(map.size(), 13U);
  for (int i = 0; i < 4; ++i) EXPECT_FALSE(map.observed({i, 0, 0})) << i;
  for (int i = 4; i < 16; ++i) EXPECT_TRUE(map.observed({i, 0, 0})) << i;
  EXPECT_TRUE(map.observed({99, 0, 0}));
}

TEST(ObservedVoxelMap, EvictionWithEqualTimesStillDropsOnlyTheFraction) {
  ObservedVoxelMap map({1.0, 16, 0.25});
  for (int i = 0; i < 16; ++i) map.mark({i, 1, 0}, 5.0);  // one capture filled it
  map.mark({0, 2, 0}, 6.0);
  EXPECT_EQ(map.counters().evictions, 4U);
  EXPECT_EQ(map.size(), 13U);
}

TEST(ObservedVoxelMap, RayMarksUpToTheSurfaceAndNoFarther) {
  ObservedVoxelMap map({0.5, 1024, 0.125});
  map.mark_ray({0.25, 0.25, 0.25}, {1, 0, 0}, 3.0, 1.0);  // surface at x = 3.25
  for (int x = 0; x <= 6; ++x) EXPECT_TRUE(map.observed({x, 0, 0})) << x;
  EXPECT_FALSE(map.observed({8, 0, 0}));
  EXPECT_FALSE(map.observed({0, 1, 0}));
}

TEST(ObservedVoxelMap, KeepsTheFinestViewOfEachVoxel) {
  ObservedVoxelMap map({0.5, 1024, 0.125});
  // Magnification 4: the ray enters the voxel x = 3.0 .. 3.5 m at 2.75 m from its origin, so
  // the voxel is resolved as from 2.75 / 4 = 0.6875 m at the widest zoom.
  map.mark_ray({0.25, 0.25, 0.25}, {1, 0, 0}, 3.0, 1.0, 2.0, 4.0);
  const VoxelKey far = map.key_of({3.25, 0.25, 0.25});
  EXPECT_TRUE(map.observed_within(far, 0.7));
  EXPECT_FALSE(map.observed_within(far, 0.68));
  map.mark(far, 2.0, 2.0);  // a coarser later view does not make it coarser
  EXPECT_TRUE(map.observed_within(far, 0.7));
  map.mark(far, 3.0, 0.5);
  EXPECT_TRUE(map.observed_within(far, 0.6));
  EXPECT_FALSE(map.observed_within(map.key_of({9.0, 0.25, 0.25}), 100.0));
  // The box test applies the same bound to every voxel it looks at.
  const Eigen::Vector3d eye(0.25, 0.25, 0.25);
  EXPECT_EQ(map.visible_coverage(eye, {3.5, 0.25, 0.25}, {0.4, 0.4, 0.4}, 0.6).unobserved, 0);
  EXPECT_EQ(map.visible_coverage(eye, {3.5, 0.25, 0.25}, {0.4, 0.4, 0.4}, 0.4).unobserved, 1);
}

TEST(ObservedVoxelMap, BoxCoverageCountsUnseenVoxels) {
  ObservedVoxelMap map({1.0, 1024, 0.125});
  // A 2 x 2 x 2 m box at the origin spans voxels -1..1 on each axis: 27 samples.
  BoxCoverage c = map.coverage({0, 0, 0}, {2, 2, 2});
  EXPECT_EQ(c.voxels, 27);
  EXPECT_EQ(c.unobserved, 27);
  map.mark({0, 0, 0}, 1.0);
  map.mark({1, 1, 1}, 1.0);
  c = map.coverage({0, 0, 0}, {2, 2, 2});
  EXPECT_EQ(c.unobserved, 25);
  // A huge box is sampled, not enumerated: at most 33 per axis.
  EXPECT_LE(map.coverage({0, 0, 0}, {500, 500, 500}).voxels, 33 * 33 * 33);
}

}  // namespace
}  // namespace sightline::planner
