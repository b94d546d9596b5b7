#include "sightline/perception/ground_remover.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "sightline/perception/fast_math.hpp"
#include "sightline/perception/index_list.hpp"
#include "sightline/perception/xyz_planes.hpp"

#if SIGHTLINE_X86_CLONES
#include <immintrin.h>
#endif

namespace sightline::perception {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

GroundRemover::PartnerSearch pick_partner_search();  // (with the kernels, below)

// Quadratic Savitzky-Golay smoothing coefficients (numerators, then the norm).
void savitzky_golay(int window, float* out, int& half) {
  static const float k5[] = {-3, 12, 17, 12, -3};
  static const float k7[] = {-2, 3, 6, 7, 6, 3, -2};
  static const float k9[] = {-21, 14, 39, 54, 59, 54, 39, 14, -21};
  const float* k = window >= 9 ? k9 : (window >= 7 ? k7 : k5);
  const int n = window >= 9 ? 9 : (window >= 7 ? 7 : 5);
  const float norm = window >= 9 ? 231.0F : (window >= 7 ? 21.0F : 35.0F);
  for (int i = 0; i < n; ++i) out[i] = k[i] / norm;
  half = n / 2;
}

// One row of the column-wise Savitzky-Golay pass (a function with restrict pointers and a
// compile-time window, which GCC unrolls and vectorises; with the window a runtime value it
// does not). `centre` points at the row; rows above and below are `cols` apart.
template <int H>
[[gnu::noinline]] SIGHTLINE_VECTOR_CLONES void smooth_row(float* __restrict out,
                                                          const float* __restrict centre, int cols,
                                                          const float* __restrict coefficients,
                                                          float spread) {
  for (int col = 0; col < cols; ++col) {
    float sum = 0.0F;
    float lo = centre[col];
    float hi = centre[col];
    for (int k = -H; k <= H; ++k) {
      const float v = centre[col + k * cols];
      sum += coefficients[k + H] * v;
      lo = v < lo ? v : lo;
      hi = v > hi ? v : hi;
    }
    const bool use = sum == sum && hi - lo <= spread;  // sum == sum: no NaN in the window
    out[col] = use ? (sum > 0.0F ? sum : 0.0F) : centre[col];
  }
}

void smooth_row(float* __restrict out, const float* __restrict centre, int cols,
                const float* __restrict coefficients, int h, float spread) {
  switch (h) {
    case 4:
      return smooth_row<4>(out, centre, cols, coefficients, spread);
    case 3:
      return smooth_row<3>(out, centre, cols, coefficients, spread);
    default:
      return smooth_row<2>(out, centre, cols, coefficients, spread);
  }
}

}  // namespace

GroundRemover::GroundRemover(const ProjectionOptions& projection, const GroundOptions& options)
    : options_(options),
      ring_rows_(std::clamp(options.max_baseline_rows, 1, kMaxBaselineRows) + 1),
      raw_(static_cast<std::size_t>(projection.rows) * projection.cols),
      smoothed_(raw_.size()),
      partner_(raw_.size()),
      row_d_(3 * static_cast<std::size_t>(strip_stride(projection.cols))),
      offset_(static_cast<std::size_t>(strip_stride(projection.cols))),
      unmatched_at_(offset_.size()),
      lone_cols_(static_cast<std::size_t>(projection.cols)),
      planes_(3 * static_cast<std::size_t>(ring_rows_) * strip_stride(projection.cols), kNaN),
      stack_(raw_.size()),
      seen_(static_cast<std::size_t>(projection.cols)),
      is_seed_(seen_.size()),
      search_partners_(pick_partner_search()) {
  savitzky_golay(options.savitzky_golay_window, coefficients_, half_window_);
}

