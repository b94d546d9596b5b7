#include "sightline/mission/head_step.hpp"

#include <algorithm>

namespace sightline::mission {
namespace {

Eigen::Vector3d vec(const Vec3& a) {
  return {a[0], a[1], a[2]};
}

Vec3 arr(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

perception::TimedPose pose_of(const ProposalRecord& p) {
  perception::TimedPose pose;
  pose.time_s = p.t;
  pose.position = vec(p.pose_position);
  pose.rotation = Eigen::Quaterniond(p.pose_rotation_xyzw[3], p.pose_rotation_xyzw[0],
                                     p.pose_rotation_xyzw[1], p.pose_rotation_xyzw[2]);
  return pose;
}

HeadPoseRecord head_pose(const ptz::PtzPose& p) {
  return {p.pan_deg, p.tilt_deg, p.zoom};
}

void bump(std::atomic<std::uint64_t>& counter) {
  counter.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace

const char* head_state_name(HeadState state) {
  switch (state) {
    case HeadState::kDisabled:
      return "disabled";
    case HeadState::kUnavailable:
      return "unavailable";
    case HeadState::kIdle:
      return "idle";
    case HeadState::kMoving:
      return "moving";
  }
  return "unknown";
}

HeadStep::HeadStep(const HeadStepOptions& options, drivers::HeadControl* head,
                   drivers::FrameSource* camera, time::Clock& clock, MissionTimeline& timeline,
                   const PoseSource& poses)
    : options_(options),
      head_(head),
      camera_(camera),
      clock_(clock),
      timeline_(timeline),
      poses_(poses),
      planner_(options.head, options.planner),
      backoff_s_(options.reconnect_initial_s) {
  // Wanted but not built (no profile): unavailable, as a head that is not plugged in.
  set_state(head_ == nullptr && !options.configured ? HeadState::kDisabled
                                                    : HeadState::kUnavailable);
}

void HeadStep::plan(const ProposalRecord& p, RecordSink& records) {
  bump(counters_.proposals);
  ProposalRecord r = p;
  if (head_ == nullptr) {
    r.decision = PlanDecision::kSkipped;
    r.skip_reason.set("no head");
    bump(counters_.skipped);
    records.proposal(r);
    return;
  }
  planner::ProposalView v;
  v.id = p.id;
  v.center_lidar = vec(p.center_lidar);
  v.center_world = vec(p.center_world);
  v.extent_m = vec(p.extent);
  v.t_s = p.t;
  v.T_world_lidar = pose_of(p).isometry();
  const planner::PlanResult res = planner_.plan(v);
  r.aimed = res.skip == planner::SkipReason::kNone ||
            res.skip == planner::SkipReason::kAlreadyObserved ||
            res.skip == planner::SkipReason::kTooFar || res.skip == planner::SkipReason::kQueueFull;
  r.pan_deg = res.waypoint.pose.pan_deg;
  r.tilt_deg = res.waypoint.pose.tilt_deg;
  r.zoom = res.waypoint.pose.zoom;
  if (!res.unique()) {
    r.decision = PlanDecision::kSkipped;
    r.skip_reason.set(planner::skip_reason_name(res.skip));
    bump(counters_.skipped);
  } else {
    r.decision = res.merged ? PlanDecision::kMerged : PlanDecision::kQueued;
    r.waypoint = res.waypoint_id;
    bump(res.merged ? counters_.merged : counters_.queued);
  }
  records.proposal(r);
  publish();
}

bool HeadStep::try_connect(double) {
  bump(counters_.connect_attempts);
  if (!head_->connect()) return false;
  if (ever_connected_) bump(counters_.reconnects);
  if (events_ != nullptr) events_->connected(ever_connected_);
  connected_ = ever_connected_ = true;
  last_contact_ = clock_.now();
  set_state(HeadState::kIdle);
  return true;
}

void HeadStep::probe_idle() {
  // Without a waypoint nothing would notice an unplugged head until the next move: ask for its
  // position now and then, so that the state says "unavailable" while it is gone.
  ptz::PtzPose pose;
  last_contact_ = clock_.now();
  if (head_->query_pose(pose)) return;
  connected_ = false;
  set_state(HeadState::kUnavailable);
  if (events_ != nullptr) events_->lost("no answer while idle");
}

bool HeadStep::advance(double sensor_now_s, RecordSink& records, SettledListener& settled) {
  if (head_ == nullptr) return false;
  // A replay's head whose last move ended in the sensor's future is still busy.
  if (timeline_.now_s() > sensor_now_s) return false;
  timeline_.catch_up(sensor_now_s);
  if (!connected_) {
    const time::Duration now = clock_.now();
    if (now < next_connect_) return false;
    if (try_connect(timeline_.now_s())) {
      backoff_s_ = options_.reconnect_initial_s;
    } else {
      // A head missing from the start is reported once, as a head lost later is.
      if (!ever_connected_ && counters_.connect_attempts.load() == 1 && events_ != nullptr) {
        events_->lost("not answering: " + head_->link_error());
      }
      next_connect_ = clock_.now() + time::from_seconds(backoff_s_);
      backoff_s_ = std::min(backoff_s_ * 2.0, options_.reconnect_max_s);
      set_state(HeadState::kUnavailable);
      return false;
    }
  }
  const double now_s = timeline_.now_s();
  const std::optional<perception::TimedPose> robot = poses_.pose_at(now_s);
  planner::Waypoint w;
  if (robot && planner_.next(now_s, robot->isometry(), w)) {
    visit(w, *robot, records, settled);
    publish();
    return true;
  }
  if (clock_.now() - last_contact_ >= time::from_seconds(options_.idle_probe_s)) probe_idle();
  publish();
  return false;
}

void HeadStep::visit(const planner::Waypoint& w, const perception::TimedPose& robot,
                     RecordSink& records, SettledListener& settled) {
  set_state(HeadState::kMoving);
  bump(counters_.moves);
  HeadMoveRecord m;
  m.started_t = timeline_.now_s();
  const drivers::MoveResult r = head_->move_to(w.pose);
  last_contact_ = clock_.now();
  m.t = timeline_.now_s();
  m.waypoint = w.id;
  m.proposal = w.proposal_id;
  m.commanded = head_pose(w.pose);
  m.achieved_valid = r.pose_valid;
  m.achieved = head_pose(r.achieved);
  m.status.set(drivers::move_status_name(r.status));
  m.attempts = r.attempts;
  m.elapsed_s = r.elapsed_s;
  m.range_m = w.range_m;
  m.center_world = arr(w.center_world);
  m.merged = w.merged;
  const bool arrived = r.status == drivers::MoveStatus::kArrived;
  bump(arrived ? counters_.arrived : counters_.errors);
  // No answer at all (link down, or a timeout without a pose: unplugged mid-move, or power
  // lost): reconnect, which re-initialises the head; otherwise every later move would fail too.
  if (r.status == drivers::MoveStatus::kLinkDown ||
      (r.status == drivers::MoveStatus::kTimeout && !r.pose_valid)) {
    connected_ = false;
    set_state(HeadState::kUnavailable);
    if (events_ != nullptr) {
      events_->lost(r.status == drivers::MoveStatus::kLinkDown ? "link down"
                                                               : "no answer to a move");
    }
  } else {
    set_state(HeadState::kIdle);
  }

  SettledView view;
  view.waypoint = w.id;
  view.proposal = w.proposal_id;
  view.t = m.t;
  view.clock_time = clock_.now();
  view.achieved = r.achieved;
  const std::optional<perception::TimedPose> at_settle = poses_.pose_at(m.t);
  view.robot = at_settle ? *at_settle : robot;
  view.target_world = arr(w.center_world);
  view.range_m = w.range_m;
  view.hfov_deg = ptz::hfov_deg_at_zoom(options_.head, r.achieved.zoom);

  drivers::CapturedFrame* slot = nullptr;
  if (arrived && camera_ != nullptr) {
    slot = settled.frame_slot();
    view.frame_captured =
        slot != nullptr &&
        camera_->newest_after(view.clock_time,
                              view.clock_time + time::from_seconds(options_.capture_timeout_s),
                              *slot);
    bump(view.frame_captured ? counters_.frames_captured : counters_.frames_missed);
  }
  m.frame_captured = view.frame_captured;
  records.head_move(m);
  if (events_ != nullptr) events_->moved(m);
  if (arrived && camera_ == nullptr && depth_ != nullptr) {
    mark(r.achieved, view.robot, view.t, depth_->newest());
  }
  if (arrived) settled.on_settled(view, slot);
}

void HeadStep::on_capture(const CaptureReport& c, const DepthPanorama& depth) {
  if (c.t < track_start_s_) return;
  mark(c.achieved, c.robot, c.t, depth);
  publish();
}

void HeadStep::restart_track(double t_s) {
  planner_.restart_track();
  track_start_s_ = t_s;
  publish();
}

void HeadStep::mark(const ptz::PtzPose& achieved, const perception::TimedPose& robot, double t,
                    const DepthPanorama& depth) {
  const Eigen::Isometry3d T_world_lidar = robot.isometry();
  const Eigen::Vector3d eye =
      (T_world_lidar * planner::camera_in_lidar(options_.head, achieved)).translation();
  planner_.mark_observed(
      T_world_lidar, achieved,
      [&](const Eigen::Vector3d& dir_world) { return depth.depth_along(eye, dir_world); }, t);
  bump(counters_.captures_marked);
}

void HeadStep::publish() {
  counters_.pending.store(planner_.queue().size(), std::memory_order_relaxed);
  counters_.voxels.store(planner_.map().size(), std::memory_order_relaxed);
  counters_.track_restarts.store(planner_.counters().track_restarts, std::memory_order_relaxed);
  counters_.dropped_at_restart.store(planner_.counters().dropped_at_restart,
                                     std::memory_order_relaxed);
}

void HeadStep::shut_down() {
  if (head_ != nullptr) head_->disconnect();
}

}  // namespace sightline::mission
