#include <algorithm>
#include <cmath>

#include "sightline/perception/image_filters.hpp"

namespace sightline::perception {

MaskedGaussianSmoother::MaskedGaussianSmoother(const ProjectionOptions& projection,
                                               const SmoothOptions& options)
    : radius_(options.enabled ? std::clamp(options.kernel_size / 2, 0, 4) : 0),
      range_sum_(static_cast<std::size_t>(projection.rows) * projection.cols),
      intensity_sum_(range_sum_.size()),
      weight_sum_(range_sum_.size()) {
  const double sigma = std::max(options.sigma_px, 1e-3);
  for (int k = 0; k <= radius_; ++k) {
    weights_[k] = static_cast<float>(std::exp(-0.5 * k * k / (sigma * sigma)));
  }
}

void MaskedGaussianSmoother::smooth(RangeImage& image) {
  if (radius_ == 0) return;
  const int rows = image.rows;
  const int cols = image.cols;
  // Horizontal pass, columns wrapping: sums of w*v and of w over valid pixels.
  for (int row = 0; row < rows; ++row) {
    const int base = row * cols;
    for (int col = 0; col < cols; ++col) {
      float rs = 0.0F;
      float is = 0.0F;
      float ws = 0.0F;
      for (int k = -radius_; k <= radius_; ++k) {
        int c = col + k;
        c = c < 0 ? c + cols : (c >= cols ? c - cols : c);
        const float r = image.range[base + c];
        if (r > 0.0F) {
          const float w = weights_[k < 0 ? -k : k];
          rs += w * r;
          is += w * image.intensity[base + c];
          ws += w;
        }
      }
      range_sum_[base + col] = rs;
      intensity_sum_[base + col] = is;
      weight_sum_[base + col] = ws;
    }
  }
  // Vertical pass (no wrap), written only where a measurement exists.
  for (int row = 0; row < rows; ++row) {
    const int lo = std::max(0, row - radius_);
    const int hi = std::min(rows - 1, row + radius_);
    for (int col = 0; col < cols; ++col) {
      const int p = row * cols + col;
      const float old_range = image.range[p];
      if (old_range <= 0.0F) continue;
      float rs = 0.0F;
      float is = 0.0F;
      float ws = 0.0F;
      for (int r = lo; r <= hi; ++r) {
        const float w = weights_[r > row ? r - row : row - r];
        const int q = r * cols + col;
        rs += w * range_sum_[q];
        is += w * intensity_sum_[q];
        ws += w * weight_sum_[q];
      }
      const float range = rs / ws;  // ws > 0: the pixel itself is valid
      image.range[p] = range;
      image.intensity[p] = is / ws;
      image.xyz[p] *= range / old_range;
    }
  }
}

}  // namespace sightline::perception
