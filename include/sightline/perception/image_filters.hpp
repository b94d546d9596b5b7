#pragma once
// The image stages between projection and ground removal: row fill, masked Gaussian smoothing
// and normals. Each owns its scratch buffers, sized at construction.

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "sightline/perception/perception_options.hpp"
#include "sightline/perception/range_image.hpp"

namespace sightline::perception {

// Fills empty pixels from the nearest valid rows above and below in the same column (linear in
// the row index, i.e. bilinear with the column fixed), but never across a gap wider than
// max_gap_rows or a depth discontinuity. Only measured pixels serve as anchors.
class RowFiller {
 public:
  RowFiller(const ProjectionOptions& projection, const FillOptions& options);
  void retune(const FillOptions& options) { options_ = options; }
  std::uint32_t fill(RangeImage& image);  // returns the number of filled pixels

 private:
  FillOptions options_;
  std::vector<int> last_valid_row_;  // per column
  std::vector<float> last_range_;    // per column: range of that row
  std::vector<int> anchor_;          // per column of the current row: lower end of a gap, or -1
  std::vector<int> gap_cols_;        // the current row's columns that close a gap
};

// Gaussian smoothing of range and intensity where each output is the weighted mean of the valid
// pixels under the kernel only, so empty pixels never pull values toward zero; empty pixels stay
// empty. Separable (exact for a masked Gaussian: numerator and weight are both separable), with
// the columns wrapping at 360 deg. xyz is moved along its ray to the smoothed range.
class MaskedGaussianSmoother {
 public:
  MaskedGaussianSmoother(const ProjectionOptions& projection, const SmoothOptions& options);
  void smooth(RangeImage& image);
  int radius() const { return radius_; }
  std::size_t memory_bytes() const {
    return sizeof(float) * (3 * ring_r_.size() + 3 * row_r_.size() + 3 * pad_r_.size());
  }

 private:
  void smooth_row_horizontally(RangeImage& image, int row);
  void vertical_pass(int row, int cols, float* acc_r, float* acc_i, float* acc_m) const;

  static constexpr int kMaxRadius = 4;
  int radius_ = 0;
  int ring_rows_ = 1;
  float weights_[10] = {};
  // Horizontal sums of the last 2 radius + 1 rows (row q in slot q % ring_rows_), per channel.
  std::vector<float> ring_r_;
  std::vector<float> ring_i_;
  std::vector<float> ring_m_;
  std::vector<float> row_r_;  // one row of scratch per channel
  std::vector<float> row_i_;
  std::vector<float> row_m_;
  std::vector<float> pad_r_;  // a row with wrapped margins, per channel
  std::vector<float> pad_i_;
  std::vector<float> pad_m_;
};

// Normal per pixel: mean of the unit cross products of the available pairs of neighbouring
// pixels (right-up, up-left, left-down, down-right), each turned toward the sensor. Zero where
// no pair exists. Neighbours across a depth jump are not used.
class NormalEstimator {
 public:
  NormalEstimator(const ProjectionOptions& projection, const NormalOptions& options);
  void retune(const NormalOptions& options) { options_ = options; }
  void estimate(const RangeImage& image, std::vector<Eigen::Vector3f>& normals) const;
  // The normals of the listed pixels only (in image order), the same bits as estimate() gives
  // them; the other entries are left as they are. The frame needs normals only inside clusters:
  // a few percent of the image underground, more in a bright town. Rows dense in listed pixels
  // are computed whole, vectorised, the others pixel by pixel.
  void estimate_at(const RangeImage& image, std::span<const std::int32_t> pixels,
                   std::vector<Eigen::Vector3f>& normals) const;

 private:
  void estimate_pixel(const RangeImage& image, int row, int col,
                      std::vector<Eigen::Vector3f>& normals) const;

  NormalOptions options_;
  // Row scratch of estimate() and estimate_at() (const calls that allocate nothing): xyz of
  // three image rows as separate x, y, z arrays, and one row of normals.
  mutable std::vector<float> rows_xyz_;
  mutable std::vector<float> row_normals_;
};

}  // namespace sightline::perception
