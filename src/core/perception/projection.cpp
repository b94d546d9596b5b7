#include "sightline/perception/projection.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include "sightline/perception/fast_math.hpp"
#include "sightline/perception/index_list.hpp"

namespace sightline::perception {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
constexpr std::uint64_t kNoPoint = ~std::uint64_t{0};
constexpr std::int32_t kOutsideRange = std::numeric_limits<std::int32_t>::min();  // pixel code
constexpr std::int32_t kOutsideElevation = kOutsideRange + 1;
// The gather's winners lie scattered over the window's storage (a cache miss each, ~70 % of the
// gather's time without this); their indices are known from the index image it reads in order, so
// the point of the occupied pixel this many ahead is prefetched (measured over all pixels, 32 to
// 256: 96 to 256 equally good).
constexpr std::size_t kPrefetchPixels = 128;
// The scatter's keys: a firing's points land in as many rows, and the next firings in the next
// columns of the same rows, so the key line two ahead in the row (16 keys = 128 B) is the one
// the sweep needs soon. Measured 8 / 16 / 32: 16 best.
constexpr int kKeyPrefetch = 16;
}  // namespace

Projector::Projector(const ProjectionOptions& options)
    : options_(options),
      pixels_(static_cast<std::size_t>(options.rows) * options.cols),
      keys_(pixels_ + kKeyPrefetch, kNoPoint),
      occupied_(pixels_),
      staged_(kStagedPixels),
      staged_xyz_(3 * kStagedPixels) {
  const double span = (options.elevation_max_deg - options.elevation_min_deg) * kDegToRad;
  row_step_rad_ = span / options.rows;
  col_step_rad_ = 2.0 * kPi / options.cols;
  cols_per_rad_ = static_cast<float>(options.cols / (2.0 * kPi));
  rows_per_rad_ = static_cast<float>(1.0 / row_step_rad_);
  elevation_min_rad_ = static_cast<float>(options.elevation_min_deg * kDegToRad);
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
  std::int32_t pixel[kSize];  // row * cols + col, or kOutsideRange / kOutsideElevation
  std::int32_t outside_range = 0;
  std::int32_t outside_elevation = 0;
};

namespace {

struct PolarConstants {
  float min_r2;
  float max_r2;
  float elevation_min;  // rad
  float rows_per_rad;
  float cols_per_rad;
  int rows;
  int cols;
};

PolarConstants polar_constants(const ProjectionOptions& o, float elevation_min, float rows_per_rad,
                               float cols_per_rad) {
  return {static_cast<float>(o.min_range_m * o.min_range_m),
          static_cast<float>(o.max_range_m * o.max_range_m),
          elevation_min,
          rows_per_rad,
          cols_per_rad,
          o.rows,
          o.cols};
}

// Clamped before the float -> int conversion (NaN and huge values are undefined behaviour);
// inside [lo, hi] the value and its truncation toward zero are unchanged.
inline float clamp_for_int(float v, float lo, float hi) {
  return !(v >= lo) ? lo : (v > hi ? hi : v);
}

// atan2(z, h) for h >= 0, an elevation: fast_atan2's polynomial and selects without the two
// that cannot apply (h < 0; h = z = 0 gives 0 anyway), so the same bits.
inline float fast_elevation(float z, float h) {
  constexpr float kHalfPi = static_cast<float>(kPi / 2.0);
  const float az = std::fabs(z);
  const float mx = h > az ? h : az;
  const float mn = h > az ? az : h;
  const float r = fast_atan_unit(mn / (mx == 0.0F ? 1.0F : mx));
  const float e = az > h ? kHalfPi - r : r;
  return z < 0.0F ? -e : e;
}

// Range and pixel of n points, and how many fell outside: straight-line code with selects only
// (no libm call, no branch, no table lookup), which GCC vectorises, so that the scalar scatter
// is left with the one access it cannot vectorise. The row comes from the elevation's own
// atan2, the same approximation (error < 2e-6 rad, under 0.001 of a row) as the column's. With
// kTransform the points are in the world frame and first go through `transform`.
template <bool kTransform>
[[gnu::noinline]] SIGHTLINE_VECTOR_CLONES void polar(
    const CloudPoint* __restrict in, int n, const WorldToLidar& transform,
    const PolarConstants& constants, float* __restrict range, std::int32_t* __restrict pixel,
    std::int32_t& outside_range, std::int32_t& outside_elevation) {
  const WorldToLidar t = transform;
  const PolarConstants k = constants;
  constexpr float kTwoPi = static_cast<float>(2.0 * kPi);
  const auto rows = static_cast<float>(k.rows);
  std::int32_t out_of_range = 0;
  std::int32_t out_of_elevation = 0;
  for (int j = 0; j < n; ++j) {
    float x = in[j].x;
    float y = in[j].y;
    float z = in[j].z;
    if constexpr (kTransform) t.apply(in[j], x, y, z);
    const float xy2 = x * x + y * y;
    const float r2 = xy2 + z * z;
    const bool in_range = !(r2 < k.min_r2 || r2 > k.max_r2);
    const float row_f = (fast_elevation(z, std::sqrt(xy2)) - k.elevation_min) * k.rows_per_rad;
    const bool in_elevation = row_f >= 0.0F && row_f < rows;  // (false for NaN)
    const auto row = static_cast<std::int32_t>(clamp_for_int(row_f, 0.0F, rows));
    float azimuth = fast_atan2(-y, x);  // clockwise from x, as the sensor counts
    azimuth = azimuth < 0.0F ? azimuth + kTwoPi : azimuth;
    auto c = static_cast<std::int32_t>(clamp_for_int(azimuth * k.cols_per_rad, 0.0F, 1.0e6F));
    c = c >= k.cols ? c - k.cols : c;
    range[j] = std::sqrt(r2);
    const std::int32_t code = in_elevation ? row * k.cols + c : kOutsideElevation;
    pixel[j] = in_range ? code : kOutsideRange;
    out_of_range += in_range ? 0 : 1;
    out_of_elevation += in_range && !in_elevation ? 1 : 0;
  }
  outside_range = out_of_range;
  outside_elevation = out_of_elevation;
}

}  // namespace

