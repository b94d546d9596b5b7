// Algorithm 1 on constructed scenes with known answers.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "perception/test_scene.hpp"
#include "sightline/perception/ground_remover.hpp"
#include "sightline/perception/image_labeler.hpp"

namespace sightline::perception {
namespace {

struct Labelled {
  RangeImage image{ProjectionOptions{}};
  std::vector<int> surface;  // per pixel
  std::vector<std::int32_t> labels;
  LabelCounters counters;
};

Labelled label_scene(const test::Scene& scene, SegmentationMode mode) {
  const ProjectionOptions o;
  Labelled out;
  std::vector<int> truth;
  const Cloud cloud = test::cast(scene, o, truth);
  Projector(o).project(cloud.view(), out.image);
  out.surface = test::pixel_truth(out.image, truth);
  out.labels.resize(out.image.pixels());
  GroundRemover(o, GroundOptions{}).remove(out.image, Eigen::Vector3f::UnitZ(), out.labels);
  LabelOptions lo;
  lo.mode = mode;
  out.counters = ImageLabeler(o, lo).label(out.image, out.labels);
  return out;
}

// Cluster ids covering the pixels of one surface, with their pixel counts.
std::map<std::int32_t, int> ids_on(const Labelled& l, int surface) {
  std::map<std::int32_t, int> ids;
  for (std::size_t p = 0; p < l.labels.size(); ++p) {
    if (l.surface[p] == surface && l.labels[p] > 0) ++ids[l.labels[p]];
  }
  return ids;
}

int pixels_of(const Labelled& l, int surface) {
  int n = 0;
  for (const int s : l.surface) n += s == surface;
  return n;
}

test::Scene floor_scene() {
  test::Scene scene;
  scene.planes.push_back({Eigen::Vector3d(0, 0, -0.6), Eigen::Vector3d(0, 0, 1), 20.0F, 1});
  return scene;
}

TEST(Labeling, ABoxOnAPlaneIsOneCluster) {
  test::Scene scene = floor_scene();
  // Its top above the sensor: a top seen at a grazing angle (beta < beta_min between rows) is
  // cut off by the depth criterion itself, as in the paper; that is not what this tests.
  scene.boxes.push_back({Eigen::Vector3d(2.0, 1.0, -0.6), Eigen::Vector3d(2.5, 1.5, 0.1), 90});
  const Labelled l = label_scene(scene, SegmentationMode::kDepth);
  const auto ids = ids_on(l, 100);
  ASSERT_FALSE(ids.empty());
  const int box = pixels_of(l, 100);
  // The largest cluster on the box holds nearly all of it and nothing else big exists.
  int best = 0;
  std::int32_t best_id = 0;
  for (const auto& [id, n] : ids) {
    if (n > best) best = n, best_id = id;
  }
  EXPECT_GE(best, 0.95 * box);
  std::map<std::int32_t, int> sizes;
  for (const std::int32_t id : l.labels) {
    if (id > 0) ++sizes[id];
  }
  int big = 0;
  for (const auto& [id, n] : sizes) big += n >= 50;
  EXPECT_EQ(big, 1);
  EXPECT_LE(sizes[best_id], box + box / 20);  // the floor did not join the box
}

TEST(Labeling, TwoBoxesThirtyCentimetresApartStaySeparateInDepthMode) {
  test::Scene scene = floor_scene();
  scene.planes.push_back({Eigen::Vector3d(6, 0, 0), Eigen::Vector3d(-1, 0, 0), 20.0F, 2});
  scene.boxes.push_back({Eigen::Vector3d(3.0, -0.4, -0.6), Eigen::Vector3d(3.4, 0.0, 0.1), 90});
  scene.boxes.push_back({Eigen::Vector3d(3.0, 0.3, -0.6), Eigen::Vector3d(3.4, 0.7, 0.1), 90});
  const Labelled l = label_scene(scene, SegmentationMode::kDepth);
  const auto a = ids_on(l, 100);
  const auto b = ids_on(l, 101);
  const auto wall = ids_on(l, 2);
  // No cluster holds pixels of both boxes (a side face seen at a grazing angle may form its own
  // small cluster: that is the depth criterion working, not a merge), nor of a box and the wall.
  for (const auto& [id, n] : a) {
    EXPECT_EQ(b.count(id), 0U) << "cluster " << id << " spans both boxes";
    EXPECT_EQ(wall.count(id), 0U);
  }
  for (const auto& [id, n] : b) EXPECT_EQ(wall.count(id), 0U);
  const auto largest = [](const std::map<std::int32_t, int>& ids) {
    int best = 0;
    for (const auto& [id, n] : ids) best = std::max(best, n);
    return best;
  };
  EXPECT_GE(largest(a), pixels_of(l, 100) * 9 / 10);
  EXPECT_GE(largest(b), pixels_of(l, 101) * 3 / 4);
}

TEST(Labeling, ABrightPatchOnADarkWallSeparatesOnlyWithIntensity) {
  test::Scene scene;
  scene.planes.push_back({Eigen::Vector3d(4, 0, 0), Eigen::Vector3d(-1, 0, 0), 40.0F, 2});
  // A 2 mm thick retro-reflective patch: no depth edge at all.
  scene.boxes.push_back({Eigen::Vector3d(3.998, -0.3, -0.3), Eigen::Vector3d(4.0, 0.3, 0.3), 150});
  const Labelled depth = label_scene(scene, SegmentationMode::kDepth);
  const Labelled both = label_scene(scene, SegmentationMode::kDepthIntensity);
  const auto patch_depth = ids_on(depth, 100);
  ASSERT_EQ(patch_depth.size(), 1U);
  EXPECT_EQ(ids_on(depth, 2).count(patch_depth.begin()->first), 1U);  // one with the wall
  const auto patch_both = ids_on(both, 100);
  ASSERT_EQ(patch_both.size(), 1U);
  EXPECT_EQ(ids_on(both, 2).count(patch_both.begin()->first), 0U);  // its own cluster
  EXPECT_GE(patch_both.begin()->second, pixels_of(both, 100) * 9 / 10);
}

TEST(Labeling, DarkPixelsBecomeBackgroundWithIntensity) {
  test::Scene scene;
  scene.planes.push_back({Eigen::Vector3d(4, 0, 0), Eigen::Vector3d(-1, 0, 0), 10.0F, 2});
  const Labelled l = label_scene(scene, SegmentationMode::kDepthIntensity);
  EXPECT_EQ(l.counters.clusters, 0U);
  EXPECT_EQ(l.counters.background, static_cast<std::uint32_t>(pixels_of(l, 2)));
}

TEST(Labeling, ColumnWrapJoinsAClusterSplitAtZeroDegrees) {
  test::Scene scene = floor_scene();
  // Straddles azimuth 0 (the +x axis): columns near 0 and near 1199.
  scene.boxes.push_back({Eigen::Vector3d(3.0, -0.3, -0.6), Eigen::Vector3d(3.4, 0.3, 0.1), 90});
  const Labelled l = label_scene(scene, SegmentationMode::kDepth);
  const auto ids = ids_on(l, 100);
  ASSERT_EQ(ids.size(), 1U);
  bool first_col = false, last_col = false;
  for (int row = 0; row < l.image.rows; ++row) {
    first_col |= l.surface[l.image.at(row, 0)] == 100;
    last_col |= l.surface[l.image.at(row, l.image.cols - 1)] == 100;
  }
  EXPECT_TRUE(first_col && last_col);  // the box really is split by the seam
}

}  // namespace
}  // namespace sightline::perception
