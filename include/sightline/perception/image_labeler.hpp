#pragma once
// Algorithm 1 "Image Labeling": BFS over the range image (4-neighbourhood, columns wrapping at
// 360 deg). A neighbour joins when the depth angle
//   beta = atan(d2 sin(alpha) / (d1 - d2 cos(alpha))),  d1 = max range, d2 = min range,
// exceeds beta_min; in the intensity modes it must also be brighter than I_min (else it is
// background) and within I_n of the current pixel. beta > beta_min is evaluated without any
// trigonometry: it is equivalent to d2 / d1 > tan(beta_min) / (sin(alpha) + tan(beta_min)
// cos(alpha)), a ratio precomputed per step (row step and column step).

#include <cstdint>
#include <vector>

#include "sightline/perception/labels.hpp"
#include "sightline/perception/perception_options.hpp"
#include "sightline/perception/range_image.hpp"

namespace sightline::perception {

struct LabelCounters {
  std::uint32_t clusters = 0;    // components kept (ids 1..clusters)
  std::uint32_t speckles = 0;    // components below min_cluster_points
  std::uint32_t overflowed = 0;  // components beyond max_clusters
  std::uint32_t background = 0;  // pixels failing I_min
};

class ImageLabeler {
 public:
  ImageLabeler(const ProjectionOptions& projection, const LabelOptions& options);
  // New beta_min, I_min, I_n, mode, min_cluster_points; projection and max_clusters must be the
  // constructor's.
  void retune(const ProjectionOptions& projection, const LabelOptions& options);

  // `labels` comes from ground removal (kNone for pixels to label). Assigns cluster ids.
  LabelCounters label(const RangeImage& image, std::vector<std::int32_t>& labels);

  // Seed column of each cluster id (index id-1): the column wrap reference for the angular box.
  const std::vector<std::int32_t>& seed_cols() const { return seed_cols_; }
  float row_ratio() const { return row_ratio_; }
  float col_ratio() const { return col_ratio_; }

 private:
  LabelOptions options_;
  float row_ratio_ = 0.0F;               // d2/d1 must exceed this across a row step
  float col_ratio_ = 0.0F;               // ... across a column step
  std::vector<std::int32_t> component_;  // pixels of the component being grown
  std::vector<std::int32_t> seed_cols_;
  std::vector<std::int32_t> unlabelled_;  // the scanned row's unlabelled pixels
};

}  // namespace sightline::perception
