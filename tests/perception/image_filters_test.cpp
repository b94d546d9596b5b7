// Projection, row fill, masked smoothing and normals on constructed clouds and images.
#include "sightline/perception/image_filters.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "perception/test_scene.hpp"
#include "sightline/perception/projection.hpp"

namespace sightline::perception {
namespace {

ProjectionOptions small_image() {
  ProjectionOptions o;
  o.rows = 30;
  o.cols = 120;
  o.elevation_min_deg = -15.0;
  o.elevation_max_deg = 15.0;
  return o;
}

TEST(Projection, KeepsTheNearestReturnAndMapsAzimuthClockwise) {
  const ProjectionOptions o = small_image();
  RangeImage image(o);
  Cloud cloud(4);
  // Same direction (azimuth 90 deg clockwise = -y), two ranges; far one first.
  cloud.points[0] = {0.0F, -8.0F, 0.05F, 10.0F};
  cloud.points[1] = {0.0F, -4.0F, 0.025F, 20.0F};
  cloud.points[2] = {0.0F, 0.1F, 0.0F, 5.0F};  // closer than min range: dropped
  cloud.points[3] = {1.0F, 0.0F, 5.0F, 5.0F};  // 79 deg up: outside the image
  cloud.size = 4;
  const ProjectionCounters c = Projector(o).project(cloud.view(), image);
  EXPECT_EQ(c.projected, 2U);
  EXPECT_EQ(c.outside_range, 1U);
  EXPECT_EQ(c.outside_elevation, 1U);
  EXPECT_EQ(c.occupied_pixels, 1U);
  const int pixel = image.at(15, 30);  // elevation ~0.36 deg -> row 15; 90 deg -> col 30
  EXPECT_NEAR(image.range[pixel], 4.0, 1e-3);
  EXPECT_EQ(image.intensity[pixel], 20.0F);
  EXPECT_EQ(image.index[pixel], 1);
}

// No points at all (a cloud of capacity 0 has no storage): every pixel empty, with zeros.
// The empty cloud after a full one: every pixel the last image held is cleared.
TEST(Projection, AnEmptyCloudGivesAnEmptyImage) {
  const ProjectionOptions o = small_image();
  RangeImage image(o);
  Projector projector(o);
  test::Scene scene;
  scene.planes.push_back({Eigen::Vector3d(0, 0, -1.0), Eigen::Vector3d(0, 0, 1), 30.0F, 1});
  std::vector<int> truth;
  projector.project(test::cast(scene, o, truth).view(), image);
  ASSERT_GT(projector.project(test::cast(scene, o, truth).view(), image).occupied_pixels, 500U);
  const Cloud cloud(0);
  const ProjectionCounters c = projector.project(cloud.view(), image);
  EXPECT_EQ(c.projected, 0U);
  EXPECT_EQ(c.occupied_pixels, 0U);
  for (std::size_t p = 0; p < image.pixels(); ++p) {
    ASSERT_EQ(image.range[p], 0.0F);
    ASSERT_EQ(image.index[p], -1);
    ASSERT_EQ(image.xyz[p], Eigen::Vector3f::Zero());
    ASSERT_EQ(image.intensity[p], 0.0F);
  }
}

// Every pixel of the default 180 x 1200 image, probed at 0.01 of a pixel inside each of its four
// edges in turn, from 7 m away: each probe must land in its own pixel (the polynomial atan2 that
// bins rows and columns is accurate to < 2e-6 rad; a pixel is 5.8e-3 rad tall, 5.2e-3 wide).
TEST(Projection, PointsJustInsideEveryPixelsEdgesLandInThatPixel) {
  const ProjectionOptions o;  // the defaults: 180 x 1200 over [-30, 30] deg
  Projector projector(o);
  const int pixels = o.rows * o.cols;
  const double row_step = projector.row_step_rad();
  const double col_step = projector.col_step_rad();
  const double edge_row[4] = {-0.49, 0.49, 0.0, 0.0};
  const double edge_col[4] = {0.0, 0.0, -0.49, 0.49};
  for (int k = 0; k < 4; ++k) {
    Cloud cloud(static_cast<std::size_t>(pixels));
    for (int row = 0; row < o.rows; ++row) {
      for (int col = 0; col < o.cols; ++col) {
        const double el = projector.elevation_of_row_rad(row) + edge_row[k] * row_step;
        const double az = projector.azimuth_of_col_rad(col) + edge_col[k] * col_step;
        const double r = 7.0;  // (azimuth clockwise from x: y = -sin)
        cloud.points[cloud.size++] = {static_cast<float>(r * std::cos(el) * std::cos(az)),
                                      static_cast<float>(-r * std::cos(el) * std::sin(az)),
                                      static_cast<float>(r * std::sin(el)), 50.0F};
      }
    }
    RangeImage image(o);
    const ProjectionCounters c = projector.project(cloud.view(), image);
    EXPECT_EQ(c.projected, cloud.size) << "edge " << k;
    EXPECT_EQ(c.occupied_pixels, static_cast<std::uint32_t>(pixels)) << "edge " << k;
    int misplaced = 0;
    for (int p = 0; p < pixels; ++p) misplaced += image.index[p] != p ? 1 : 0;
    EXPECT_EQ(misplaced, 0) << "edge " << k;
  }
}

RangeImage column_image(const std::vector<float>& ranges) {
  ProjectionOptions o = small_image();
  o.rows = static_cast<int>(ranges.size());
  RangeImage image(o);
  for (int r = 0; r < o.rows; ++r) {
    const int p = image.at(r, 7);
    image.range[p] = ranges[r];
    image.intensity[p] = 10.0F * r;
    image.xyz[p] = Eigen::Vector3f(ranges[r], 0, 0);
    image.index[p] = ranges[r] > 0 ? r : -1;
  }
  return image;
}

TEST(RowFill, InterpolatesShortGapsButNotDiscontinuitiesOrLongGaps) {
  RangeImage image = column_image({5.0F, 0, 0, 5.3F, 0, 9.0F, 0, 0, 0, 0, 0, 0, 0, 9.0F});
  FillOptions fill;
  fill.max_gap_rows = 4;
  fill.max_range_ratio_jump = 0.1;
  RowFiller filler(small_image(), fill);
  EXPECT_EQ(filler.fill(image), 2U);
  EXPECT_NEAR(image.range[image.at(1, 7)], 5.1F, 1e-5);
  EXPECT_NEAR(image.range[image.at(2, 7)], 5.2F, 1e-5);
  EXPECT_NEAR(image.intensity[image.at(1, 7)], 10.0F, 1e-4);
  EXPECT_EQ(image.filled[image.at(1, 7)], 1);
  EXPECT_EQ(image.index[image.at(1, 7)], -1);
  EXPECT_EQ(image.range[image.at(4, 7)], 0.0F);  // 5.3 -> 9.0 is a depth discontinuity
  EXPECT_EQ(image.range[image.at(8, 7)], 0.0F);  // 7 empty rows > max_gap_rows
}

TEST(MaskedSmoothing, EmptyPixelsNeitherPullValuesDownNorGetFilled) {
  const ProjectionOptions o = small_image();
  RangeImage image(o);
  for (std::size_t p = 0; p < image.pixels(); ++p) {
    if (p % 3 == 0) continue;  // a third of the pixels empty
    image.range[p] = 7.0F;
    image.intensity[p] = 50.0F;
    image.xyz[p] = Eigen::Vector3f(7.0F, 0, 0);
  }
  // One spike: smoothing must spread it as a weighted mean, never below the floor value.
  const int spike = image.at(10, 10);
  image.range[spike] = 8.0F;
  image.xyz[spike] = Eigen::Vector3f(8.0F, 0, 0);
  MaskedGaussianSmoother smoother(o, SmoothOptions{true, 5, 1.0});
  smoother.smooth(image);
  for (std::size_t p = 0; p < image.pixels(); ++p) {
    if (p % 3 == 0) {
      EXPECT_EQ(image.range[p], 0.0F);
    } else {
      EXPECT_GE(image.range[p], 7.0F - 1e-5);
      EXPECT_NEAR(image.intensity[p], 50.0F, 1e-3);
    }
  }
  EXPECT_LT(image.range[spike], 8.0F);
  EXPECT_GT(image.range[image.at(10, 11)], 7.0F);
  EXPECT_NEAR(image.xyz[spike].x(), image.range[spike], 1e-4);  // xyz follows the range
}

// Every kernel size against the definition, computed directly in double: each measured pixel's
// range and intensity become the Gaussian-weighted means of the measured pixels under the kernel
// (columns wrap, rows do not), empty pixels stay empty. Covers the image's edge rows (fewer
// taps) and the interior rows (all 2r + 1 taps in one pass) of every radius.
TEST(MaskedSmoothing, EveryKernelSizeGivesTheMaskedGaussianMean) {
  const ProjectionOptions o = small_image();
  RangeImage original(o);
  for (std::size_t p = 0; p < original.pixels(); ++p) {
    if ((p * 7919) % 5 == 0) continue;  // a fifth of the pixels empty, scattered
    original.range[p] = 5.0F + static_cast<float>((p * 31) % 17) * 0.1F;
    original.intensity[p] = static_cast<float>((p * 13) % 101);
    original.xyz[p] = Eigen::Vector3f(original.range[p], 0, 0);
  }
  for (int size = 3; size <= 9; size += 2) {
    const double sigma = 0.4 * size;
    RangeImage image = original;
    MaskedGaussianSmoother(o, SmoothOptions{true, size, sigma}).smooth(image);
    const int r = size / 2;
    double worst_range = 0.0;
    double worst_intensity = 0.0;
    for (int row = 0; row < o.rows; ++row) {
      for (int col = 0; col < o.cols; ++col) {
        const int p = original.at(row, col);
        if (!original.valid(p)) {
          ASSERT_EQ(image.range[p], 0.0F) << "size " << size;
          continue;
        }
        double w_sum = 0.0;
        double r_sum = 0.0;
        double i_sum = 0.0;
        for (int dr = -r; dr <= r; ++dr) {
          if (row + dr < 0 || row + dr >= o.rows) continue;
          for (int dc = -r; dc <= r; ++dc) {
            const int q = original.at(row + dr, original.wrap_col(col + dc));
            if (!original.valid(q)) continue;
            const double w = std::exp(-0.5 * (dr * dr + dc * dc) / (sigma * sigma));
            w_sum += w;
            r_sum += w * original.range[q];
            i_sum += w * original.intensity[q];
          }
        }
        worst_range = std::max(worst_range, std::fabs(image.range[p] - r_sum / w_sum));
        worst_intensity = std::max(worst_intensity, std::fabs(image.intensity[p] - i_sum / w_sum));
      }
    }
    EXPECT_LT(worst_range, 1e-5) << "size " << size;
    EXPECT_LT(worst_intensity, 1e-4) << "size " << size;
  }
}

TEST(Normals, APlaneGivesItsNormalTowardTheSensor) {
  const ProjectionOptions o = small_image();
  test::Scene scene;
  scene.planes.push_back({Eigen::Vector3d(0, 0, -1.0), Eigen::Vector3d(0, 0, 1), 30.0F, 1});
  std::vector<int> truth;
  const Cloud cloud = test::cast(scene, o, truth);
  RangeImage image(o);
  Projector(o).project(cloud.view(), image);
  std::vector<Eigen::Vector3f> normals(image.pixels());
  NormalEstimator(o, NormalOptions{}).estimate(image, normals);
  int checked = 0;
  for (int row = 1; row < 6; ++row) {  // beyond, rows are >10% apart in range: no pairs
    for (int col = 0; col < o.cols; ++col) {
      const int p = image.at(row, col);
      if (!image.valid(p)) continue;
      EXPECT_NEAR(normals[p].z(), 1.0F, 1e-3) << row << "," << col;
      ++checked;
    }
  }
  EXPECT_GT(checked, 500);  // 5 rows x 120 columns
}

// estimate_at computes dense rows whole (vectorised) and sparse ones pixel by pixel: both give
// the whole-image estimate's bits, at every listed pixel including the wrapping columns, and
// leave the unlisted ones alone.
TEST(Normals, ListedPixelsGetTheWholeImageNormalsDenseRowsAndSparseAlike) {
  const ProjectionOptions o = small_image();
  test::Scene scene;
  scene.planes.push_back({Eigen::Vector3d(0, 0, -1.0), Eigen::Vector3d(0, 0, 1), 30.0F, 1});
  scene.planes.push_back({Eigen::Vector3d(0, 2.0, 0), Eigen::Vector3d(0, -1, 0), 20.0F, 2});
  scene.boxes.push_back({Eigen::Vector3d(2.0, -0.5, -1.0), Eigen::Vector3d(2.4, 0.2, 0.3)});
  scene.noise_m = 0.01;
  std::vector<int> truth;
  RangeImage image(o);
  Projector(o).project(test::cast(scene, o, truth).view(), image);
  const NormalEstimator estimator(o, NormalOptions{});
  std::vector<Eigen::Vector3f> expected(image.pixels());
  estimator.estimate(image, expected);

  std::vector<std::int32_t> every_valid;
  std::vector<std::int32_t> sparse;  // every seventh valid pixel: no row is dense
  for (std::int32_t p = 0; p < static_cast<std::int32_t>(image.pixels()); ++p) {
    if (!image.valid(p)) continue;
    every_valid.push_back(p);
    if (every_valid.size() % 7 == 0) sparse.push_back(p);
  }
  ASSERT_GT(every_valid.size(), image.pixels() / 2);
  const Eigen::Vector3f untouched(7.0F, 7.0F, 7.0F);
  for (const std::vector<std::int32_t>* listed : {&every_valid, &sparse}) {
    std::vector<Eigen::Vector3f> normals(image.pixels(), untouched);
    estimator.estimate_at(image, *listed, normals);
    std::size_t next = 0;
    for (std::int32_t p = 0; p < static_cast<std::int32_t>(image.pixels()); ++p) {
      const bool is_listed = next < listed->size() && (*listed)[next] == p;
      next += is_listed ? 1 : 0;
      ASSERT_EQ(normals[p], is_listed ? expected[p] : untouched)
          << "pixel " << p << (listed == &sparse ? " (sparse list)" : " (dense list)");
    }
  }
}

}  // namespace
}  // namespace sightline::perception
