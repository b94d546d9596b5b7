#include <algorithm>
#include <cmath>

#include "sightline/perception/image_filters.hpp"

namespace sightline::perception {

RowFiller::RowFiller(const ProjectionOptions& projection, const FillOptions& options)
    : options_(options), last_valid_row_(static_cast<std::size_t>(projection.cols), -1) {}

std::uint32_t RowFiller::fill(RangeImage& image) {
  if (!options_.enabled) return 0;
  std::fill(last_valid_row_.begin(), last_valid_row_.end(), -1);
  const int cols = image.cols;
  const float max_jump = static_cast<float>(options_.max_range_ratio_jump);
  std::uint32_t filled = 0;
  // Row-major walk (cache friendly); each column remembers its last measured row.
  for (int row = 0; row < image.rows; ++row) {
    for (int col = 0; col < cols; ++col) {
      const int b = row * cols + col;
      if (!image.valid(b)) continue;
      const int last = last_valid_row_[col];
      last_valid_row_[col] = row;
      const int gap = row - last - 1;
      if (last < 0 || gap < 1 || gap > options_.max_gap_rows) continue;
      const int a = last * cols + col;
      const float ra = image.range[a];
      const float rb = image.range[b];
      if (std::fabs(ra - rb) > max_jump * std::min(ra, rb)) continue;  // depth discontinuity
      const float span = static_cast<float>(gap + 1);
      for (int k = 1; k <= gap; ++k) {
        const float u = static_cast<float>(k) / span;
        const int p = (last + k) * cols + col;
        image.range[p] = ra + u * (rb - ra);
        image.intensity[p] = image.intensity[a] + u * (image.intensity[b] - image.intensity[a]);
        image.xyz[p] = image.xyz[a] + u * (image.xyz[b] - image.xyz[a]);
        image.index[p] = -1;
        image.filled[p] = 1;
        ++filled;
      }
    }
  }
  return filled;
}

}  // namespace sightline::perception
