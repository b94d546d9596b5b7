// The deskew grid against the pose buffer's own interpolation: the same world points to well
// under a millimetre for a turning, walking robot, and the buffer's rules (no pose outside the
// odometry's span or across a gap) kept exactly.
#include "sightline/perception/deskew_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace sightline::perception {
namespace {

// A robot turning at 3 rad/s about a tilted axis while moving at 2 m/s, odometry at 100 Hz.
PoseBuffer turning_robot(double from_s, double to_s, double skip_from_s = 1e9,
                         double skip_to_s = 1e9) {
  PoseBufferOptions options;
  options.capacity = 4096;
  options.max_gap_s = 0.05;
  PoseBuffer poses(options);
  const Eigen::Vector3d axis = Eigen::Vector3d(0.1, -0.2, 1.0).normalized();
  const int steps = static_cast<int>(std::lround((to_s - from_s) / 0.01));
  for (int k = 0; k <= steps; ++k) {
    const double t = from_s + 0.01 * k;
    if (t > skip_from_s + 1e-9 && t < skip_to_s - 1e-9) continue;
    TimedPose p;
    p.time_s = t;
    p.position = Eigen::Vector3d(812.0 + 2.0 * t, -305.0 + 0.3 * std::sin(5 * t), 12.0);
    p.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(3.0 * t, axis));
    EXPECT_EQ(poses.push(p), PosePushStatus::kOk);
  }
  return poses;
}

// One point through the grid, as AccumulationWindow places it.
bool place(const DeskewGrid& grid, double t, float x, float y, float z, CloudPoint& out) {
  DeskewSegment segment;
  if (!grid.segment_at(t, segment)) return false;
  segment.to_world(t, x, y, z, out);
  return true;
}

Eigen::Vector3d exact_world(const PoseBuffer& poses, double t, const Eigen::Vector3f& local) {
  TimedPose pose;
  EXPECT_EQ(poses.query(t, pose), PoseQueryStatus::kOk);
  return pose.rotation * local.cast<double>() + pose.position;
}

TEST(DeskewGrid, MatchesTheSlerpOfThePoseBufferToATenthOfAMillimetre) {
  const PoseBuffer poses = turning_robot(10.0, 10.5);
  DeskewGrid grid;
  grid.sample(poses, 10.1, 10.2);
  EXPECT_EQ(grid.samples(), 201U);  // 0.5 ms apart
  std::mt19937 random(3);
  std::uniform_real_distribution<double> time(10.1, 10.2);
  std::uniform_real_distribution<float> coordinate(-70.0F, 70.0F);
  double worst = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const double t = i == 0 ? 10.1 : (i == 1 ? 10.2 : time(random));
    const Eigen::Vector3f local(coordinate(random), coordinate(random), coordinate(random) / 7);
    CloudPoint q;
    ASSERT_TRUE(place(grid, t, local.x(), local.y(), local.z(), q)) << "t = " << t;
    const Eigen::Vector3d want = exact_world(poses, t, local);
    worst = std::max(worst, (Eigen::Vector3d(q.x, q.y, q.z) - want).norm());
  }
  // Rounding a coordinate near 800 m to a float costs up to 3e-5 m (the stored point is a
  // float either way); the blend adds at most 3e-7 of the range, 3e-5 m at 100 m. Measured:
  // 6.2e-5 m.
  EXPECT_LT(worst, 8e-5) << worst;
}

TEST(DeskewGrid, LeavesTimesOutsideTheSampledSpanToThePoseBuffer) {
  const PoseBuffer poses = turning_robot(10.0, 10.5);
  DeskewGrid grid;
  CloudPoint q;
  EXPECT_FALSE(place(grid, 10.1, 1, 2, 3, q));  // nothing sampled yet
  grid.sample(poses, 10.1, 10.2);
  EXPECT_FALSE(place(grid, 10.0999, 1, 2, 3, q));
  EXPECT_FALSE(place(grid, 10.2001, 1, 2, 3, q));
  EXPECT_FALSE(place(grid, std::nan(""), 1, 2, 3, q));
  EXPECT_TRUE(place(grid, 10.15, 1, 2, 3, q));
}

TEST(DeskewGrid, MarksTheIntervalsWithoutPosesAtTheSpansEndsAndInAGap) {
  // Odometry from 10.05 s, with a gap from 10.12 s to 10.18 s (longer than max_gap_s).
  const PoseBuffer poses = turning_robot(10.05, 10.5, 10.12, 10.18);
  DeskewGrid grid;
  grid.sample(poses, 10.0, 10.2);
  CloudPoint q;
  int placed = 0;
  int buffer_placed = 0;
  for (int i = 0; i <= 2000; ++i) {
    const double t = 10.0 + i * 1e-4;
    TimedPose pose;
    const bool buffer_has_pose = poses.query(t, pose) == PoseQueryStatus::kOk;
    const bool grid_placed = place(grid, t, 1, 2, 3, q);
    // The grid never places a point the buffer would refuse; next to a refused time it may
    // leave one to the buffer.
    if (grid_placed) {
      EXPECT_TRUE(buffer_has_pose) << "t = " << t;
    }
    placed += grid_placed;
    buffer_placed += buffer_has_pose;
  }
  // Odometry covers 10.05-10.12 s and 10.18-10.2 s: 902 of the times (give or take the
  // rounding of a time at an edge). At each of the three edges the grid leaves at most one
  // interval (10 times) to the buffer.
  EXPECT_NEAR(buffer_placed, 902, 2);
  EXPECT_GE(placed, buffer_placed - 30);
}

TEST(DeskewGrid, ALongScanWidensTheSpacingWithinItsCapacity) {
  const PoseBuffer poses = turning_robot(10.0, 12.0);
  DeskewGrid grid(64);
  grid.sample(poses, 10.0, 11.5);
  EXPECT_EQ(grid.samples(), 64U);
  CloudPoint q;
  ASSERT_TRUE(place(grid, 11.5, 1, 0, 0, q));
  const Eigen::Vector3d want = exact_world(poses, 11.5, Eigen::Vector3f(1, 0, 0));
  EXPECT_NEAR(q.x, want.x(), 1e-4);
  EXPECT_NEAR(q.y, want.y(), 1e-4);
  grid.sample(poses, 10.3, 10.3);  // one instant: nothing to blend
  EXPECT_EQ(grid.samples(), 0U);
  EXPECT_FALSE(place(grid, 10.3, 1, 0, 0, q));
}

}  // namespace
}  // namespace sightline::perception
