#pragma once
// The mission's head stage: the waypoint planner decides what the PTZ camera looks at (every
// proposal gets a decision, written to proposals.jsonl), the head is moved to the next waypoint
// through drivers::HeadControl and confirms the pose it ACHIEVED (head_moves.jsonl), the frame
// the camera takes there is handed on with the settled view, and what the camera saw is marked
// observed: once the detector has looked at the frame (on_capture), or at arrival when there is
// no camera. A missing head never stops the mission: the state says "unavailable" and the head
// is reconnected with backoff while proposals keep getting their decisions.
//
// One thread (sightlined's PTZ thread, or the replay's only thread) calls every method. Time
// comes from the head's clock (timeouts, backoff, probes) and from a MissionTimeline (the
// mission's own time, the sensor's clock, in which records are stamped).

#include <atomic>
#include <cstdint>
#include <limits>
#include <optional>
#include <string_view>

#include "sightline/drivers/frame_source.hpp"
#include "sightline/drivers/head_control.hpp"
#include "sightline/mission/depth_panorama.hpp"
#include "sightline/mission/record_sink.hpp"
#include "sightline/perception/pose.hpp"
#include "sightline/perception/pose_gate.hpp"
#include "sightline/planner/waypoint_planner.hpp"
#include "sightline/time/clock.hpp"

namespace sightline::mission {

// The mission's time as the head stage sees it. Live, it is the sensor's newest packet time and
// advances on its own; in a replay the head runs on a virtual clock that may be ahead of the
// sensor (the move just made ended in the sensor's future) or behind it (the head was idle).
class MissionTimeline {
 public:
  virtual ~MissionTimeline() = default;
  virtual double now_s() const = 0;
  // An idle head's timeline jumps forward to `sensor_now_s` (replay); live: nothing to do.
  virtual void catch_up(double sensor_now_s) = 0;
};

// The robot's pose (T_world_lidar) at a mission time, as well as odometry knows it.
class PoseSource {
 public:
  virtual ~PoseSource() = default;
  virtual std::optional<perception::TimedPose> pose_at(double t_s) const = 0;
};

// The head has settled on a view.
struct SettledView {
  std::uint32_t waypoint = 0;
  std::uint64_t proposal = 0;
  double t = 0.0;               // mission time it settled
  time::Duration clock_time{};  // the same moment on the head's clock
  ptz::PtzPose achieved;        // where the head really is
  perception::TimedPose robot;  // T_world_lidar then
  Vec3 target_world{};          // the waypoint's object
  double range_m = 0.0;         // LiDAR range of the object from the head
  double hfov_deg = 0.0;        // at the achieved zoom
  bool frame_captured = false;
};

class SettledListener {
 public:
  virtual ~SettledListener() = default;
  // Where to capture the view's frame (null: no slot free, the view goes on without a frame).
  virtual drivers::CapturedFrame* frame_slot() = 0;
  // `slot` is what frame_slot() gave (null if it gave none); it holds the view's frame when
  // view.frame_captured. The listener owns the slot again.
  virtual void on_settled(const SettledView& view, drivers::CapturedFrame* slot) = 0;
};

// The detector has looked at a view's frame: mark what it could resolve as observed.
struct CaptureReport {
  std::uint32_t waypoint = 0;
  double t = 0.0;
  ptz::PtzPose achieved;
  perception::TimedPose robot;
};

// What the head stage tells its front end as it happens (sightlined logs it; once an episode).
class HeadEvents {
 public:
  virtual ~HeadEvents() = default;
  virtual void connected(bool again) = 0;              // first contact, or back after a loss
  virtual void lost(std::string_view why) = 0;         // the head stopped answering
  virtual void moved(const HeadMoveRecord& move) = 0;  // every move, whatever its outcome
};

enum class HeadState : std::uint8_t {
  kDisabled,     // no head configured
  kUnavailable,  // absent or not answering; reconnecting with backoff
  kIdle,         // connected, nothing to do
  kMoving,       // a move is in progress
};
const char* head_state_name(HeadState state);

struct HeadStepOptions {
  planner::PlannerConfig planner;
  ptz::HeadModel head;
  bool configured = true;                 // false: no head wanted (disabled), not merely missing
  double idle_probe_s = 1.0;              // ask an idle head where it is this often (unplugged?)
  double reconnect_initial_s = 0.1;       // backoff between connection attempts ...
  double reconnect_max_s = 5.0;           // ... doubling up to this
  double capture_timeout_s = 0.5;         // wait this long after settling for a camera frame
  perception::PoseGateOptions pose_gate;  // the PTZ thread's poses pass the same gate
};

// Read by other threads (metrics, STATUS): relaxed atomics.
struct HeadCounters {
  std::atomic<HeadState> state{HeadState::kDisabled};
  std::atomic<std::uint64_t> proposals{0};
  std::atomic<std::uint64_t> queued{0};
  std::atomic<std::uint64_t> merged{0};
  std::atomic<std::uint64_t> skipped{0};
  std::atomic<std::uint64_t> moves{0};
  std::atomic<std::uint64_t> arrived{0};
  std::atomic<std::uint64_t> errors{0};  // timeout, error reply, link down, off target
  std::atomic<std::uint64_t> reconnects{0};
  std::atomic<std::uint64_t> connect_attempts{0};
  std::atomic<std::uint64_t> frames_captured{0};
  std::atomic<std::uint64_t> frames_missed{0};  // settled, but no frame came in time
  std::atomic<std::uint64_t> captures_marked{0};
  std::atomic<std::uint64_t> pending{0};             // waypoints queued in the planner
  std::atomic<std::uint64_t> voxels{0};              // observed-voxel map size
  std::atomic<std::uint64_t> track_restarts{0};      // the planner's, published
  std::atomic<std::uint64_t> dropped_at_restart{0};  // ... waypoints of the abandoned track
};

class HeadStep {
 public:
  // `head` null: no head (decisions are "skipped: no head"). `camera` null: no camera; an
  // arrival then counts as a capture of the nominal camera and is marked at once.
  HeadStep(const HeadStepOptions& options, drivers::HeadControl* head, drivers::FrameSource* camera,
           time::Clock& clock, MissionTimeline& timeline, const PoseSource& poses);