namespace {

// Inclination of one row from the difference vectors d = x - x_partner (separate x, y, z
// arrays): |atan2(d . up, |d - (d . up) up|)|, NaN where the pixel has no partner. Straight-line
// code with selects (vectorised), the same operations in the same order as Eigen's dot and norm
// (a0 b0 + (a1 b1 + a2 b2)), so the same bits as the per-pixel Eigen code it replaces.
[[gnu::noinline]] SIGHTLINE_VECTOR_CLONES void inclination_row(
    const float* __restrict dx, const float* __restrict dy, const float* __restrict dz,
    const std::int32_t* __restrict partner, int cols, const float* up, float* __restrict out) {
  const float u0 = up[0];
  const float u1 = up[1];
  const float u2 = up[2];
  for (int i = 0; i < cols; ++i) {
    const float vertical = dx[i] * u0 + (dy[i] * u1 + dz[i] * u2);
    const float hx = dx[i] - vertical * u0;
    const float hy = dy[i] - vertical * u1;
    const float hz = dz[i] - vertical * u2;
    const float horizontal = std::sqrt(hx * hx + (hy * hy + hz * hz));
    const float angle = std::fabs(fast_atan2(vertical, horizontal));
    out[i] = partner[i] >= 0 ? angle : kNaN;
  }
}

// label::kNone where the image has a measurement, label::kEmpty elsewhere (vectorised).
[[gnu::noinline]] SIGHTLINE_VECTOR_CLONES void initial_labels(const float* __restrict range,
                                                              std::size_t n,
                                                              std::int32_t* __restrict labels) {
  for (std::size_t p = 0; p < n; ++p) labels[p] = range[p] > 0.0F ? label::kNone : label::kEmpty;
}

// The partner search works on strips of L columns held in vector registers (GCC vector
// extensions, no intrinsics). A strip walks down the rows until all its pixels are done;
// contiguous rows, no gather, no branch per pixel. L is 16 (one zmm) with AVX-512 and 8 (one ymm)
// otherwise: a generic vector wider than the registers is split lane by lane (the AVX2 code of
// a 16-lane strip took 3.5 times the instructions), so each ISA gets its own width.
template <int L>
struct Lanes;
template <>
struct Lanes<8> {
  using F = float __attribute__((vector_size(8 * sizeof(float))));
  using I = std::int32_t __attribute__((vector_size(8 * sizeof(std::int32_t))));
};
template <>
struct Lanes<16> {
  using F = float __attribute__((vector_size(16 * sizeof(float))));
  using I = std::int32_t __attribute__((vector_size(16 * sizeof(std::int32_t))));
};

// These helpers are internal to this file and inlined into the kernels, which are called with
// pointers only, so the warning that passing a wide vector by value has another ABI with and
// without AVX concerns no real call.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"
template <class V>
[[gnu::always_inline]] inline V load_lanes(const float* p) {
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

template <class V, class T>
[[gnu::always_inline]] inline void store_lanes(const V& v, T* p) {
  std::memcpy(p, &v, sizeof v);
}

// Whether any lane of a 0 / -1 mask is set. The partner search asks this once per row it looks
// down, and the answer decides the loop's exit, so its latency is on the critical path.
// Portable (the 8-lane kernel of aarch64 and plain x86-64): 3 shuffles and ORs, written with
// __builtin_shufflevector, which GCC (12 on) and clang both have.
struct ShuffleAnyLane {
  [[gnu::always_inline]] static bool any(Lanes<8>::I m) {
    m |= __builtin_shufflevector(m, m, 4, 5, 6, 7, 0, 0, 0, 0);
    m |= __builtin_shufflevector(m, m, 2, 3, 0, 0, 0, 0, 0, 0);
    m |= __builtin_shufflevector(m, m, 1, 0, 0, 0, 0, 0, 0, 0);
    return m[0] != 0;
  }
};

#if SIGHTLINE_X86_CLONES
// One test instruction (vptest, vptestmd). Plain `inline`, not always_inline: GCC refuses to
// force a target-specific function into the generic search_strips template, but inlines it
// once search_strips is inlined into its kernel of the same target (the kernels' disassembly
// has the test instruction and no call).
struct Avx2AnyLane {
  [[gnu::target("avx2")]] static inline bool any(Lanes<8>::I m) {
    __m256i v;
    std::memcpy(&v, &m, sizeof v);
    return _mm256_testz_si256(v, v) == 0;
  }
};
struct Avx512AnyLane {
  [[gnu::target("avx512f")]] static inline bool any(Lanes<16>::I m) {
    __m512i v;
    std::memcpy(&v, &m, sizeof v);
    return _mm512_test_epi32_mask(v, v) != 0;
  }
};
#endif

// For every pixel of a row (its x, y, z planes `stride` apart in `row`, x NaN where the pixel has
// no measurement), the nearest valid pixel below at least the baseline away, else the farthest
// valid one within `reach` rows: offset[i] its row offset (0: none), d its x - x_below.
// below[k - 1] is the row k below, in the same layout. The distance is summed as Eigen's
// squaredNorm sums it (d0^2 + (d1^2 + d2^2)). unmatched_at[i] is 1 where a valid pixel found none,
// else 0; returns whether there is one.
template <int L, class AnyLane>
[[gnu::always_inline]] inline bool search_strips(
    const float* __restrict row, const float* const* __restrict below, int reach, int stride,
    float min_base2, std::int32_t* __restrict offset, float* __restrict dx, float* __restrict dy,
    float* __restrict dz, std::int32_t* __restrict unmatched_at) {
  using F = typename Lanes<L>::F;
  using I = typename Lanes<L>::I;
  const F zero = {};
  const F base2 = zero + min_base2;
  I unmatched = {};
  for (int s = 0; s < stride; s += L) {
    const F x = load_lanes<F>(row + s);
    const F y = load_lanes<F>(row + stride + s);
    const F z = load_lanes<F>(row + 2 * stride + s);
    const I valid = x == x;
    I pending = valid;  // -1 lanes: still looking
    I found = {};
    I row_offset = {};  // k in every lane
    F ex = zero;
    F ey = zero;
    F ez = zero;
    for (int k = 1; k <= reach && AnyLane::any(pending); ++k) {
      const float* b = below[k - 1];
      const F e0 = x - load_lanes<F>(b + s);
      const F e1 = y - load_lanes<F>(b + stride + s);
      const F e2 = z - load_lanes<F>(b + 2 * stride + s);
      row_offset += 1;
      // A pending lane's x is a number, so e0 is NaN exactly where the pixel below is empty.
      const I take = pending & (e0 == e0);
      ex = take ? e0 : ex;
      ey = take ? e1 : ey;
      ez = take ? e2 : ez;
      found = take ? row_offset : found;
      const I far = e0 * e0 + (e1 * e1 + e2 * e2) >= base2;
      pending &= ~(take & far);
    }
    const I none = valid & (found == I{});
    unmatched |= none;
    store_lanes(-none, unmatched_at + s);
    store_lanes(found, offset + s);
    store_lanes(ex, dx + s);
    store_lanes(ey, dy + s);
    store_lanes(ez, dz + s);
  }
  return AnyLane::any(unmatched);
}

#define SIGHTLINE_PARTNER_SEARCH_ARGS                                                       \
  const float *__restrict row, const float *const *__restrict below, int reach, int stride, \
      float min_base2, std::int32_t *__restrict offset, float *__restrict dx,               \
      float *__restrict dy, float *__restrict dz, std::int32_t *__restrict unmatched_at
#define SIGHTLINE_PARTNER_SEARCH_CALL \
  row, below, reach, stride, min_base2, offset, dx, dy, dz, unmatched_at

bool search_partners_8(SIGHTLINE_PARTNER_SEARCH_ARGS) {
  return search_strips<8, ShuffleAnyLane>(SIGHTLINE_PARTNER_SEARCH_CALL);
}
#if SIGHTLINE_X86_CLONES
[[gnu::target("avx2")]] bool search_partners_avx2(SIGHTLINE_PARTNER_SEARCH_ARGS) {
  return search_strips<8, Avx2AnyLane>(SIGHTLINE_PARTNER_SEARCH_CALL);
}
[[gnu::target("arch=x86-64-v4")]] bool search_partners_avx512(SIGHTLINE_PARTNER_SEARCH_ARGS) {
  return search_strips<16, Avx512AnyLane>(SIGHTLINE_PARTNER_SEARCH_CALL);
}
#endif
#pragma GCC diagnostic pop

// The widest strip kernel this CPU runs (the loader's choice for the clones, made here once).
GroundRemover::PartnerSearch pick_partner_search() {
#if SIGHTLINE_X86_CLONES
  if (__builtin_cpu_supports("x86-64-v4")) return search_partners_avx512;
  if (__builtin_cpu_supports("avx2")) return search_partners_avx2;
#endif
  return search_partners_8;
}

// One row of the seed search (vectorised): is_seed[col] = 1 where the pixel is valid, flatter
// than `start` and its column has seen fewer than seed_rows valid pixels below, else 0; every
// valid pixel counts toward its column's seen[col]. Returns the columns still short of
// seed_rows.
[[gnu::noinline]] SIGHTLINE_VECTOR_CLONES int seed_row(const float* __restrict range,
                                                       const float* __restrict smoothed, int cols,
                                                       int seed_rows, float start,
                                                       std::int32_t* __restrict seen,
                                                       std::int32_t* __restrict is_seed) {
  int short_columns = 0;
  for (int col = 0; col < cols; ++col) {
    const bool counts = range[col] > 0.0F && seen[col] < seed_rows;
    is_seed[col] = counts && smoothed[col] < start ? 1 : 0;  // (false for NaN)
    seen[col] += counts ? 1 : 0;
    short_columns += seen[col] < seed_rows ? 1 : 0;
  }
  return short_columns;
}

// partner[i] = the pixel `offset[i]` rows below pixel first + i, or -1 (vectorised).
[[gnu::noinline]] SIGHTLINE_VECTOR_CLONES void partner_row(const std::int32_t* __restrict offset,
                                                           int first, int cols,
                                                           std::int32_t* __restrict partner) {
  for (int i = 0; i < cols; ++i) partner[i] = offset[i] > 0 ? first + i - offset[i] * cols : -1;
}

}  // namespace

void GroundRemover::compute_inclination(const RangeImage& image, const Eigen::Vector3f& up) {
  const int rows = image.rows;
  const int cols = image.cols;
  const float min_base2 = static_cast<float>(options_.min_baseline_m * options_.min_baseline_m);
  const int max_rows = max_baseline_rows();
  const int ring_rows = max_rows + 1;
  const int stride = strip_stride(cols);
  const float* xyz = image.xyz.data()->data();
  const float* range = image.range.data();
  float* dx = row_d_.data();
  float* dy = dx + stride;
  float* dz = dy + stride;
  std::int32_t* offset = offset_.data();
  // The last max_rows + 1 rows as x, y, z planes, x NaN where there is no measurement (the range
  // plane this replaces was a fourth load per row searched; padding to whole strips: NaN).
  const auto slot = [&](int row) {
    return planes_.data() + static_cast<std::size_t>(row % ring_rows) * 3 * stride;
  };
  const float* below[kMaxBaselineRows];
  for (int row = 0; row < rows; ++row) {
    const std::size_t base = static_cast<std::size_t>(row) * cols;
    float* planes = slot(row);
    deinterleave_xyz_masked(xyz + 3 * base, range + base, cols, planes, planes + stride,
                            planes + 2 * stride);
    const int reach = std::min(max_rows, row);
    for (int k = 1; k <= reach; ++k) below[k - 1] = slot(row - k);
    std::int32_t* partner = partner_.data() + base;
    const bool unmatched = search_partners_(planes, below, reach, stride, min_base2, offset, dx, dy,
                                            dz, unmatched_at_.data());
    partner_row(offset, static_cast<int>(base), cols, partner);
    // The pixels that found nothing valid below within reach (the lowest rows, and the first
    // rows above a wide gap): measured against the rows above instead, the nearest at least the
    // baseline away, else the farthest valid one.
    const std::size_t lone =
        unmatched ? list_indices_above(unmatched_at_.data(), static_cast<std::size_t>(cols), 0, 0,
                                       lone_cols_.data())
                  : 0;
    for (std::size_t i = 0; i < lone; ++i) {
      const int col = lone_cols_[i];
      const int p = static_cast<int>(base) + col;
      const float* x = xyz + 3 * static_cast<std::size_t>(p);
      for (int k = 1; k <= max_rows && row + k < rows; ++k) {
        const int q = p + k * cols;
        if (!(range[q] > 0.0F)) continue;
        const float* xq = xyz + 3 * static_cast<std::size_t>(q);
        partner[col] = q;
        dx[col] = x[0] - xq[0];
        dy[col] = x[1] - xq[1];
        dz[col] = x[2] - xq[2];
        if (dx[col] * dx[col] + (dy[col] * dy[col] + dz[col] * dz[col]) >= min_base2) break;
      }
    }
    inclination_row(dx, dy, dz, partner, cols, up.data(), raw_.data() + base);
  }
}

void GroundRemover::smooth_columns(int rows, int cols) {
  const int h = half_window_;
  const float spread = static_cast<float>(2.0 * options_.max_angle_step_deg * kDegToRad);
  for (int row = 0; row < rows; ++row) {
    const float* __restrict centre = raw_.data() + static_cast<std::size_t>(row) * cols;
    float* __restrict out = smoothed_.data() + static_cast<std::size_t>(row) * cols;
    if (row < h || row + h >= rows) {
      std::copy(centre, centre + cols, out);
      continue;
    }
    // Branch-free over a whole row (vectorisable): a NaN anywhere in the window makes the sum
    // NaN, and then the raw value is kept. Only over a window of one surface (spread below the
    // limit): across the floor-wall corner the wall's 90 deg would leak into the floor pixels
    // next to it (and the floor into the wall's foot).
    smooth_row(out, centre, cols, coefficients_, h, spread);
  }
}

std::uint32_t GroundRemover::remove(const RangeImage& image, const Eigen::Vector3f& up,
                                    std::vector<std::int32_t>& labels) {
  const int rows = image.rows;
  const int cols = image.cols;
  initial_labels(image.range.data(), image.pixels(), labels.data());
  if (!options_.enabled) return 0;
  compute_inclination(image, up);
  smooth_columns(rows, cols);

  const float start = static_cast<float>(options_.start_angle_deg * kDegToRad);
  const float cap = static_cast<float>(options_.max_angle_deg * kDegToRad);
  const float step = static_cast<float>(options_.max_angle_step_deg * kDegToRad);
  const float height_step = static_cast<float>(options_.max_height_step_m);
  const float bend = static_cast<float>(options_.max_bend_deg * kDegToRad);
  std::uint32_t ground = 0;
  // The pixels labelled ground whose neighbours are still to be visited. Every pixel enters at
  // most once (it is labelled as it enters), so an array of all pixels never overflows. A stack,
  // not the BFS's queue: the grown set does not depend on the order (a pixel becomes ground iff
  // a chain of accepted steps leads to it from a seed, and every ground pixel visits all its
  // neighbours), and depth first visits pixels near the last ones, which is faster.
  std::int32_t* stack = stack_.data();
  std::size_t tail = 0;
  // Seeds: flat pixels among the lowest seed_rows valid rows of every column, found row by row
  // (a walk up each column missed the cache at every pixel) until no column needs more.
  std::fill(seen_.begin(), seen_.end(), 0);
  for (int row = 0, short_columns = cols; row < rows && short_columns > 0; ++row) {
    const int first = row * cols;
    short_columns = seed_row(image.range.data() + first, smoothed_.data() + first, cols,
                             options_.seed_rows, start, seen_.data(), is_seed_.data());
    const std::size_t seeds =
        list_indices_above(is_seed_.data(), static_cast<std::size_t>(cols), 0, first, stack + tail);
    for (std::size_t i = tail; i < tail + seeds; ++i) labels[stack[i]] = label::kGround;
    tail += seeds;
  }
  ground = static_cast<std::uint32_t>(tail);
  const float* xyz = image.xyz.data()->data();
  const float* smoothed = smoothed_.data();
  const float u0 = up.x();
  const float u1 = up.y();
  const float u2 = up.z();
  // Height along `up` where the BFS needs it (a few thousand pixels, not a stored image).
  const auto height = [&](const float* x) { return x[0] * u0 + (x[1] * u1 + x[2] * u2); };
  const std::int32_t* partners = partner_.data();
  std::int32_t* label = labels.data();
  const int pixels = rows * cols;
  const double inv_cols = 1.0 / cols;
  while (tail != 0) {
    const int p = stack[--tail];
    // p / cols without a division (it stalls the loop): (p + 0.5) / cols is at least 0.5 / cols
    // from an integer, far more than the rounding error of the double product.
    const int col = p - static_cast<int>((p + 0.5) * inv_cols) * cols;
    const float a = smoothed[p];
    // tan by its series (the threshold needs no libm call per pixel; < 1% off up to 30 deg).
    const float t = std::min(a + step, cap);
    const float tan_allowed = t + t * t * t * (1.0F / 3.0F + t * t * (2.0F / 15.0F));
    const float* xp = xyz + 3 * p;
    const float hp = height(xp);
    const auto visit = [&](int q) {
      if (label[q] != label::kNone) return;
      const float b = smoothed[q];
      if (std::isnan(b) || b > cap || std::fabs(b - a) > step) return;
      // Against its baseline partner too: a wall's foot bends up gradually (each row only a
      // few degrees steeper than the last), but not gradually against a pixel 15 cm away.
      const int partner = partners[q];
      const float c = partner >= 0 ? smoothed[partner] : b;
      if (!std::isnan(c) && std::fabs(b - c) > bend) return;
      // |xq - xp|^2 as Eigen's squaredNorm sums it (e0^2 + (e1^2 + e2^2)).
      const float* xq = xyz + 3 * q;
      const float e0 = xq[0] - xp[0];
      const float e1 = xq[1] - xp[1];
      const float e2 = xq[2] - xp[2];
      const float dh = height(xq) - hp;
      const float horizontal = std::sqrt(std::max(0.0F, e0 * e0 + (e1 * e1 + e2 * e2) - dh * dh));
      if (std::fabs(dh) > height_step + tan_allowed * horizontal) return;
      label[q] = label::kGround;
      stack[tail++] = q;
      ++ground;
    };
    // Right, up, left, down (columns wrap at 360 deg).
    visit(col + 1 == cols ? p + 1 - cols : p + 1);
    if (p + cols < pixels) visit(p + cols);
    visit(col == 0 ? p + cols - 1 : p - 1);
    if (p >= cols) visit(p - cols);
  }
  return ground;
}

}  // namespace sightline::perception
