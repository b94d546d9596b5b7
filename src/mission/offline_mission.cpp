#include "sightline/mission/offline_mission.hpp"

namespace sightline::mission {

std::optional<perception::TimedPose> BufferPoseSource::pose_at(double t_s) const {
  if (poses_.size() == 0) return std::nullopt;
  if (t_s > poses_.last_time_s()) return poses_.at(poses_.size() - 1);
  if (t_s < poses_.first_time_s()) return poses_.at(0);
  perception::TimedPose pose;
  if (poses_.query(t_s, pose) != perception::PoseQueryStatus::kOk) return std::nullopt;
  return pose;
}

OfflineMission::OfflineMission(PerceptionStep& perception, HeadStep& head, DetectionStep* detection,
                               RecordSink& records)
    : perception_(perception), head_(head), detection_(detection), records_(records) {
  head_.set_depth(&perception_.depth_for_head());
}

void OfflineMission::add_static_camera(OfflineStaticCamera camera, double rate_hz) {
  statics_.push_back(std::move(camera));
  static_period_s_ = rate_hz > 0.0 ? 1.0 / rate_hz : 0.0;
}

void OfflineMission::set_odometry(std::span<const perception::TimedPose> poses,
                                  double lookahead_s) {
  odometry_ = poses;
  next_pose_ = 0;
  lookahead_s_ = lookahead_s;
}

void OfflineMission::catch_up(double sensor_now_s) {
  sensor_now_s_ = sensor_now_s;
  while (head_.advance(sensor_now_s, records_, *this)) {
  }
}

void OfflineMission::capture_static(double t_s) {
  if (statics_.empty() || detection_ == nullptr || static_period_s_ <= 0.0) return;
  if (!next_static_s_) next_static_s_ = t_s;
  while (*next_static_s_ <= t_s) {
    const double t = *next_static_s_;
    next_static_s_ = t + static_period_s_;
    const std::optional<perception::TimedPose> robot =
        BufferPoseSource(perception_.poses()).pose_at(t);
    if (!robot) continue;
    for (OfflineStaticCamera& camera : statics_) {
      if (!camera.capture(t, frame_)) continue;
      detection_->process_static(camera.name, camera.geometry, frame_, *robot, t,
                                 perception_.depth_for_detector().newest(), records_);
    }
  }
}

void OfflineMission::on_scan(const Scan& scan) {
  while (next_pose_ < odometry_.size() &&
         odometry_[next_pose_].time_s <= scan.end_time_s + lookahead_s_) {
    const perception::TimedPose& pose = odometry_[next_pose_++];
    if (perception_.add_pose(pose)) head_.restart_track(pose.time_s);
  }
  records_.scan(scan_record(scan));
  catch_up(scan.end_time_s);
  capture_static(scan.end_time_s);
  // The poses a lookahead past the scan are in: a scan they do not cover never will be.
  if (perception_.readiness(scan, scan.end_time_s) == ScanReadiness::kReady) {
    perception_.process(scan, records_, *this);
  } else {
    perception_.drop_without_pose(scan);
  }
}

void OfflineMission::finish() {
  catch_up(sensor_now_s_);
}

void OfflineMission::on_proposal(const ProposalRecord& proposal) {
  head_.plan(proposal, records_);
}

void OfflineMission::on_settled(const SettledView& view, drivers::CapturedFrame* slot) {
  if (detection_ != nullptr) {
    detection_->process_view(view, view.frame_captured ? slot : nullptr,
                             perception_.depth_for_detector().newest(), records_, *this);
  }
}

void OfflineMission::on_capture(const CaptureReport& capture) {
  head_.on_capture(capture, perception_.depth_for_head().newest());
}

}  // namespace sightline::mission