  // Decides on one new proposal and writes it, with the decision, to `records`.
  void plan(const ProposalRecord& proposal, RecordSink& records);
  // Runs the head up to sensor time `sensor_now_s`: reconnects, probes an idle head, or makes
  // the next move (writing it to `records` and handing the settled view to `settled`). Returns
  // true if a move was made. A replay's head that is already past `sensor_now_s` waits.
  bool advance(double sensor_now_s, RecordSink& records, SettledListener& settled);
  // The detector looked at the frame of a settled view. A view that settled before the last
  // restart_track() is on the abandoned track: not marked.
  void on_capture(const CaptureReport& capture, const DepthPanorama& depth);
  // Odometry relocalised at mission time t_s: queued waypoints and the observed map are
  // forgotten (planner::WaypointPlanner::restart_track).
  void restart_track(double t_s);
  // Where marking takes its depth (the newest LiDAR frame's) when there is no camera.
  void set_depth(DepthExchange* depth) { depth_ = depth; }
  void set_events(HeadEvents* events) { events_ = events; }
  void shut_down();

  const planner::WaypointPlanner& planner() const { return planner_; }
  const HeadCounters& counters() const { return counters_; }
  HeadState state() const { return counters_.state.load(std::memory_order_relaxed); }
  bool has_camera() const { return camera_ != nullptr; }

 private:
  bool try_connect(double now_s);
  void probe_idle();
  void visit(const planner::Waypoint& w, const perception::TimedPose& robot, RecordSink& records,
             SettledListener& settled);
  void mark(const ptz::PtzPose& achieved, const perception::TimedPose& robot, double t,
            const DepthPanorama& depth);
  void publish();
  void set_state(HeadState s) { counters_.state.store(s, std::memory_order_relaxed); }

  HeadStepOptions options_;
  drivers::HeadControl* head_;
  drivers::FrameSource* camera_;
  time::Clock& clock_;
  MissionTimeline& timeline_;
  const PoseSource& poses_;
  DepthExchange* depth_ = nullptr;
  HeadEvents* events_ = nullptr;
  planner::WaypointPlanner planner_;
  HeadCounters counters_;
  bool connected_ = false;
  bool ever_connected_ = false;
  double backoff_s_;
  double track_start_s_ = -std::numeric_limits<double>::infinity();
  time::Duration next_connect_{};
  time::Duration last_contact_{};
};

}  // namespace sightline::mission
