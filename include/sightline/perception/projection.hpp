#pragma once
// Spherical projection of a cloud (LiDAR frame) into a range image, keeping per pixel the
// NEAREST return (the reference implementation keeps the farthest by mistake).

#include <cstdint>
#include <span>

#include "sightline/perception/cloud.hpp"
#include "sightline/perception/range_image.hpp"

namespace sightline::perception {

struct ProjectionCounters {
  std::uint32_t projected = 0;  // points that landed in a pixel
  std::uint32_t outside_elevation = 0;
  std::uint32_t outside_range = 0;
  std::uint32_t occupied_pixels = 0;
};

class Projector {
 public:
  explicit Projector(const ProjectionOptions& options);

  ProjectionCounters project(std::span<const CloudPoint> cloud, RangeImage& image) const;

  // Pixel centre angles, for tests and the labeler's step angles.
  double row_step_rad() const { return row_step_rad_; }
  double col_step_rad() const { return col_step_rad_; }
  double elevation_of_row_rad(int row) const;
  double azimuth_of_col_rad(int col) const;  // clockwise from x

 private:
  ProjectionOptions options_;
  double row_step_rad_ = 0.0;
  double col_step_rad_ = 0.0;
  float rows_per_rad_ = 0.0F;
  float cols_per_rad_ = 0.0F;
  float elevation_min_rad_ = 0.0F;
};

}  // namespace sightline::perception
