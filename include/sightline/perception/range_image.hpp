#pragma once
// The spherical projection of the window: rows x cols pixels, row 0 at the lowest elevation,
// column 0 at azimuth 0 with azimuth growing clockwise seen from above (as the Velodyne does).
// A pixel with range 0 is empty.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "sightline/perception/perception_options.hpp"

namespace sightline::perception {

struct RangeImage {
  explicit RangeImage(const ProjectionOptions& options)
      : rows(options.rows),
        cols(options.cols),
        range(pixels()),
        intensity(pixels()),
        xyz(pixels(), Eigen::Vector3f::Zero()),
        index(pixels(), -1),
        filled(pixels(), 0) {}

  int rows;
  int cols;
  std::vector<float> range;          // [m], 0 = empty
  std::vector<float> intensity;      // reflectivity byte
  std::vector<Eigen::Vector3f> xyz;  // LiDAR frame [m]
  std::vector<std::int32_t> index;   // point in the frame cloud, -1 = empty or filled
  std::vector<std::uint8_t> filled;  // 1 = value interpolated by the row fill

  std::size_t pixels() const { return static_cast<std::size_t>(rows) * cols; }
  int at(int row, int col) const { return row * cols + col; }
  bool valid(int pixel) const { return range[pixel] > 0.0F; }
  int wrap_col(int col) const { return col < 0 ? col + cols : (col >= cols ? col - cols : col); }
  std::size_t memory_bytes() const {
    return pixels() * (sizeof(float) * 2 + sizeof(Eigen::Vector3f) + sizeof(std::int32_t) + 1);
  }
};

}  // namespace sightline::perception
