#pragma once
// Ground removal after Bogoslavskyi and Stachniss (2016): per column the inclination of the
// line between a pixel and one below it, Savitzky-Golay smoothed along the column, then a
// growth (the paper's BFS; any visiting order grows the same set) from flat pixels in the
// lowest rows over neighbours of similar inclination.
//
// Made robust where the reference fails:
// - Inclination is measured against the horizontal plane of the gravity direction given by the
//   window's pose (the sensor is tilted on a walking robot), not against the sensor's xy plane.
// - The lower pixel is the nearest one at least min_baseline_m away (not the adjacent row):
//   on a dense accumulated image adjacent floor rows are ~1 cm apart, so 1 cm noise would make
//   the adjacent-row angle random.
// - Growth is capped by an absolute inclination (walls never qualify) and by a height step
//   relative to the horizontal distance (no jump from the floor onto a box top behind an edge),
//   and a pixel's inclination may differ from its baseline partner's by at most max_bend_deg
//   (the foot of a wall bends up a few degrees per row, never 2 cm over 15 cm at once).

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <vector>

#include "sightline/perception/labels.hpp"
#include "sightline/perception/perception_options.hpp"
#include "sightline/perception/range_image.hpp"

namespace sightline::perception {

class GroundRemover {
 public:
  static constexpr int kMaxBaselineRows = 64;
  // The partner search's widest vector (16 floats, AVX-512): rows are padded to whole strips.
  static constexpr int kStripColumns = 16;
  // One row of the partner search, for the CPU's vector width (see ground_remover.cpp).
  using PartnerSearch = bool (*)(const float* __restrict, const float* const* __restrict, int, int,
                                 float, std::int32_t* __restrict, float* __restrict,
                                 float* __restrict, float* __restrict, std::int32_t* __restrict);
  GroundRemover(const ProjectionOptions& projection, const GroundOptions& options);
  // New thresholds; savitzky_golay_window must be the constructor's (its kernel is precomputed),
  // and max_baseline_rows is capped at the constructor's (it sizes the partner search's ring).
  void retune(const GroundOptions& options) { options_ = options; }

  // Writes label::kGround or label::kNone into every valid pixel of `labels`, label::kEmpty into
  // the others. `up` is the unit up direction (against gravity) in the LiDAR frame.
  std::uint32_t remove(const RangeImage& image, const Eigen::Vector3f& up,
                       std::vector<std::int32_t>& labels);

  // Smoothed inclination per pixel [rad], NaN where undefined (valid after remove()).
  const std::vector<float>& inclination() const { return smoothed_; }
  std::size_t memory_bytes() const {
    return (raw_.size() + smoothed_.size() + row_d_.size() + planes_.size()) * sizeof(float) +
           (partner_.size() + offset_.size() + unmatched_at_.size() + lone_cols_.size() +
            stack_.size() + seen_.size() + is_seed_.size()) *
               sizeof(std::int32_t);
  }

 private:
  void compute_inclination(const RangeImage& image, const Eigen::Vector3f& up);
  void smooth_columns(int rows, int cols);
  // At most what the row ring was built for: a retune cannot grow it (the config allows 1 to
  // kMaxBaselineRows; with_tunables keeps the running value).
  int max_baseline_rows() const {
    return std::clamp(options_.max_baseline_rows, 1, ring_rows_ - 1);
  }
  static int strip_stride(int cols) {
    return (cols + kStripColumns - 1) / kStripColumns * kStripColumns;
  }

  GroundOptions options_;
  int ring_rows_;  // rows the partner search's ring holds: max_baseline_rows + 1 at construction
  std::vector<float> raw_;
  std::vector<float> smoothed_;
  std::vector<std::int32_t> partner_;  // the pixel the inclination was measured against
  std::vector<float> row_d_;           // one row of x - x_partner, as x, y, z arrays
  // The partner search, one row at a time in strips of kStripColumns: per column the row offset of
  // its partner (0: none below); the last max_baseline_rows + 1 rows as x, y, z arrays (x NaN where
  // there is no measurement).
  std::vector<std::int32_t> offset_;
  std::vector<std::int32_t> unmatched_at_;  // per column 1: a valid pixel with no partner below
  std::vector<std::int32_t> lone_cols_;     // the columns where unmatched_at_ is 1
  std::vector<float> planes_;
  std::vector<std::int32_t> stack_;  // the growth's pixels still to visit, one slot per pixel
  // The seed search, per column: valid pixels seen from the bottom, whether this row's is a seed.
  std::vector<std::int32_t> seen_;
  std::vector<std::int32_t> is_seed_;
  PartnerSearch search_partners_;
  float coefficients_[9] = {};
  int half_window_ = 0;
};

}  // namespace sightline::perception