void Projector::begin(ProjectionCounters& counters) {
  counters = ProjectionCounters{};  // (keys_ is all kNoPoint: set at construction, reset by gather)
}

// One scattered access per point. The key (range bits, point index) orders by range (positive
// floats compare like their bit patterns), so the minimum is the nearest return.
void Projector::scatter(const Chunk& chunk, int n, std::uint32_t first_index,
                        ProjectionCounters& counters) {
  std::uint64_t* __restrict keys = keys_.data();
  for (int j = 0; j < n; ++j) {
    const std::int32_t pixel = chunk.pixel[j];
    if (pixel < 0) continue;  // (counted by polar)
    const std::uint64_t key =
        static_cast<std::uint64_t>(std::bit_cast<std::uint32_t>(chunk.range[j])) << 32 |
        (first_index + static_cast<std::uint32_t>(j));
    std::uint64_t& slot = keys[pixel];
    __builtin_prefetch(&slot + kKeyPrefetch, 1);  // (keys_ has that much padding)
    slot = key < slot ? key : slot;
  }
  const auto outside = static_cast<std::uint32_t>(chunk.outside_range + chunk.outside_elevation);
  counters.projected += static_cast<std::uint32_t>(n) - outside;
  counters.outside_range += static_cast<std::uint32_t>(chunk.outside_range);
  counters.outside_elevation += static_cast<std::uint32_t>(chunk.outside_elevation);
}

namespace {

// Range, point index and filled flag of every pixel from its key, and the keys reset for the
// next projection (vectorised). Returns the occupied pixels. An empty pixel that had a range in
// the last image gets the index kStale: its xyz and intensity are still the last image's.
constexpr std::int32_t kStale = -2;
[[gnu::noinline]] SIGHTLINE_VECTOR_CLONES std::uint32_t unpack_keys(
    std::uint64_t* __restrict keys, std::size_t n, float* __restrict range,
    std::int32_t* __restrict index, std::uint8_t* __restrict filled) {
  std::uint32_t occupied = 0;
  for (std::size_t px = 0; px < n; ++px) {
    const std::uint64_t key = keys[px];
    const bool empty = key == kNoPoint;
    const std::int32_t none = range[px] > 0.0F ? kStale : -1;
    range[px] = empty ? 0.0F : std::bit_cast<float>(static_cast<std::uint32_t>(key >> 32));
    index[px] = empty ? none : static_cast<std::int32_t>(static_cast<std::uint32_t>(key));
    filled[px] = 0;
    occupied += empty ? 0 : 1;
    keys[px] = kNoPoint;
  }
  return occupied;
}

// The staged winners of n occupied pixels as x, y, z arrays (vectorised); with kTransform the
// staged points are in the world frame.
template <bool kTransform>
[[gnu::noinline]] SIGHTLINE_VECTOR_CLONES void staged_xyz(const CloudPoint* __restrict staged,
                                                          int n, const WorldToLidar& transform,
                                                          float* __restrict x_out,
                                                          float* __restrict y_out,
                                                          float* __restrict z_out) {
  const WorldToLidar t = transform;
  for (int k = 0; k < n; ++k) {
    float x = staged[k].x;
    float y = staged[k].y;
    float z = staged[k].z;
    if constexpr (kTransform) t.apply(staged[k], x, y, z);
    x_out[k] = x;
    y_out[k] = y;
    z_out[k] = z;
  }
}

}  // namespace

