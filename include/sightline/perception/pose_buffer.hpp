#pragma once
// A fixed-capacity, time-ordered buffer of poses (the odometry stream), interpolated at any time
// inside its span. A query outside the span or across a gap longer than the limit is an error
// value, never a guess. When full, the oldest pose is dropped.

#include <cstdint>
#include <vector>

#include "sightline/perception/perception_options.hpp"
#include "sightline/perception/pose.hpp"

namespace sightline::perception {

enum class PoseQueryStatus { kOk, kEmpty, kBeforeSpan, kAfterSpan, kGap };
enum class PosePushStatus { kOk, kNotIncreasing, kNonUnitQuaternion };

const char* to_string(PoseQueryStatus status);

class PoseBuffer {
 public:
  explicit PoseBuffer(const PoseBufferOptions& options);

  PosePushStatus push(const TimedPose& pose);
  PoseQueryStatus query(double time_s, TimedPose& out) const;

  std::uint32_t size() const { return size_; }
  std::uint32_t capacity() const { return static_cast<std::uint32_t>(poses_.size()); }
  double first_time_s() const { return at(0).time_s; }
  double last_time_s() const { return at(size_ - 1).time_s; }
  const TimedPose& at(std::uint32_t i) const { return poses_[(head_ + i) % poses_.size()]; }
  void clear() {
    size_ = 0;
    head_ = 0;
  }

 private:
  PoseBufferOptions options_;
  std::vector<TimedPose> poses_;
  std::uint32_t head_ = 0;  // index of the oldest pose
  std::uint32_t size_ = 0;
};

}  // namespace sightline::perception
