#include "sightline/planner/waypoint_planner.hpp"

#include <algorithm>

namespace sightline::planner {
namespace {
constexpr double kRadPerDeg = std::numbers::pi / 180.0;
}

const char* skip_reason_name(SkipReason reason) {
  switch (reason) {
    case SkipReason::kNone:
      return "none";
    case SkipReason::kAlreadyObserved:
      return "already observed";
    case SkipReason::kPanOutOfRange:
      return "pan out of range";
    case SkipReason::kTiltOutOfRange:
      return "tilt out of range";
    case SkipReason::kTooClose:
      return "too close";
    case SkipReason::kTooFar:
      return "too far";
    case SkipReason::kQueueFull:
      return "queue full";
  }
  return "unknown";
}

Eigen::Isometry3d camera_in_lidar(const ptz::HeadModel& model, const ptz::PtzPose& pose) {
  // Pan about the head's z (left positive), then tilt about the panned y; tilting up is a
  // negative rotation about y in a frame with x forward and z up.
  return model.T_lidar_ptz *
         Eigen::AngleAxisd(pose.pan_deg * kRadPerDeg, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(-pose.tilt_deg * kRadPerDeg, Eigen::Vector3d::UnitY());
}

WaypointPlanner::WaypointPlanner(const ptz::HeadModel& head, const PlannerConfig& config)
    : head_(head), config_(config), map_(config.map), queue_(config.queue) {}

double WaypointPlanner::max_wide_range_m(const Eigen::Vector3d& extent_m) const {
  const double size = extent_m.cwiseAbs().maxCoeff();
  return config_.resolved_range_wide_m * std::min(size / config_.resolved_object_size_m, 1.0);
}

PlanResult WaypointPlanner::evaluate(const ProposalView& p) const {
  PlanResult r;
  ptz::AimRequest request;
  request.center_lidar = p.center_lidar;
  request.object_size_m = p.extent_m.cwiseAbs().maxCoeff();
  request.image_fraction = config_.image_fraction;
  ptz::AimResult aim;
  switch (ptz::aim_at(head_, request, aim)) {
    case ptz::AimError::kNone:
      break;
    case ptz::AimError::kTooClose:
      r.skip = SkipReason::kTooClose;
      return r;
    case ptz::AimError::kPanOutOfRange:
      r.skip = SkipReason::kPanOutOfRange;
      return r;
    case ptz::AimError::kTiltOutOfRange:
      r.skip = SkipReason::kTiltOutOfRange;
      return r;
  }
  Waypoint& w = r.waypoint;
  w.pose = aim.pose;
  w.proposal_id = p.id;
  w.center_lidar = p.center_lidar;
  w.center_world = p.center_world;
  w.range_m = aim.range_m;
  w.hfov_deg = aim.hfov_deg;
  w.vfov_deg = ptz::vfov_deg_for_hfov(aim.hfov_deg, head_.image_aspect);
  w.angular_radius_deg = std::atan2(request.object_size_m / 2.0, aim.range_m) / kRadPerDeg;
  w.created_s = p.t_s;
  w.extent_m = p.extent_m;
  w.eye_world = p.T_world_lidar * head_.T_lidar_ptz.translation();
  if (aim.range_m > config_.max_range_m) {
    r.skip = SkipReason::kTooFar;
    return r;
  }
  r.coverage =
      map_.visible_coverage(w.eye_world, p.center_world, p.extent_m, max_wide_range_m(p.extent_m));
  const int needed = std::min(config_.min_unobserved_voxels, std::max(r.coverage.voxels, 1));
  if (r.coverage.unobserved < needed) r.skip = SkipReason::kAlreadyObserved;
  return r;
}

PlanResult WaypointPlanner::plan(const ProposalView& p) {
  ++counters_.proposals;
  PlanResult r = evaluate(p);
  if (r.skip == SkipReason::kAlreadyObserved) ++counters_.already_observed;
  if (r.skip == SkipReason::kPanOutOfRange || r.skip == SkipReason::kTiltOutOfRange ||
      r.skip == SkipReason::kTooClose || r.skip == SkipReason::kTooFar) {
    ++counters_.out_of_reach;
  }
  if (r.skip != SkipReason::kNone) return r;
  r.waypoint.id = next_id_;
  std::uint32_t merged_into = 0;
  switch (queue_.push(r.waypoint, &merged_into)) {
    case PushResult::kQueued:
      r.waypoint_id = next_id_++;
      ++counters_.planned;
      break;
    case PushResult::kMerged:
      r.merged = true;
      r.waypoint_id = merged_into;
      ++counters_.merged;
      break;
    case PushResult::kFull:
      r.skip = SkipReason::kQueueFull;
      break;
  }
  return r;
}

void WaypointPlanner::restart_track() {
  ++counters_.track_restarts;
  counters_.dropped_at_restart += queue_.size();
  queue_.clear();
  map_.clear();
}

bool WaypointPlanner::next(double now_s, Waypoint& out) {
  while (queue_.pop(now_s, out)) {
    const BoxCoverage c = map_.visible_coverage(out.eye_world, out.center_world, out.extent_m,
                                                max_wide_range_m(out.extent_m));
    const int needed = std::min(config_.min_unobserved_voxels, std::max(c.voxels, 1));
    if (c.unobserved >= needed) return true;
    ++counters_.skipped_at_pop;
  }
  return false;
}

bool WaypointPlanner::next(double now_s, const Eigen::Isometry3d& T_world_lidar_now,
                           Waypoint& out) {
  while (next(now_s, out)) {
    ptz::AimRequest request;
    request.center_lidar = T_world_lidar_now.inverse() * out.center_world;
    request.object_size_m = out.extent_m.cwiseAbs().maxCoeff();
    request.image_fraction = config_.image_fraction;
    ptz::AimResult aim;
    if (ptz::aim_at(head_, request, aim) != ptz::AimError::kNone) {
      ++counters_.out_of_reach_at_pop;
      continue;
    }
    out.pose = aim.pose;
    out.center_lidar = request.center_lidar;
    out.range_m = aim.range_m;
    out.hfov_deg = aim.hfov_deg;
    out.vfov_deg = ptz::vfov_deg_for_hfov(aim.hfov_deg, head_.image_aspect);
    out.eye_world = T_world_lidar_now * head_.T_lidar_ptz.translation();
    return true;
  }
  return false;
}

}  // namespace sightline::planner