// Over the occupied pixels only (about a third of the image), in blocks: the winning points,
// scattered over `points` (a cache miss each), are copied into a small staging block with the
// point of the pixel this many entries ahead prefetched; a vectorised pass transforms the block;
// then its pixels are written. Empty pixels are zero: of those, only the ones the last image
// had a range in (measured or filled; nothing else writes xyz or intensity) are cleared, not the
// whole image. `points` is what the keys' index counts in.
template <bool kTransform>
void Projector::gather(RangeImage& image, ProjectionCounters& counters, const CloudPoint* points,
                       const WorldToLidar& transform) {
  counters.occupied_pixels = unpack_keys(keys_.data(), pixels_, image.range.data(),
                                         image.index.data(), image.filled.data());
  std::int32_t* index = image.index.data();
  float* xyz = image.xyz.data()->data();
  float* intensity = image.intensity.data();
  std::int32_t* listed = occupied_.data();
  const std::size_t stale = list_indices_equal(index, pixels_, kStale, 0, listed);
  for (std::size_t k = 0; k < stale; ++k) {
    const std::size_t p = static_cast<std::size_t>(listed[k]);
    xyz[3 * p] = 0.0F;
    xyz[3 * p + 1] = 0.0F;
    xyz[3 * p + 2] = 0.0F;
    intensity[p] = 0.0F;
    index[p] = -1;
  }
  const std::int32_t* occupied = listed;
  const std::size_t n = list_indices_above(index, pixels_, -1, 0, listed);
  CloudPoint* __restrict staged = staged_.data();
  float* __restrict bx = staged_xyz_.data();
  float* __restrict by = bx + kStagedPixels;
  float* __restrict bz = by + kStagedPixels;
  for (std::size_t first = 0; first < n; first += kStagedPixels) {
    const std::size_t count = std::min(kStagedPixels, n - first);
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t j = first + k;
      if (j + kPrefetchPixels < n)
        __builtin_prefetch(points + index[occupied[j + kPrefetchPixels]]);
      staged[k] = points[index[occupied[j]]];
    }
    staged_xyz<kTransform>(staged, static_cast<int>(count), transform, bx, by, bz);
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t p = static_cast<std::size_t>(occupied[first + k]);
      xyz[3 * p] = bx[k];
      xyz[3 * p + 1] = by[k];
      xyz[3 * p + 2] = bz[k];
      intensity[p] = staged[k].intensity;
    }
  }
}

ProjectionCounters Projector::project(std::span<const CloudPoint> cloud, RangeImage& image) {
  ProjectionCounters counters;
  begin(counters);
  const WorldToLidar unused(TimedPose{});
  const PolarConstants constants =
      polar_constants(options_, elevation_min_rad_, rows_per_rad_, cols_per_rad_);
  Chunk chunk;
  for (std::size_t first = 0; first < cloud.size(); first += Chunk::kSize) {
    const int n = static_cast<int>(std::min<std::size_t>(Chunk::kSize, cloud.size() - first));
    polar<false>(cloud.data() + first, n, unused, constants, chunk.range, chunk.pixel,
                 chunk.outside_range, chunk.outside_elevation);
    scatter(chunk, n, static_cast<std::uint32_t>(first), counters);
  }
  gather<false>(image, counters, cloud.data(), unused);
  return counters;
}

ProjectionCounters Projector::project(const AccumulationWindow& window, const TimedPose& frame_pose,
                                      RangeImage& image) {
  ProjectionCounters counters;
  begin(counters);
  const WorldToLidar transform(frame_pose);
  const PolarConstants constants =
      polar_constants(options_, elevation_min_rad_, rows_per_rad_, cols_per_rad_);
  Chunk chunk;
  for (std::uint32_t s = 0; s < window.scans(); ++s) {
    const std::span<const CloudPoint> points = window.slot_points(s);
    for (std::size_t first = 0; first < points.size(); first += Chunk::kSize) {
      const int n = static_cast<int>(std::min<std::size_t>(Chunk::kSize, points.size() - first));
      polar<true>(points.data() + first, n, transform, constants, chunk.range, chunk.pixel,
                  chunk.outside_range, chunk.outside_elevation);
      scatter(chunk, n, window.slot_first(s) + static_cast<std::uint32_t>(first), counters);
    }
  }
  gather<true>(image, counters, window.storage(), transform);
  return counters;
}

}  // namespace sightline::perception
