#include "sightline/perception/projection.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include "sightline/perception/fast_math.hpp"

namespace sightline::perception {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr std::uint64_t kNoPoint = ~std::uint64_t{0};
constexpr std::int32_t kOutsideRange = std::numeric_limits<std::int32_t>::min();  // as a bin
constexpr std::int32_t kOutsideElevation = kOutsideRange + 1;
// The gather's winners lie scattered over the window's storage (a cache miss each, ~70 % of the
// gather's time without this); their indices are known from the keys it reads in order, so the
// point this many pixels ahead is prefetched (32 to 256 measured: 96 to 256 equally good).
constexpr std::size_t kPrefetchPixels = 128;
// The scatter's keys: a firing's points land in as many rows, and the next firings in the next
// columns of the same rows, so the key line two ahead in the row (16 keys = 128 B) is the one
// the sweep needs soon. Measured 8 / 16 / 32: 16 best.
constexpr int kKeyPrefetch = 16;
}  // namespace

Projector::Projector(const ProjectionOptions& options)
    : options_(options),
      pixels_(static_cast<std::size_t>(options.rows) * options.cols),
      keys_(pixels_ + kKeyPrefetch, kNoPoint) {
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

// Per-point results of the vectorised pass, consumed by the scalar scatter.
struct Projector::Chunk {
  static constexpr int kSize = 256;
  float range[kSize];
  float sine[kSize];        // sin(elevation)
  std::int32_t bin[kSize];  // sin(elevation) bin, or kOutsideRange / kOutsideElevation
  std::int32_t col[kSize];
};

namespace {

struct PolarConstants {
  float min_r2;
  float max_r2;
  float sin_min;
  float bins_per_sin;
  float cols_per_rad;
  int cols;
  int last_bin;
  float top;  // sin of the top row's upper edge
};

PolarConstants polar_constants(const ProjectionOptions& o, float sin_min, float bins_per_sin,
                               float cols_per_rad, float top) {
  return {static_cast<float>(o.min_range_m * o.min_range_m),
          static_cast<float>(o.max_range_m * o.max_range_m),
          sin_min,
          bins_per_sin,
          cols_per_rad,
          o.cols,
          4 * o.rows,
          top};
}

// Clamped before the float -> int conversion (NaN and huge values are undefined behaviour);
// inside [lo, hi] the value and its truncation toward zero are unchanged.
inline float clamp_for_int(float v, float lo, float hi) {
  return !(v >= lo) ? lo : (v > hi ? hi : v);
}

// Range, sin(elevation), elevation bin and column of n points: straight-line code with selects
// only (no libm call, no branch, no scatter), which GCC vectorises. With kTransform the points
// are in the world frame and first go through `transform`.
template <bool kTransform>
[[gnu::noinline]] SIGHTLINE_VECTOR_CLONES void polar(
    const CloudPoint* __restrict in, int n, const WorldToLidar& transform,
    const PolarConstants& constants, float* __restrict range, float* __restrict sine,
    std::int32_t* __restrict bin, std::int32_t* __restrict col) {
  const WorldToLidar t = transform;
  const PolarConstants k = constants;
  constexpr float kTwoPi = static_cast<float>(2.0 * kPi);
  for (int j = 0; j < n; ++j) {
    float x = in[j].x;
    float y = in[j].y;
    float z = in[j].z;
    if constexpr (kTransform) t.apply(in[j], x, y, z);
    const float r2 = x * x + y * y + z * z;
    const bool in_range = !(r2 < k.min_r2 || r2 > k.max_r2);
    const float r = std::sqrt(r2);
    const float s = z / r;
    const auto b =
        static_cast<std::int32_t>(clamp_for_int((s - k.sin_min) * k.bins_per_sin, -1.0F, 1.0e6F));
    float azimuth = fast_atan2(-y, x);  // clockwise from x, as the sensor counts
    azimuth = azimuth < 0.0F ? azimuth + kTwoPi : azimuth;
    auto c = static_cast<std::int32_t>(clamp_for_int(azimuth * k.cols_per_rad, 0.0F, 1.0e6F));
    c = c >= k.cols ? c - k.cols : c;
    range[j] = r;
    sine[j] = s;
    // Outside the elevation span: below the first bin, above the last, or in the last bin above
    // the top row's edge (selects only, so that the loop stays vectorised).
    std::int32_t code = b > k.last_bin ? kOutsideElevation : b;
    code = b < 0 ? kOutsideElevation : code;
    const std::int32_t at_top = b == k.last_bin ? kOutsideElevation : code;
    code = s >= k.top ? at_top : code;
    bin[j] = in_range ? code : kOutsideRange;
    col[j] = c;
  }
}

}  // namespace

void Projector::begin(ProjectionCounters& counters) {
  counters = ProjectionCounters{};  // (keys_ is all kNoPoint: set at construction, reset by gather)
}

// One scattered access per point. The key (range bits, point index) orders by range (positive
// floats compare like their bit patterns), so the minimum is the nearest return.
void Projector::scatter(const Chunk& chunk, int n, std::uint32_t first_index,
                        ProjectionCounters& counters) {
  const int rows = options_.rows;
  const int cols = options_.cols;
  // Counted in locals: increments through the reference would be a store and reload per point,
  // a dependency chain through memory across the whole loop.
  std::uint32_t projected = 0;
  std::uint32_t outside_range = 0;
  std::uint32_t outside_elevation = 0;
  std::uint64_t* keys = keys_.data();
  for (int j = 0; j < n; ++j) {
    const int bin = chunk.bin[j];
    if (bin < 0) {
      ++(bin == kOutsideRange ? outside_range : outside_elevation);
      continue;
    }
    const float s = chunk.sine[j];
    int row = row_of_bin_[bin];
    if (s >= row_top_sin_[row]) {
      if (++row >= rows) {
        ++outside_elevation;
        continue;
      }
    }
    ++projected;
    const std::uint64_t key =
        static_cast<std::uint64_t>(std::bit_cast<std::uint32_t>(chunk.range[j])) << 32 |
        (first_index + static_cast<std::uint32_t>(j));
    std::uint64_t& slot = keys[static_cast<std::size_t>(row) * cols + chunk.col[j]];
    __builtin_prefetch(&slot + kKeyPrefetch, 1);  // (keys_ has that much padding)
    slot = key < slot ? key : slot;
  }
  counters.projected += projected;
  counters.outside_range += outside_range;
  counters.outside_elevation += outside_elevation;
}

namespace {

// Range, point index and filled flag of every pixel from its key (vectorised).
[[gnu::noinline]] SIGHTLINE_VECTOR_CLONES void unpack_keys(const std::uint64_t* __restrict keys,
                                                           std::size_t n, float* __restrict range,
                                                           std::int32_t* __restrict index,
                                                           std::uint8_t* __restrict filled) {
  for (std::size_t px = 0; px < n; ++px) {
    const std::uint64_t key = keys[px];
    const bool empty = key == kNoPoint;
    range[px] = empty ? 0.0F : std::bit_cast<float>(static_cast<std::uint32_t>(key >> 32));
    index[px] = empty ? -1 : static_cast<std::int32_t>(static_cast<std::uint32_t>(key));
    filled[px] = 0;
  }
}

}  // namespace

// Sequential over the pixels, gathering the winning point: point_of(index, x, y, z) returns
// its intensity and writes its LiDAR-frame position; `points` is what the index counts in.
template <class Gather>
void Projector::gather(RangeImage& image, ProjectionCounters& counters, const CloudPoint* points,
                       const Gather& point_of) {
  unpack_keys(keys_.data(), pixels_, image.range.data(), image.index.data(), image.filled.data());
  const std::size_t n = pixels_;
  for (std::size_t px = 0; px < n; ++px) {
    if (px + kPrefetchPixels < n) {
      const std::uint64_t ahead = keys_[px + kPrefetchPixels];
      if (ahead != kNoPoint) __builtin_prefetch(points + static_cast<std::uint32_t>(ahead));
    }
    const std::uint64_t key = keys_[px];
    if (key == kNoPoint) continue;
    keys_[px] = kNoPoint;  // ready for the next projection (no separate clearing pass)
    ++counters.occupied_pixels;
    float x;
    float y;
    float z;
    image.intensity[px] = point_of(static_cast<std::uint32_t>(key), x, y, z);
    image.xyz[px] = Eigen::Vector3f(x, y, z);
  }
}

ProjectionCounters Projector::project(std::span<const CloudPoint> cloud, RangeImage& image) {
  ProjectionCounters counters;
  begin(counters);
  const WorldToLidar unused(TimedPose{});
  const PolarConstants constants =
      polar_constants(options_, sin_min_, bins_per_sin_, cols_per_rad_, row_top_sin_.back());
  Chunk chunk;
  for (std::size_t first = 0; first < cloud.size(); first += Chunk::kSize) {
    const int n = static_cast<int>(std::min<std::size_t>(Chunk::kSize, cloud.size() - first));
    polar<false>(cloud.data() + first, n, unused, constants, chunk.range, chunk.sine, chunk.bin,
                 chunk.col);
    scatter(chunk, n, static_cast<std::uint32_t>(first), counters);
  }
  gather(image, counters, cloud.data(), [&](std::uint32_t i, float& x, float& y, float& z) {
    const CloudPoint& p = cloud[i];
    x = p.x;
    y = p.y;
    z = p.z;
    return p.intensity;
  });
  return counters;
}

ProjectionCounters Projector::project(const AccumulationWindow& window, const TimedPose& frame_pose,
                                      RangeImage& image) {
  ProjectionCounters counters;
  begin(counters);
  const WorldToLidar transform(frame_pose);
  const PolarConstants constants =
      polar_constants(options_, sin_min_, bins_per_sin_, cols_per_rad_, row_top_sin_.back());
  Chunk chunk;
  for (std::uint32_t s = 0; s < window.scans(); ++s) {
    const std::span<const CloudPoint> points = window.slot_points(s);
    for (std::size_t first = 0; first < points.size(); first += Chunk::kSize) {
      const int n = static_cast<int>(std::min<std::size_t>(Chunk::kSize, points.size() - first));
      polar<true>(points.data() + first, n, transform, constants, chunk.range, chunk.sine,
                  chunk.bin, chunk.col);
      scatter(chunk, n, window.slot_first(s) + static_cast<std::uint32_t>(first), counters);
    }
  }
  const CloudPoint* storage = window.storage();
  gather(image, counters, storage, [&](std::uint32_t i, float& x, float& y, float& z) {
    transform.apply(storage[i], x, y, z);
    return storage[i].intensity;
  });
  return counters;
}

}  // namespace sightline::perception
