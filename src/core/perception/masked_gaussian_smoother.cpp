#include <algorithm>
#include <cmath>

#include "sightline/perception/fast_math.hpp"
#include "sightline/perception/image_filters.hpp"

namespace sightline::perception {
namespace {

// Row kernels as separate functions with restrict pointers: GCC vectorises these, but not the
// same loops written inline.
[[gnu::noinline]] SIGHTLINE_VECTOR_CLONES void scaled(float* __restrict out,
                                                      const float* __restrict a, float w, int n) {
  for (int i = 0; i < n; ++i) out[i] = w * a[i];
}
[[gnu::noinline]] SIGHTLINE_VECTOR_CLONES void add_scaled(float* __restrict out,
                                                          const float* __restrict a, float w,
                                                          int n) {
  for (int i = 0; i < n; ++i) out[i] += w * a[i];
}
// The horizontal sums of one row: w0 a + w1 (a[-1] + a[+1]) + ... + wR (a[-R] + a[+R]), summed
// in that order, for range, intensity and mask in one pass (`r`, `i`, `m` point at the row
// inside its padding). One function per radius: GCC unrolls the taps and vectorises the row.
template <int R>
[[gnu::noinline]] SIGHTLINE_VECTOR_CLONES void horizontal_sums(
    const float* __restrict r, const float* __restrict i, const float* __restrict m,
    const float* __restrict w, int n, float* __restrict out_r, float* __restrict out_i,
    float* __restrict out_m) {
  for (int c = 0; c < n; ++c) {
    float sr = w[0] * r[c];
    float si = w[0] * i[c];
    float sm = w[0] * m[c];
    for (int k = 1; k <= R; ++k) {
      sr += w[k] * (r[c - k] + r[c + k]);
      si += w[k] * (i[c - k] + i[c + k]);
      sm += w[k] * (m[c - k] + m[c + k]);
    }
    out_r[c] = sr;
    out_i[c] = si;
    out_m[c] = sm;
  }
}

// The vertical sums of one channel over all 2R + 1 taps in one pass: out = w_0 a_0 + w_1 a_1 +
// ..., summed in that order (the order of the tap-by-tap passes at the image's edge rows, so the
// same bits), where tap t is the ring row at offsets[t] and w_t its weight. One load a tap, one
// store at the end, instead of reading and writing the sums once for every tap.
template <int R>
[[gnu::noinline]] SIGHTLINE_VECTOR_CLONES void vertical_sums(const float* __restrict ring,
                                                             const std::size_t* offsets,
                                                             const float* weights, int n,
                                                             float* __restrict out) {
  constexpr int kTaps = 2 * R + 1;
  std::size_t o[kTaps];
  float w[kTaps];
  for (int t = 0; t < kTaps; ++t) {
    o[t] = offsets[t];
    w[t] = weights[t];
  }
  for (int c = 0; c < n; ++c) {
    float sum = w[0] * ring[o[0] + c];
    for (int t = 1; t < kTaps; ++t) sum += w[t] * ring[o[t] + c];
    out[c] = sum;
  }
}

// The mask (1 where measured) and intensity 0 where not (vectorised).
[[gnu::noinline]] SIGHTLINE_VECTOR_CLONES void mask_empty(const float* __restrict range,
                                                          std::size_t n, float* __restrict mask,
                                                          float* __restrict intensity) {
  for (std::size_t p = 0; p < n; ++p) {
    const bool valid = range[p] > 0.0F;
    mask[p] = valid ? 1.0F : 0.0F;
    intensity[p] = valid ? intensity[p] : 0.0F;
  }
}

// Where measured: range and intensity become the masked means (> 0: the pixel itself is valid)
// and xyz (3 floats a pixel) moves along its ray by the factor new / old range; elsewhere
// everything stays (x * 1 is exact). One pass, no factors stored for a second one over xyz (the
// AVX2 and AVX-512 clones vectorise its stride).
[[gnu::noinline]] SIGHTLINE_VECTOR_CLONES void normalise_row(
    const float* __restrict sum_r, const float* __restrict sum_i, const float* __restrict sum_m,
    int n, float* __restrict range, float* __restrict intensity, float* __restrict xyz) {
  for (int i = 0; i < n; ++i) {
    const float old_range = range[i];
    const bool valid = old_range > 0.0F;
    const float weight = valid ? sum_m[i] : 1.0F;
    const float smoothed = sum_r[i] / weight;
    range[i] = valid ? smoothed : old_range;
    intensity[i] = valid ? sum_i[i] / weight : intensity[i];
    const float scale = valid ? smoothed / old_range : 1.0F;
    xyz[3 * i] *= scale;
    xyz[3 * i + 1] *= scale;
    xyz[3 * i + 2] *= scale;
  }
}

}  // namespace

MaskedGaussianSmoother::MaskedGaussianSmoother(const ProjectionOptions& projection,
                                               const SmoothOptions& options)
    : radius_(options.enabled ? std::clamp(options.kernel_size / 2, 0, kMaxRadius) : 0),
      ring_rows_(2 * radius_ + 1),
      ring_r_(static_cast<std::size_t>(ring_rows_) * projection.cols),
      ring_i_(ring_r_.size()),
      ring_m_(ring_r_.size()),
      row_r_(static_cast<std::size_t>(projection.cols)),
      row_i_(row_r_.size()),
      row_m_(row_r_.size()),
      pad_r_(row_r_.size() + 2 * static_cast<std::size_t>(radius_)),
      pad_i_(pad_r_.size()),
      pad_m_(pad_r_.size()) {
  const double sigma = std::max(options.sigma_px, 1e-3);
  for (int k = 0; k <= radius_; ++k) {
    weights_[k] = static_cast<float>(std::exp(-0.5 * k * k / (sigma * sigma)));
  }
}

// Horizontal pass of one row (columns wrap) into its ring slot: range, intensity and mask.
// The row's intensity is zeroed where empty first (so it adds nothing), in the image itself.
void MaskedGaussianSmoother::smooth_row_horizontally(RangeImage& image, int row) {
  const int cols = image.cols;
  const int r = radius_;
  const std::size_t base = static_cast<std::size_t>(row) * cols;
  float* mask = row_m_.data();
  mask_empty(image.range.data() + base, static_cast<std::size_t>(cols), mask,
             image.intensity.data() + base);
  // Wrapped copies of the row, `r` pixels of margin each side, so the taps need no index
  // arithmetic and the loops vectorise.
  float* pad_r = pad_r_.data();
  float* pad_i = pad_i_.data();
  float* pad_m = pad_m_.data();
  const auto wrap_copy = [&](const float* in, float* pad) {
    std::copy(in, in + cols, pad + r);
    std::copy(in + cols - r, in + cols, pad);
    std::copy(in, in + r, pad + r + cols);
  };
  wrap_copy(image.range.data() + base, pad_r);
  wrap_copy(image.intensity.data() + base, pad_i);
  wrap_copy(mask, pad_m);
  const std::size_t slot = static_cast<std::size_t>(row % ring_rows_) * cols;
  float* __restrict out_r = ring_r_.data() + slot;
  float* __restrict out_i = ring_i_.data() + slot;
  float* __restrict out_m = ring_m_.data() + slot;
  switch (r) {
    case 1:
      return horizontal_sums<1>(pad_r + r, pad_i + r, pad_m + r, weights_, cols, out_r, out_i,
                                out_m);
    case 2:
      return horizontal_sums<2>(pad_r + r, pad_i + r, pad_m + r, weights_, cols, out_r, out_i,
                                out_m);
    case 3:
      return horizontal_sums<3>(pad_r + r, pad_i + r, pad_m + r, weights_, cols, out_r, out_i,
                                out_m);
    default:
      return horizontal_sums<4>(pad_r + r, pad_i + r, pad_m + r, weights_, cols, out_r, out_i,
                                out_m);
  }
}

// The vertical sums of a row with all its 2r + 1 taps inside the image, each channel in one pass.
void MaskedGaussianSmoother::vertical_pass(int row, int cols, float* acc_r, float* acc_i,
                                           float* acc_m) const {
  const int r = radius_;
  std::size_t offsets[2 * kMaxRadius + 1];
  float weights[2 * kMaxRadius + 1];
  for (int t = 0; t <= 2 * r; ++t) {
    const int q = row - r + t;
    offsets[t] = static_cast<std::size_t>(q % ring_rows_) * cols;
    weights[t] = weights_[t < r ? r - t : t - r];
  }
  const auto pass = [&](const std::vector<float>& ring, float* out) {
    switch (r) {
      case 1:
        return vertical_sums<1>(ring.data(), offsets, weights, cols, out);
      case 2:
        return vertical_sums<2>(ring.data(), offsets, weights, cols, out);
      case 3:
        return vertical_sums<3>(ring.data(), offsets, weights, cols, out);
      default:
        return vertical_sums<4>(ring.data(), offsets, weights, cols, out);
    }
  };
  pass(ring_r_, acc_r);
  pass(ring_i_, acc_i);
  pass(ring_m_, acc_m);
}

// Row by row: the vertical pass of a row needs the horizontal sums of the 2r + 1 rows around
// it, kept in a ring of that many rows (not three whole-image buffers: 2.6 MB less for the
// caches to hold). A row's horizontal sums are made before any row above it is written: the
// vertical pass writes range and intensity in place.
void MaskedGaussianSmoother::smooth(RangeImage& image) {
  if (radius_ == 0) return;
  const int rows = image.rows;
  const int cols = image.cols;
  const int r = radius_;
  for (int q = 0; q < std::min(r, rows); ++q) smooth_row_horizontally(image, q);
  // Vertical pass (no wrap), written only where a measurement exists.
  float* __restrict acc_r = row_r_.data();
  float* __restrict acc_i = row_i_.data();
  float* __restrict acc_m = row_m_.data();
  for (int row = 0; row < rows; ++row) {
    if (row + r < rows) smooth_row_horizontally(image, row + r);  // its slot held row - r - 1
    // The first tap initialises the sums (0 + w x is w x: every input is >= +0), no clearing.
    const int first = std::max(row - r, 0);
    const int last = std::min(row + r, rows - 1);
    if (last - first == 2 * r) {
      vertical_pass(row, cols, acc_r, acc_i, acc_m);
    } else {  // an edge row: fewer taps
      for (int q = first; q <= last; ++q) {
        const float w = weights_[q < row ? row - q : q - row];
        const std::size_t offset = static_cast<std::size_t>(q % ring_rows_) * cols;
        if (q == first) {
          scaled(acc_r, ring_r_.data() + offset, w, cols);
          scaled(acc_i, ring_i_.data() + offset, w, cols);
          scaled(acc_m, ring_m_.data() + offset, w, cols);
        } else {
          add_scaled(acc_r, ring_r_.data() + offset, w, cols);
          add_scaled(acc_i, ring_i_.data() + offset, w, cols);
          add_scaled(acc_m, ring_m_.data() + offset, w, cols);
        }
      }
    }
    const std::size_t base = static_cast<std::size_t>(row) * cols;
    normalise_row(acc_r, acc_i, acc_m, cols, image.range.data() + base,
                  image.intensity.data() + base, image.xyz[base].data());
  }
}

}  // namespace sightline::perception
