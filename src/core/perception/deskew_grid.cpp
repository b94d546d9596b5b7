#include "sightline/perception/deskew_grid.hpp"

#include <algorithm>
#include <cmath>

namespace sightline::perception {

DeskewGrid::DeskewGrid(std::uint32_t capacity)
    : poses_(std::max<std::uint32_t>(capacity, 2)), has_pose_(poses_.size()) {}

void DeskewGrid::sample(const PoseBuffer& poses, double start_s, double end_s) {
  interval_count_ = 0;
  const double span = end_s - start_s;
  if (!(span > 0.0)) return;  // one instant (or nonsense): every point asks the buffer
  const auto max_intervals = static_cast<double>(poses_.size() - 1);
  const double wanted = std::ceil(span / kMaxSpacingS);
  const auto intervals = static_cast<std::uint32_t>(std::clamp(wanted, 1.0, max_intervals));
  const double spacing = span / intervals;
  for (std::uint32_t j = 0; j <= intervals; ++j) {
    const double t = j == intervals ? end_s : start_s + j * spacing;
    has_pose_[j] = poses.query(t, poses_[j]) == PoseQueryStatus::kOk ? 1 : 0;
  }
  interval_count_ = intervals;
  start_s_ = start_s;
  spacing_s_ = spacing;
}

bool DeskewGrid::segment_at(double time_s, DeskewSegment& out) const {
  if (interval_count_ == 0) return false;
  const double f = (time_s - start_s_) / spacing_s_;
  if (!(f >= 0.0 && f <= interval_count_)) return false;
  const std::uint32_t j = std::min(static_cast<std::uint32_t>(f), interval_count_ - 1);
  if (has_pose_[j] == 0 || has_pose_[j + 1] == 0) return false;
  const TimedPose& a = poses_[j];
  const TimedPose& b = poses_[j + 1];
  const Eigen::Matrix3f ra = a.rotation.toRotationMatrix().cast<float>();
  const Eigen::Matrix3f rb = b.rotation.toRotationMatrix().cast<float>();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      out.column[c][r] = ra(r, c);
      out.step[c][r] = rb(r, c) - ra(r, c);
    }
    out.position_high[r] = static_cast<float>(a.position[r]);
    out.position_low[r] = static_cast<float>(a.position[r] - out.position_high[r]);
    out.step[3][r] = static_cast<float>(b.position[r] - a.position[r]);
  }
  for (int c = 0; c < 4; ++c) out.step[c][3] = 0.0F;
  for (int c = 0; c < 3; ++c) out.column[c][3] = 0.0F;
  out.position_high[3] = out.position_low[3] = 0.0F;
  out.start_s = start_s_ + j * spacing_s_;
  // The last interval also holds the span's end.
  out.end_s = j + 1 == interval_count_ ? std::nextafter(b.time_s, INFINITY)
                                       : start_s_ + (j + 1) * spacing_s_;
  out.inverse_spacing = 1.0 / spacing_s_;
  return true;
}

}  // namespace sightline::perception
