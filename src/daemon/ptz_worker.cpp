#include "sightline/daemon/ptz_worker.hpp"

#include <spdlog/spdlog.h>

namespace sightline::daemon {

bool QueuedPoseSource::drain(DropOldestQueue<PoseSample>& queue) {
  bool relocalised = false;
  PoseSample p;
  while (queue.pop(p)) {
    perception::TimedPose pose;
    pose.time_s = p.t_s;
    pose.position = Eigen::Vector3d(p.x_m, p.y_m, p.z_m);
    pose.rotation = Eigen::Quaterniond(p.qw, p.qx, p.qy, p.qz);
    switch (gate_.check(pose)) {
      case perception::PoseVerdict::kAccepted:
        poses_.push(pose);  // malformed: refused here as in perception
        break;
      case perception::PoseVerdict::kRelocalised:
        poses_.clear();
        for (const perception::TimedPose& p : gate_.new_track()) poses_.push(p);
        relocalised = true;
        break;
      default:
        break;  // jumps, out of order, duplicates
    }
  }
  return relocalised;
}

std::optional<perception::TimedPose> QueuedPoseSource::pose_at(double t_s) const {
  if (poses_.size() == 0) return std::nullopt;
  if (t_s >= poses_.last_time_s()) return poses_.at(poses_.size() - 1);
  perception::TimedPose pose;
  if (poses_.query(t_s, pose) != perception::PoseQueryStatus::kOk) {
    return poses_.at(poses_.size() - 1);
  }
  return pose;
}

PtzWorker::PtzWorker(const mission::HeadStepOptions& options, drivers::HeadControl* head,
                     std::string description, drivers::FrameSource* camera, PtzQueues queues,
                     const LoopShared& loop, const PerceptionShared& perception,
                     const perception::PoseBufferOptions& poses, time::Clock& clock)
    : description_(std::move(description)),
      queues_(queues),
      records_(queues.records),
      loop_(loop),
      perception_(perception),
      clock_(clock),
      timeline_(loop),
      poses_(poses, options.pose_gate),
      head_step_(
          std::make_unique<mission::HeadStep>(options, head, camera, clock, timeline_, poses_)) {
  head_step_->set_depth(&queues_.depth);
  head_step_->set_events(this);
}

void PtzWorker::connected(bool again) {
  spdlog::info("PTZ head: {} {}", description_, again ? "reconnected" : "connected");
}

void PtzWorker::lost(std::string_view why) {
  spdlog::warn("PTZ head: {} ({}); reconnecting", description_, why);
}

void PtzWorker::moved(const mission::HeadMoveRecord& m) {
  spdlog::info("PTZ move {}: pan {:.1f} tilt {:.1f} zoom {:.0f} -> {} ({:.2f} s)", m.waypoint,
               m.commanded.pan_deg, m.commanded.tilt_deg, m.commanded.zoom, m.status.view(),
               m.elapsed_s);
}

void PtzWorker::on_settled(const mission::SettledView& view, drivers::CapturedFrame* slot) {
  queues_.views.push(view, slot);
}

bool PtzWorker::step(bool move) {
  bool busy = false;
  if (poses_.drain(queues_.poses)) {
    const std::size_t queued = head_step_->planner().queue().size();
    head_step_->restart_track(timeline_.now_s());
    // Perception logs the relocalisation itself (once an episode); this says what the head lost.
    spdlog::info(
        "PTZ head: odometry relocalised: {} queued waypoints and the observed map of "
        "the old track dropped",
        queued);
  }
  mission::ProposalRecord p;
  while (queues_.proposals.pop(p)) {
    head_step_->plan(p, records_);
    busy = true;
  }
  mission::CaptureReport c;
  while (queues_.captures.pop(c)) {
    head_step_->on_capture(c, queues_.depth.newest());
    busy = true;
  }
  if (move && head_step_->advance(timeline_.now_s(), records_, *this)) busy = true;
  return busy;
}

void PtzWorker::run(const RunState& run_state) {
  for (;;) {
    const bool upstream_done =
        run_state.stopping() && perception_.finished.load(std::memory_order_acquire);
    // Stopping: decide on what perception still hands over, but start no new move.
    const bool busy = step(!run_state.stopping());
    if (upstream_done && queues_.proposals.counters().depth == 0) break;
    if (!busy) clock_.sleep_for(std::chrono::milliseconds(10));
  }
  head_step_->shut_down();
  const mission::HeadCounters& c = head_step_->counters();
  if (c.state.load() != mission::HeadState::kDisabled) {
    spdlog::info("PTZ head: stopped after {} moves ({} arrived, {} errors, {} reconnects)",
                 c.moves.load(), c.arrived.load(), c.errors.load(), c.reconnects.load());
  }
  finished_.store(true, std::memory_order_release);
}

}  // namespace sightline::daemon
