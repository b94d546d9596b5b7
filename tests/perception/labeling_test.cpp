// Algorithm 1 on constructed scenes with known answers.
#include <gtest/gtest.h>

#include <deque>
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

// Algorithm 1 written plainly (seed scan in image order, each component grown by a BFS queue,
// a dark neighbour past the depth test made background on the spot): what the labeler must
// reproduce exactly, ids and counters included, however it is made faster.
LabelCounters plain_algorithm_1(const RangeImage& image, const LabelOptions& o, float row_ratio,
                                float col_ratio, std::vector<std::int32_t>& out,
                                std::vector<std::int32_t>& seed_cols) {
  LabelCounters counters;
  const int rows = image.rows;
  const int cols = image.cols;
  const bool intensity_on = o.mode != SegmentationMode::kDepth;
  const auto dark = [&](int p) {
    return !(image.intensity[p] > static_cast<float>(o.intensity_min));
  };
  std::int32_t next_id = 1;
  for (int seed = 0; seed < rows * cols; ++seed) {
    if (out[seed] != label::kNone) continue;
    if (intensity_on && dark(seed)) {
      out[seed] = label::kBackground;
      ++counters.background;
      continue;
    }
    const std::int32_t id =
        next_id <= static_cast<std::int32_t>(o.max_clusters) ? next_id : label::kOverflow;
    out[seed] = id;
    std::vector<int> component{seed};
    std::deque<int> queue{seed};
    while (!queue.empty()) {
      const int p = queue.front();
      queue.pop_front();
      const int row = p / cols;
      const int col = p % cols;
      const int right = row * cols + (col + 1) % cols;
      const int left = row * cols + (col + cols - 1) % cols;
      const std::pair<int, bool> neighbours[4] = {{right, false},
                                                  {row + 1 < rows ? p + cols : -1, true},
                                                  {left, false},
                                                  {row > 0 ? p - cols : -1, true}};
      for (const auto& [q, vertical] : neighbours) {
        if (q < 0 || out[q] != label::kNone) continue;
        const float d1 = std::max(image.range[p], image.range[q]);
        const float d2 = std::min(image.range[p], image.range[q]);
        if (!(d2 > (vertical ? row_ratio : col_ratio) * d1)) continue;
        if (intensity_on) {
          if (dark(q)) {
            out[q] = label::kBackground;
            ++counters.background;
            continue;
          }
          if (!(std::fabs(image.intensity[q] - image.intensity[p]) <
                static_cast<float>(o.intensity_jump))) {
            continue;
          }
        }
        out[q] = id;
        component.push_back(q);
        queue.push_back(q);
      }
    }
    if (component.size() < o.min_cluster_points) {
      for (const int p : component) out[p] = label::kSpeckle;
      ++counters.speckles;
    } else if (id == label::kOverflow) {
      ++counters.overflowed;
    } else {
      seed_cols.push_back(seed % cols);
      ++counters.clusters;
      ++next_id;
    }
  }
  return counters;
}

// A cluttered noisy scene whose intensities are scrambled per pixel (dark pixels inside objects,
// jumps of more than I_n between neighbours), labelled in every mode and with a cluster cap
// that overflows: the labeler and the plain algorithm agree on every pixel and every count.
TEST(Labeling, MatchesAPlainAlgorithm1PixelForPixel) {
  test::Scene scene = floor_scene();
  scene.noise_m = 0.01;
  scene.planes.push_back({Eigen::Vector3d(0, 2.5, 0), Eigen::Vector3d(0, -1, 0), 40.0F, 2});
  scene.planes.push_back({Eigen::Vector3d(0, -2.5, 0), Eigen::Vector3d(0, 1, 0), 30.0F, 3});
  for (int k = 0; k < 8; ++k) {
    const double x = -6.0 + 1.6 * k;
    scene.boxes.push_back({Eigen::Vector3d(x, 1.0 - 0.2 * k, -0.6),
                           Eigen::Vector3d(x + 0.4, 1.5 - 0.2 * k, -0.6 + 0.1 * (k + 1)),
                           static_cast<float>(20 + 20 * k)});
  }
  const ProjectionOptions o;
  std::vector<int> truth;
  const Cloud cloud = test::cast(scene, o, truth);
  RangeImage image(o);
  Projector(o).project(cloud.view(), image);
  std::uint32_t h = 2166136261U;
  for (std::size_t p = 0; p < image.pixels(); ++p) {
    h = (h ^ static_cast<std::uint32_t>(p)) * 16777619U;
    if (image.range[p] > 0.0F) image.intensity[p] += static_cast<float>(h % 71) - 30.0F;
  }
  std::vector<std::int32_t> ground(image.pixels());
  GroundRemover(o, GroundOptions{}).remove(image, Eigen::Vector3f::UnitZ(), ground);
  for (const SegmentationMode mode :
       {SegmentationMode::kDepth, SegmentationMode::kDepthIntensity, SegmentationMode::kFull}) {
    for (const std::uint32_t max_clusters : {2048U, 3U}) {
      LabelOptions lo;
      lo.mode = mode;
      lo.max_clusters = max_clusters;
      ImageLabeler labeler(o, lo);
      std::vector<std::int32_t> fast = ground;
      const LabelCounters got = labeler.label(image, fast);
      std::vector<std::int32_t> plain = ground;
      std::vector<std::int32_t> plain_seed_cols;
      const LabelCounters want = plain_algorithm_1(image, lo, labeler.row_ratio(),
                                                   labeler.col_ratio(), plain, plain_seed_cols);
      SCOPED_TRACE(testing::Message()
                   << "mode " << static_cast<int>(mode) << ", max_clusters " << max_clusters);
      ASSERT_GT(want.clusters, 2U);
      EXPECT_GT(want.speckles, 0U);
      if (mode != SegmentationMode::kDepth) {
        EXPECT_GT(want.background, 0U);
      }
      if (max_clusters == 3) {
        EXPECT_GT(want.overflowed, 0U);
      }
      EXPECT_EQ(got.clusters, want.clusters);
      EXPECT_EQ(got.background, want.background);
      EXPECT_EQ(got.speckles, want.speckles);
      EXPECT_EQ(got.overflowed, want.overflowed);
      EXPECT_TRUE(fast == plain);
      for (std::size_t i = 0; i < plain_seed_cols.size(); ++i) {
        EXPECT_EQ(labeler.seed_cols()[i], plain_seed_cols[i]) << "cluster " << i + 1;
      }
    }
  }
}

}  // namespace
}  // namespace sightline::perception
