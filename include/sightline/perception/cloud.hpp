#pragma once
// A point of the accumulated window: position [m] in the frame the container says, and the
// calibrated reflectivity byte as a float.

#include <cstdint>
#include <span>
#include <vector>

namespace sightline::perception {

struct CloudPoint {
  float x = 0.0F;
  float y = 0.0F;
  float z = 0.0F;
  float intensity = 0.0F;
};

// A preallocated cloud: `points` has its capacity fixed at construction; `size` are in use.
struct Cloud {
  explicit Cloud(std::size_t capacity = 0) : points(capacity) {}
  std::vector<CloudPoint> points;
  std::size_t size = 0;

  std::span<const CloudPoint> view() const { return {points.data(), size}; }
  std::size_t capacity() const { return points.size(); }
};

}  // namespace sightline::perception
