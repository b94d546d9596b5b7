// The cluster filters on small constructed clusters with known answers: the paper's bounds, the
// range-scaled point and volume minima, the normal-spread ceiling, the mean-intensity floor, the
// height limit, the thickness floor and the tall-and-smooth test, each off with the paper's values.
// Plus the statistics ClusterAnalyzer derives for them.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "sightline/perception/cluster_analyzer.hpp"
#include "sightline/perception/index_list.hpp"
#include "sightline/perception/range_image.hpp"

namespace sightline::perception {
namespace {

// The paper's Table 1 filters (config/table1.yaml): the additions off.
FilterOptions table1() {
  FilterOptions o;
  o.volume_min_m3 = 0.01;
  o.volume_max_m3 = 0.8;
  o.points_min = 50;
  o.points_max = 5000;
  o.normal_std_min = 0.01;
  o.points_full_range_m = 0.0;
  o.points_min_far = 0;
  o.volume_full_range_m = 0.0;
  o.normal_std_max = 1.0;
  o.intensity_mean_min = 0.0;
  o.height_max_m = 0.0;
  o.thickness_ratio_min = 0.0;
  o.tall_height_m = 0.0;
  return o;
}

// A cluster that passes the paper's filters: 200 points, 0.05 m^3, normals spread 0.5,
// mean intensity 40, 0.4 m tall, solid (thickness ratio 0.4), 4 m away.
Cluster object_like() {
  Cluster c;
  c.moments.points = 200;
  c.volume_m3 = 0.05F;
  c.normal_std = 0.5F;
  c.mean_intensity = 40.0F;
  c.extent_world = Eigen::Vector3f(0.4F, 0.3F, 0.4F);
  c.thickness_ratio = 0.4F;
  c.range_m = 4.0F;
  return c;
}

TEST(ClusterFilters, PaperBoundsInOrderPointsVolumeNormals) {
  const FilterOptions paper = table1();
  Cluster c = object_like();
  EXPECT_EQ(apply_filters(paper, c), RejectedBy::kNone);
  c.moments.points = 49;
  c.volume_m3 = 0.001F;  // fails volume too, but points are checked first
  EXPECT_EQ(apply_filters(paper, c), RejectedBy::kPoints);
  c.moments.points = 5001;
  EXPECT_EQ(apply_filters(paper, c), RejectedBy::kPoints);
  c.moments.points = 50;
  EXPECT_EQ(apply_filters(paper, c), RejectedBy::kVolume);
  c.volume_m3 = 0.81F;
  EXPECT_EQ(apply_filters(paper, c), RejectedBy::kVolume);
  c.volume_m3 = 0.05F;
  c.normal_std = 0.01F;  // not above sigma
  EXPECT_EQ(apply_filters(paper, c), RejectedBy::kNormals);
}

TEST(ClusterFilters, PaperValuesLeaveTheAdditionsOff) {
  const FilterOptions paper = table1();
  Cluster c = object_like();
  c.range_m = 50.0F;  // no range scaling: 50 points still needed ...
  c.moments.points = 49;
  EXPECT_EQ(apply_filters(paper, c), RejectedBy::kPoints);
  c.moments.points = 60;
  c.normal_std = 1.0F;        // ... no ceiling on the normal spread
  c.mean_intensity = 26.0F;   // ... no mean-intensity floor
  c.extent_world.z() = 2.5F;  // ... no height limit
  EXPECT_EQ(apply_filters(paper, c), RejectedBy::kNone);
  EXPECT_EQ(points_min_at(paper, 1000.0), 50U);
  EXPECT_DOUBLE_EQ(volume_min_at(paper, 1000.0), 0.01);
}

TEST(ClusterFilters, PointMinimumFallsWithRangeSquaredDownToTheFloor) {
  FilterOptions o = table1();
  o.points_min = 50;
  o.points_full_range_m = 3.0;
  o.points_min_far = 10;
  EXPECT_EQ(points_min_at(o, 1.0), 50U);  // nearer than the full range: n_min
  EXPECT_EQ(points_min_at(o, 3.0), 50U);
  EXPECT_EQ(points_min_at(o, 6.0), 13U);   // 50 * (3/6)^2 = 12.5, rounded up
  EXPECT_EQ(points_min_at(o, 5.0), 18U);   // 50 * 0.36 = 18
  EXPECT_EQ(points_min_at(o, 20.0), 10U);  // 50 * 0.0225 = 1.1: the floor
  Cluster c = object_like();
  c.range_m = 6.0F;
  c.moments.points = 13;
  EXPECT_EQ(apply_filters(o, c), RejectedBy::kNone);
  c.moments.points = 12;
  EXPECT_EQ(apply_filters(o, c), RejectedBy::kPoints);
  c.range_m = 2.0F;
  c.moments.points = 49;
  EXPECT_EQ(apply_filters(o, c), RejectedBy::kPoints);
}

TEST(ClusterFilters, VolumeMinimumFallsWithRangeSquaredDownToTheFloor) {
  FilterOptions o = table1();
  o.volume_min_m3 = 0.001;
  o.volume_full_range_m = 5.0;
  o.volume_min_far_m3 = 0.0005;
  EXPECT_DOUBLE_EQ(volume_min_at(o, 2.0), 0.001);  // nearer than the full range: V_min
  EXPECT_DOUBLE_EQ(volume_min_at(o, 5.0), 0.001);
  EXPECT_NEAR(volume_min_at(o, 6.0), 0.001 * 25.0 / 36.0, 1e-12);
  EXPECT_DOUBLE_EQ(volume_min_at(o, 10.0), 0.0005);  // 0.00025: the floor
  // A rope coil's slice 7 m away passes; the same box 3 m away is a speck of rock.
  Cluster c = object_like();
  c.moments.points = 60;
  c.volume_m3 = 0.0006F;
  c.range_m = 7.0F;
  EXPECT_EQ(apply_filters(o, c), RejectedBy::kNone);
  c.volume_m3 = 0.0004F;
  EXPECT_EQ(apply_filters(o, c), RejectedBy::kVolume);
  c.volume_m3 = 0.0006F;
  c.range_m = 3.0F;
  EXPECT_EQ(apply_filters(o, c), RejectedBy::kVolume);
}

TEST(ClusterFilters, NormalSpreadCeilingMeanIntensityFloorAndHeightLimit) {
  FilterOptions o = table1();
  o.normal_std_max = 0.999;
  o.intensity_mean_min = 30.0;
  o.height_max_m = 1.3;
  Cluster c = object_like();
  EXPECT_EQ(apply_filters(o, c), RejectedBy::kNone);
  c.normal_std = 1.0F;  // no normals at all: a one-pixel sliver
  EXPECT_EQ(apply_filters(o, c), RejectedBy::kNormals);
  c.normal_std = 0.99F;
  EXPECT_EQ(apply_filters(o, c), RejectedBy::kNone);
  c.mean_intensity = 29.9F;  // a dim wall patch just above I_min
  EXPECT_EQ(apply_filters(o, c), RejectedBy::kNormals);
  c.mean_intensity = 30.0F;
  c.extent_world.z() = 1.31F;  // a door frame, floor to head height
  EXPECT_EQ(apply_filters(o, c), RejectedBy::kVolume);
  c.extent_world.z() = 1.3F;
  EXPECT_EQ(apply_filters(o, c), RejectedBy::kNone);
}

// A strip of an urban door leaf as the robot passes it a metre or two away.
Cluster door_strip(std::uint32_t points, const Eigen::Vector3f& extent, float thickness_ratio,
                   float range_m) {
  Cluster door = object_like();
  door.moments.points = points;
  door.extent_world = extent;
  door.thickness_ratio = thickness_ratio;
  door.range_m = range_m;
  return door;
}

TEST(ClusterFilters, ThicknessFloorRejectsADoorLeafAndKeepsSolidObjects) {
  // The strip of an urban door leaf below its window as the robot passes it 1.5 m away: as
  // bright, spread and large as an object (replay: I 46, normal spread 0.32, 0.01 m^3), under
  // 1.3 m, but a plane.
  Cluster door = door_strip(3000, Eigen::Vector3f(0.31F, 0.04F, 0.97F), 0.04F, 1.5F);
  const FilterOptions tuned;
  EXPECT_EQ(apply_filters(tuned, door), RejectedBy::kVolume);
  EXPECT_EQ(apply_filters(table1(), door), RejectedBy::kNone);  // the paper has no such test
  door.thickness_ratio = 0.061F;                                // just above the floor: kept
  EXPECT_EQ(apply_filters(tuned, door), RejectedBy::kNone);
  Cluster rope = object_like();  // a rope coil's top seen at a low angle: thin but not flat
  rope.thickness_ratio = 0.12F;
  EXPECT_EQ(apply_filters(tuned, rope), RejectedBy::kNone);
}

TEST(ClusterFilters, ATallSmoothClusterIsAStructureATallRoughOneIsKept) {
  // A door leaf's edge strip passed 1.6 m away on urban-2 (replay at 270 x 1800): solid enough
  // for the thickness floor, bright, 0.93 m tall, but smooth.
  Cluster door = door_strip(4756, Eigen::Vector3f(0.32F, 0.08F, 0.93F), 0.2F, 1.6F);
  door.normal_std = 0.40F;
  door.mean_intensity = 47.0F;
  const FilterOptions tuned;
  EXPECT_EQ(apply_filters(tuned, door), RejectedBy::kNormals);
  EXPECT_EQ(apply_filters(table1(), door), RejectedBy::kNone);  // the paper has no such test
  door.normal_std = 0.46F;                                      // rough enough: kept
  EXPECT_EQ(apply_filters(tuned, door), RejectedBy::kNone);
  Cluster survivor = door;  // a sitting survivor: as tall, but rough
  survivor.normal_std = 0.62F;
  EXPECT_EQ(apply_filters(tuned, survivor), RejectedBy::kNone);
  Cluster backpack = door;  // as smooth, but under the height: not a structure by this test
  backpack.normal_std = 0.40F;
  backpack.extent_world.z() = 0.5F;
  EXPECT_EQ(apply_filters(tuned, backpack), RejectedBy::kNone);
  FilterOptions off = tuned;
  off.tall_height_m = 0.0;
  EXPECT_EQ(apply_filters(off, door), RejectedBy::kNone);
}

// A tiny image: a flat square patch (cluster 1) and a thick cross of three segments (cluster
// 2); the analyzer's thickness ratio, height and intensity are what the geometry says.
TEST(ClusterFilters, TunedDefaultsKeepAFarHelmetAndRejectADimWallPatch) {
  const FilterOptions tuned;
  Cluster helmet = object_like();  // 6 m away: 15 pixels, 0.002 m^3, bright
  helmet.range_m = 6.0F;
  helmet.moments.points = 15;
  helmet.volume_m3 = 0.002F;
  helmet.mean_intensity = 60.0F;
  EXPECT_EQ(apply_filters(tuned, helmet), RejectedBy::kNone);
  EXPECT_EQ(apply_filters(table1(), helmet), RejectedBy::kPoints);
  Cluster wall = object_like();  // 2 cm thick concrete patch, normals spread by range noise
  wall.moments.points = 800;
  wall.volume_m3 = 0.02F;
  wall.normal_std = 0.15F;
  wall.mean_intensity = 27.0F;
  EXPECT_EQ(apply_filters(tuned, wall), RejectedBy::kNormals);
  EXPECT_EQ(apply_filters(table1(), wall), RejectedBy::kNone);
}

TEST(ClusterFilters, AnalyzerDerivesHeightIntensityAndThickness) {
  ProjectionOptions projection;
  projection.rows = 4;
  projection.cols = 8;
  RangeImage image(projection);
  std::vector<std::int32_t> labels(image.pixels(), 0);
  std::vector<Eigen::Vector3f> normals(image.pixels(), Eigen::Vector3f::Zero());
  // Cluster 1: 4 x 4 points on the plane x = 5, 0.1 m apart, intensity 30.
  for (int r = 0; r < 4; ++r) {
    for (int k = 0; k < 4; ++k) {
      const int p = image.at(r, k);
      image.range[p] = 5.0F;
      image.xyz[p] = Eigen::Vector3f(5.0F, 0.1F * k, 0.1F * r);
      image.intensity[p] = 30.0F;
      normals[p] = Eigen::Vector3f(-1.0F, 0.0F, 0.0F);
      labels[p] = 1;
    }
  }
  // Cluster 2: points on the three axes through (3, 0, 0), +-0.2 m: as thick as it is wide.
  const Eigen::Vector3f centre(3.0F, 0.0F, 0.0F);
  const Eigen::Vector3f offsets[] = {{0.2F, 0, 0},  {-0.2F, 0, 0}, {0, 0.2F, 0},
                                     {0, -0.2F, 0}, {0, 0, 0.2F},  {0, 0, -0.2F}};
  for (int i = 0; i < 6; ++i) {
    const int p = image.at(i / 4, 4 + i % 4);
    image.xyz[p] = centre + offsets[i];
    image.range[p] = image.xyz[p].norm();
    image.intensity[p] = 60.0F;
    labels[p] = 2;
  }
  LabelOptions label;
  label.max_clusters = 4;
  FilterOptions filters = table1();
  filters.points_min = 1;
  filters.volume_min_m3 = 0.0;
  ClusterAnalyzer analyzer(label, filters);
  std::vector<Cluster> clusters(4);
  const std::vector<std::int32_t> seeds = {0, 4};
  std::vector<std::int32_t> labelled(labels.size());
  labelled.resize(list_indices_above(labels.data(), labels.size(), 0, 0, labelled.data()));
  analyzer.analyze(image, labels, labelled, normals, seeds, 2, Eigen::Isometry3f::Identity(),
                   clusters);

  EXPECT_EQ(clusters[0].moments.points, 16U);
  EXPECT_NEAR(clusters[0].extent_world.z(), 0.3F, 1e-5F);
  EXPECT_NEAR(clusters[0].mean_intensity, 30.0F, 1e-5F);
  EXPECT_NEAR(clusters[0].thickness_ratio, 0.0F, 1e-3F);  // a plane
  EXPECT_NEAR(clusters[0].normal_std, 0.0F, 1e-5F);
  EXPECT_EQ(clusters[0].rejected_by, RejectedBy::kNormals);  // flat: no normal spread

  EXPECT_EQ(clusters[1].moments.points, 6U);
  EXPECT_NEAR(clusters[1].extent_world.z(), 0.4F, 1e-5F);
  EXPECT_NEAR(clusters[1].thickness_ratio, 1.0F, 1e-3F);  // equal eigenvalues
  EXPECT_NEAR(clusters[1].normal_std, 1.0F, 1e-5F);       // no normals
  EXPECT_EQ(clusters[1].rejected_by, RejectedBy::kNone);  // the paper has no ceiling
}

}  // namespace
}  // namespace sightline::perception
