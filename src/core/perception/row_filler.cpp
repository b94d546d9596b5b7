#include <algorithm>
#include <cmath>
#include <cstdint>

#include "sightline/perception/fast_math.hpp"
#include "sightline/perception/image_filters.hpp"
#include "sightline/perception/index_list.hpp"

namespace sightline::perception {

namespace {

// One row, all columns (vectorised): whether this row's measured pixel closes a fillable gap in
// its column (the column's last measured row at most max_gap rows below it and more than one,
// no depth discontinuity between the two); `anchor` gets that lower row or -1. Then every
// measured pixel becomes its column's last measured row and range.
[[gnu::noinline]] SIGHTLINE_VECTOR_CLONES void find_gaps(const float* __restrict range, int cols,
                                                         int row, int max_gap, float max_jump,
                                                         int* __restrict last_row,
                                                         float* __restrict last_range,
                                                         int* __restrict anchor) {
  for (int col = 0; col < cols; ++col) {
    const float rb = range[col];
    const float ra = last_range[col];
    const int last = last_row[col];
    const bool valid = rb > 0.0F;
    const int gap = row - last - 1;
    const bool jump = std::fabs(ra - rb) > max_jump * std::min(ra, rb);  // depth discontinuity
    const bool fill = valid & (last >= 0) & (gap >= 1) & (gap <= max_gap) & !jump;
    anchor[col] = fill ? last : -1;
    last_row[col] = valid ? row : last;
    last_range[col] = valid ? rb : ra;
  }
}

}  // namespace

RowFiller::RowFiller(const ProjectionOptions& projection, const FillOptions& options)
    : options_(options),
      last_valid_row_(static_cast<std::size_t>(projection.cols), -1),
      last_range_(last_valid_row_.size(), 0.0F),
      anchor_(last_valid_row_.size(), -1),
      gap_cols_(last_valid_row_.size()) {}

std::uint32_t RowFiller::fill(RangeImage& image) {
  if (!options_.enabled) return 0;
  std::fill(last_valid_row_.begin(), last_valid_row_.end(), -1);
  const int cols = image.cols;
  const float max_jump = static_cast<float>(options_.max_range_ratio_jump);
  std::uint32_t filled = 0;
  float* range = image.range.data();
  float* intensity = image.intensity.data();
  Eigen::Vector3f* xyz = image.xyz.data();
  std::int32_t* index = image.index.data();
  std::uint8_t* filled_mark = image.filled.data();
  // Row-major walk (cache friendly); each column remembers its last measured row.
  for (int row = 0; row < image.rows; ++row) {
    find_gaps(image.range.data() + static_cast<std::size_t>(row) * cols, cols, row,
              options_.max_gap_rows, max_jump, last_valid_row_.data(), last_range_.data(),
              anchor_.data());
    // The columns whose pixel closes a gap (gaps come irregularly along a row).
    const auto gaps = static_cast<int>(list_indices_above(
        anchor_.data(), static_cast<std::size_t>(cols), -1, 0, gap_cols_.data()));
    for (int g = 0; g < gaps; ++g) {
      const int col = gap_cols_[g];
      const int last = anchor_[col];
      const int gap = row - last - 1;
      const int a = last * cols + col;
      const int b = row * cols + col;
      // The two ends in locals: the writes below could alias them for the compiler, which would
      // then reload all ten values for every filled pixel.
      const float ra = range[a];
      const float rb = range[b];
      const float ia = intensity[a];
      const float ib = intensity[b];
      const Eigen::Vector3f xa = xyz[a];
      const Eigen::Vector3f xb = xyz[b];
      const float span = static_cast<float>(gap + 1);
      for (int k = 1; k <= gap; ++k) {
        const float u = static_cast<float>(k) / span;
        const int p = (last + k) * cols + col;
        range[p] = ra + u * (rb - ra);
        intensity[p] = ia + u * (ib - ia);
        xyz[p] = xa + u * (xb - xa);
        index[p] = -1;
        filled_mark[p] = 1;
      }
      filled += static_cast<std::uint32_t>(gap);
    }
  }
  return filled;
}

}  // namespace sightline::perception
