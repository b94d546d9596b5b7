#include "sightline/perception/projection.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "sightline/perception/fast_math.hpp"

namespace sightline::perception {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
}  // namespace

Projector::Projector(const ProjectionOptions& options)
    : options_(options), keys_(static_cast<std::size_t>(options.rows) * options.cols) {
  const double span = (options.elevation_max_deg - options.elevation_min_deg) * kDegToRad;
  row_step_rad_ = span / options.rows;
  col_step_rad_ = 2.0 * kPi / options.cols;
  cols_per_rad_ = static_cast<float>(options.cols / (2.0 * kPi));
  // Row lookup by sin(elevation) (no atan per point): bins four times finer than the rows, so a
  // bin holds at most one row boundary, checked with one comparison.
  const double e0 = options.elevation_min_deg * kDegToRad;
  sin_min_ = static_cast<float>(std::sin(e0));
  const double sin_max = std::sin(e0 + span);
  const int bins = 4 * options.rows;
  bins_per_sin_ = static_cast<float>(bins / (sin_max - sin_min_));
  row_of_bin_.resize(static_cast<std::size_t>(bins) + 1);
  row_top_sin_.resize(static_cast<std::size_t>(options.rows));
  for (int row = 0; row < options.rows; ++row) {
    row_top_sin_[row] = static_cast<float>(std::sin(e0 + (row + 1) * row_step_rad_));
  }
  int row = 0;
  for (int b = 0; b <= bins; ++b) {
    const double bin_low = sin_min_ + b / static_cast<double>(bins_per_sin_);
    while (row + 1 < options.rows && row_top_sin_[row] <= bin_low) ++row;
    row_of_bin_[b] = row;
  }
}

double Projector::elevation_of_row_rad(int row) const {
  return options_.elevation_min_deg * kDegToRad + (row + 0.5) * row_step_rad_;
}

double Projector::azimuth_of_col_rad(int col) const {
  return (col + 0.5) * col_step_rad_;
}

ProjectionCounters Projector::project(std::span<const CloudPoint> cloud, RangeImage& image) {
  ProjectionCounters counters;
  const float min_r2 = static_cast<float>(options_.min_range_m * options_.min_range_m);
  const float max_r2 = static_cast<float>(options_.max_range_m * options_.max_range_m);
  const int rows = image.rows;
  const int cols = image.cols;
  const int last_bin = static_cast<int>(row_of_bin_.size()) - 1;
  const float two_pi = static_cast<float>(2.0 * kPi);
  constexpr std::uint64_t kNoPoint = ~std::uint64_t{0};
  std::fill(keys_.begin(), keys_.end(), kNoPoint);

  // Pass 1: one scattered access per point. The key (range bits, point index) orders by range
  // (positive floats compare like their bit patterns), so the minimum is the nearest return.
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const CloudPoint& p = cloud[i];
    const float r2 = p.x * p.x + p.y * p.y + p.z * p.z;
    if (r2 < min_r2 || r2 > max_r2) {
      ++counters.outside_range;
      continue;
    }
    const float r = std::sqrt(r2);
    const float s = p.z / r;
    const int bin = static_cast<int>((s - sin_min_) * bins_per_sin_);
    if (bin < 0 || bin > last_bin || (bin == last_bin && s >= row_top_sin_[rows - 1])) {
      ++counters.outside_elevation;
      continue;
    }
    int row = row_of_bin_[bin];
    if (s >= row_top_sin_[row]) {
      if (++row >= rows) {
        ++counters.outside_elevation;
        continue;
      }
    }
    float azimuth = fast_atan2(-p.y, p.x);  // clockwise from x, as the sensor counts
    if (azimuth < 0.0F) azimuth += two_pi;
    int col = static_cast<int>(azimuth * cols_per_rad_);
    if (col >= cols) col -= cols;
    ++counters.projected;
    const std::uint64_t key = static_cast<std::uint64_t>(std::bit_cast<std::uint32_t>(r)) << 32 |
                              static_cast<std::uint32_t>(i);
    std::uint64_t& slot = keys_[static_cast<std::size_t>(row) * cols + col];
    slot = key < slot ? key : slot;
  }
  // Pass 2: sequential over the pixels, gathering the winning point.
  for (std::size_t px = 0; px < keys_.size(); ++px) {
    const std::uint64_t key = keys_[px];
    image.filled[px] = 0;
    if (key == kNoPoint) {
      image.range[px] = 0.0F;
      image.index[px] = -1;
      continue;
    }
    const auto i = static_cast<std::uint32_t>(key);
    const CloudPoint& p = cloud[i];
    ++counters.occupied_pixels;
    image.range[px] = std::bit_cast<float>(static_cast<std::uint32_t>(key >> 32));
    image.intensity[px] = p.intensity;
    image.xyz[px] = Eigen::Vector3f(p.x, p.y, p.z);
    image.index[px] = static_cast<std::int32_t>(i);
  }
  return counters;
}

}  // namespace sightline::perception
