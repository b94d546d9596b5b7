#include "sightline/perception/projection.hpp"

#include <algorithm>
#include <cmath>

#include "sightline/perception/fast_math.hpp"

namespace sightline::perception {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
}  // namespace

Projector::Projector(const ProjectionOptions& options) : options_(options) {
  const double span = (options.elevation_max_deg - options.elevation_min_deg) * kDegToRad;
  row_step_rad_ = span / options.rows;
  col_step_rad_ = 2.0 * kPi / options.cols;
  rows_per_rad_ = static_cast<float>(options.rows / span);
  cols_per_rad_ = static_cast<float>(options.cols / (2.0 * kPi));
  elevation_min_rad_ = static_cast<float>(options.elevation_min_deg * kDegToRad);
}

double Projector::elevation_of_row_rad(int row) const {
  return options_.elevation_min_deg * kDegToRad + (row + 0.5) * row_step_rad_;
}

double Projector::azimuth_of_col_rad(int col) const {
  return (col + 0.5) * col_step_rad_;
}

ProjectionCounters Projector::project(std::span<const CloudPoint> cloud, RangeImage& image) const {
  std::fill(image.range.begin(), image.range.end(), 0.0F);
  std::fill(image.index.begin(), image.index.end(), -1);
  std::fill(image.filled.begin(), image.filled.end(), std::uint8_t{0});

  ProjectionCounters counters;
  const float min_r2 = static_cast<float>(options_.min_range_m * options_.min_range_m);
  const float max_r2 = static_cast<float>(options_.max_range_m * options_.max_range_m);
  const int rows = image.rows;
  const int cols = image.cols;
  const float two_pi = static_cast<float>(2.0 * kPi);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const CloudPoint& p = cloud[i];
    const float xy2 = p.x * p.x + p.y * p.y;
    const float r2 = xy2 + p.z * p.z;
    if (r2 < min_r2 || r2 > max_r2) {
      ++counters.outside_range;
      continue;
    }
    const float elevation = fast_atan2(p.z, std::sqrt(xy2));
    const int row = static_cast<int>(std::floor((elevation - elevation_min_rad_) * rows_per_rad_));
    if (row < 0 || row >= rows) {
      ++counters.outside_elevation;
      continue;
    }
    float azimuth = fast_atan2(-p.y, p.x);  // clockwise from x, as the sensor counts
    if (azimuth < 0.0F) azimuth += two_pi;
    int col = static_cast<int>(azimuth * cols_per_rad_);
    if (col >= cols) col -= cols;
    const int pixel = row * cols + col;
    const float r = std::sqrt(r2);
    ++counters.projected;
    const float current = image.range[pixel];
    if (current == 0.0F || r < current) {
      if (current == 0.0F) ++counters.occupied_pixels;
      image.range[pixel] = r;
      image.intensity[pixel] = p.intensity;
      image.xyz[pixel] = Eigen::Vector3f(p.x, p.y, p.z);
      image.index[pixel] = static_cast<std::int32_t>(i);
    }
  }
  return counters;
}

}  // namespace sightline::perception
