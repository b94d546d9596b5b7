#pragma once
// The poses of one scan sampled on an even time grid, so that deskewing a point costs a linear
// blend of its two neighbouring samples instead of a search of the pose buffer and a slerp.
//
// The samples are at most 0.5 ms apart. In 0.5 ms a robot turning at 3 rad/s turns 1.5 mrad,
// and the linear blend of two rotation matrices that close departs from their slerp by under
// (1.5e-3)^2 / 8, about 3e-7: 0.03 mm at 100 m. Positions are interpolated linearly either way.
// An interval whose end has no pose (outside the odometry's span, or in a gap) is marked, and
// its points go back to the pose buffer one by one, which keeps the buffer's rules exactly.

#include <Eigen/Core>
#include <cstdint>
#include <cstring>
#include <vector>

#include "sightline/perception/cloud.hpp"
#include "sightline/perception/pose_buffer.hpp"

namespace sightline::perception {

// One interval of the grid, ready to place points: the blended transform's columns, four
// floats each (the fourth is 0), so that the arithmetic is vector arithmetic on any target
// Eigen vectorises for.
struct DeskewSegment {
  Eigen::Vector4f column[3];      // the rotation's columns at the interval's start
  Eigen::Vector4f position_low;   // position - position_high
  Eigen::Vector4f step[4];        // the change of the columns and the position to its end
  Eigen::Vector4f position_high;  // the position's float
  double start_s = 0.0;
  double end_s = -1.0;  // empty: holds no time
  double inverse_spacing = 0.0;

  bool holds(double time_s) const { return time_s >= start_s && time_s < end_s; }

  // The point (x, y, z) of the LiDAR frame at time_s (held by this segment) in the world frame,
  // its intensity left as it is. The position's float is added last, to a sum small enough to
  // be nearly exact, so the result is rounded once, as a double sum would be.
  void to_world(double time_s, float x, float y, float z, CloudPoint& out) const {
    const float u = static_cast<float>((time_s - start_s) * inverse_spacing);
    const Eigen::Vector4f near_origin =
        (column[0] + u * step[0]) * x + (column[1] + u * step[1]) * y +
        (column[2] + u * step[2]) * z + (position_low + u * step[3]);
    const Eigen::Vector4f world = near_origin + position_high;
    const float intensity = out.intensity;
    std::memcpy(static_cast<void*>(&out), world.data(), sizeof out);  // one 16-byte store
    out.intensity = intensity;
  }
};

class DeskewGrid {
 public:
  static constexpr double kMaxSpacingS = 0.5e-3;
  static constexpr std::uint32_t kDefaultCapacity = 512;

  // Room for `capacity` samples (at least 2): a scan longer than (capacity - 1) / 2 ms gets
  // wider spacing, never an allocation.
  explicit DeskewGrid(std::uint32_t capacity = kDefaultCapacity);

  // Samples `poses` evenly from start_s to end_s, both included.
  void sample(const PoseBuffer& poses, double start_s, double end_s);

  // The interval holding time_s. False when time_s is outside the sampled span or its interval
  // lacks a pose: ask the pose buffer instead.
  bool segment_at(double time_s, DeskewSegment& out) const;

  std::uint32_t samples() const { return interval_count_ == 0 ? 0 : interval_count_ + 1; }
  std::uint32_t capacity() const { return static_cast<std::uint32_t>(poses_.size()); }
  // What a grid of `capacity` samples preallocates.
  static std::size_t memory_bytes(std::uint32_t capacity = kDefaultCapacity) {
    const std::size_t samples = capacity < 2 ? 2 : capacity;
    return samples * (sizeof(TimedPose) + sizeof(std::uint8_t));
  }

 private:
  std::vector<TimedPose> poses_;
  std::vector<std::uint8_t> has_pose_;
  std::uint32_t interval_count_ = 0;
  double start_s_ = 0.0;
  double spacing_s_ = 0.0;
};

}  // namespace sightline::perception
