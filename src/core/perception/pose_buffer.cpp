#include "sightline/perception/pose_buffer.hpp"

#include <cmath>

namespace sightline::perception {

const char* to_string(PoseQueryStatus status) {
  switch (status) {
    case PoseQueryStatus::kOk:
      return "ok";
    case PoseQueryStatus::kEmpty:
      return "no odometry received";
    case PoseQueryStatus::kBeforeSpan:
      return "time before the first odometry pose";
    case PoseQueryStatus::kAfterSpan:
      return "time after the last odometry pose";
    case PoseQueryStatus::kGap:
      return "odometry gap longer than poses.max_gap_s";
  }
  return "unknown";
}

PoseBuffer::PoseBuffer(const PoseBufferOptions& options)
    : options_(options), poses_(options.capacity > 0 ? options.capacity : 1) {}

PosePushStatus PoseBuffer::push(const TimedPose& pose) {
  if (std::abs(pose.rotation.norm() - 1.0) > options_.unit_tolerance) {
    return PosePushStatus::kNonUnitQuaternion;
  }
  if (size_ > 0 && !(pose.time_s > last_time_s())) return PosePushStatus::kNotIncreasing;
  const auto cap = static_cast<std::uint32_t>(poses_.size());
  if (size_ == cap) {
    poses_[head_] = pose;  // overwrite the oldest
    head_ = (head_ + 1) % cap;
  } else {
    poses_[(head_ + size_) % cap] = pose;
    ++size_;
  }
  return PosePushStatus::kOk;
}

PoseQueryStatus PoseBuffer::query(double time_s, TimedPose& out) const {
  if (size_ == 0) return PoseQueryStatus::kEmpty;
  if (time_s < first_time_s()) return PoseQueryStatus::kBeforeSpan;
  if (time_s > last_time_s()) return PoseQueryStatus::kAfterSpan;
  // First pose with time >= time_s (binary search over the ring in logical order).
  std::uint32_t lo = 0;
  std::uint32_t hi = size_ - 1;
  while (lo < hi) {
    const std::uint32_t mid = lo + (hi - lo) / 2;
    if (at(mid).time_s < time_s) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  const TimedPose& b = at(lo);
  if (b.time_s == time_s || lo == 0) {
    out = b;
    out.time_s = time_s;
    return PoseQueryStatus::kOk;
  }
  const TimedPose& a = at(lo - 1);
  if (b.time_s - a.time_s > options_.max_gap_s) return PoseQueryStatus::kGap;
  out = interpolate(a, b, time_s);
  return PoseQueryStatus::kOk;
}

}  // namespace sightline::perception
