#include "sightline/mission/perception_step.hpp"

#include <cmath>
#include <initializer_list>

namespace sightline::mission {
namespace {

Vec3 vec(const Eigen::Vector3f& v) {
  return {v.x(), v.y(), v.z()};
}

void fill_cluster_fields(const perception::Cluster& c, ProposalRecord& r) {
  r.center_world = vec(c.center_world);
  r.center_lidar = vec(c.center_lidar);
  r.extent = vec(c.extent_world);
  r.points = c.moments.points;
  r.mean_intensity = c.mean_intensity;
  r.normal_std = c.normal_std;
  r.volume_m3 = c.volume_m3;
  r.thickness_ratio = c.thickness_ratio;
  r.range_m = c.range_m;
}

}  // namespace

ScanRecord scan_record(const Scan& scan) {
  ScanRecord r;
  r.index = scan.index;
  r.start_s = scan.start_time_s;
  r.end_s = scan.end_time_s;
  r.points = static_cast<std::uint32_t>(scan.points.size());
  r.firings = static_cast<std::uint32_t>(scan.firings.size());
  r.lost_packets = scan.lost_packets;
  r.dropped_points = scan.dropped_points;
  r.partial = scan.partial;
  r.overflowed = scan.overflowed;
  return r;
}

PerceptionStep::PerceptionStep(const PerceptionStepOptions& options, time::Clock& clock)
    : options_(options),
      clock_(clock),
      pipeline_(std::make_unique<perception::FramePipeline>(options.perception)),
      poses_(options.perception.poses),
      gate_(options.pose_gate),
      depth_head_(options.perception.projection),
      depth_detector_(options.perception.projection) {
  if (options_.reach) pipeline_->set_proposal_gate(this);
}

bool PerceptionStep::admits(const perception::Cluster& group) const {
  const ReachLimits& reach = *options_.reach;
  ptz::AimRequest request;
  request.center_lidar = group.center_lidar.cast<double>();
  request.object_size_m = static_cast<double>(group.extent_world.cwiseAbs().maxCoeff());
  request.image_fraction = reach.image_fraction;
  ptz::AimResult aim;
  return ptz::aim_at(reach.head, request, aim) == ptz::AimError::kNone &&
         aim.range_m <= reach.max_range_m;
}

void PerceptionStep::push_pose(const perception::TimedPose& pose) {
  if (poses_.push(pose) == perception::PosePushStatus::kOk) {
    ++counters_.poses;
  } else {
    ++counters_.poses_rejected;
  }
}

void PerceptionStep::relocalise() {
  // Scans on the old track that still wait for a pose now precede the buffer: they expire.
  ++counters_.relocalisations;
  poses_.clear();
  for (const perception::TimedPose& p : gate_.new_track()) push_pose(p);
  pipeline_->reset_track();
}

bool PerceptionStep::add_pose(const perception::TimedPose& pose) {
  // A malformed rotation never becomes the gate's reference.
  if (std::abs(pose.rotation.norm() - 1.0) > options_.perception.poses.unit_tolerance) {
    ++counters_.poses_rejected;
    return false;
  }
  switch (gate_.check(pose)) {
    case perception::PoseVerdict::kAccepted:
      push_pose(pose);
      break;
    case perception::PoseVerdict::kRelocalised:
      relocalise();
      return true;
    case perception::PoseVerdict::kJump:
      ++counters_.pose_jumps;
      break;
    case perception::PoseVerdict::kOutOfOrder:
      ++counters_.poses_out_of_order;
      break;
    case perception::PoseVerdict::kDuplicate:
      ++counters_.poses_duplicate;
      break;
  }
  return false;
}

ScanReadiness PerceptionStep::readiness(const Scan& scan, double newest_sensor_time_s) const {
  if (poses_.size() > 0) {
    if (scan.end_time_s < poses_.first_time_s()) return ScanReadiness::kExpired;
    if (poses_.last_time_s() >= scan.end_time_s) return ScanReadiness::kReady;
  }
  return newest_sensor_time_s - scan.end_time_s > options_.max_pose_latency_s
             ? ScanReadiness::kExpired
             : ScanReadiness::kWait;
}

void PerceptionStep::drop_without_pose(const Scan&) {
  ++counters_.scans;
  ++counters_.scans_without_pose;
}

void PerceptionStep::process(const Scan& scan, RecordSink& records, ProposalListener& proposals) {
  ++counters_.scans;
  if (scan.partial) {  // a fraction of a revolution: it would block the next full scan
    ++counters_.scans_partial;
    return;
  }
  if (pipeline_->add_scan(scan, poses_) == perception::Admission::kNoPose) {
    ++counters_.scans_without_pose;
  }
  if (pipeline_->frame_due()) run_frame(records, proposals);
}

void PerceptionStep::retune(const perception::PerceptionOptions& options) {
  pipeline_->retune(options);
}

void PerceptionStep::run_frame(RecordSink& records, ProposalListener& proposals) {
  const time::Duration start = clock_.now();
  const perception::FrameResult& r =
      pipeline_->process_frame([this](perception::Stage stage, auto&& run) {
        const time::Duration t0 = clock_.now();
        run();
        timing_.stage_ms[static_cast<std::size_t>(stage)] =
            time::to_seconds(clock_.now() - t0) * 1e3;
      });
  timing_.total_ms = time::to_seconds(clock_.now() - start) * 1e3;
  ++counters_.frames;
  counters_.out_of_reach += r.groups_not_admitted;

  for (DepthExchange* exchange : {&depth_head_, &depth_detector_}) {
    exchange->back().assign(pipeline_->image(), r.pose, r.frame);
    exchange->publish();
  }

  for (const perception::Cluster& c : r.clusters) {
    cluster_ = ClusterRecord{};
    cluster_.frame = r.frame;
    cluster_.t = r.time_s;
    cluster_.center_world = vec(c.center_world);
    cluster_.center_lidar = vec(c.center_lidar);
    cluster_.extent = vec(c.extent_world);
    cluster_.points = c.moments.points;
    cluster_.mean_intensity = c.mean_intensity;
    cluster_.normal_std = c.normal_std;
    cluster_.volume_m3 = c.volume_m3;
    cluster_.thickness_ratio = c.thickness_ratio;
    cluster_.range_m = c.range_m;
    cluster_.passed = c.passed;
    if (!c.passed) cluster_.rejected_by.set(perception::to_string(c.rejected_by));
    records.cluster(cluster_);
  }
  FrameRecord frame;
  frame.frame = r.frame;
  frame.t = r.time_s;
  frame.window_points = static_cast<std::uint32_t>(r.window_points);
  frame.clusters = static_cast<std::uint32_t>(r.clusters.size());
  frame.proposals = static_cast<std::uint32_t>(r.proposals.size());
  frame.total_ms = timing_.total_ms;
  records.frame(frame);
  if (observer_ != nullptr) observer_->on_frame(*pipeline_, r, timing_);

  for (const perception::Proposal& p : r.proposals) {
    proposal_ = ProposalRecord{};
    proposal_.id = p.id;
    proposal_.frame = r.frame;
    proposal_.t = p.time_s;
    fill_cluster_fields(p.cluster, proposal_);
    proposal_.pose_position = {r.pose.position.x(), r.pose.position.y(), r.pose.position.z()};
    proposal_.pose_rotation_xyzw = {r.pose.rotation.x(), r.pose.rotation.y(), r.pose.rotation.z(),
                                    r.pose.rotation.w()};
    ++counters_.proposals;
    proposals.on_proposal(proposal_);
  }
}

std::size_t PerceptionStep::memory_bytes() const {
  return pipeline_->memory_bytes() + poses_.capacity() * sizeof(perception::TimedPose) +
         6 * static_cast<std::size_t>(options_.perception.projection.rows) *
             static_cast<std::size_t>(options_.perception.projection.cols) * sizeof(float);
}

}  // namespace sightline::mission
