#pragma once
// The mission's first stage: odometry poses and assembled scans in; frames, clusters and new
// unique proposals out. Frames are scheduled on sensor time: a frame runs right after the scan
// that makes it due, so a replay at any speed and the live daemon on the same packets build the
// same frames. A scan waits for its pose: the front end asks readiness() and holds the scan
// (sightlined: in its scan queue) until odometry covers the scan's end, or drops it once sensor
// time has run `max_pose_latency_s` past it. Every pose passes the pose gate first: a jump
// beyond the configured speed or turn rate is rejected, and a lasting one (a relocalisation)
// restarts the accumulation window, the proposal memory and the pose buffer on the new track.
// Allocation-free after construction; runs on one
// thread (sightlined's perception thread, or replay's only thread).

#include <array>
#include <cstdint>
#include <memory>
#include <optional>

#include "sightline/mission/depth_panorama.hpp"
#include "sightline/mission/record_sink.hpp"
#include "sightline/perception/frame_pipeline.hpp"
#include "sightline/perception/pose_buffer.hpp"
#include "sightline/perception/pose_gate.hpp"
#include "sightline/ptz/waypoint_math.hpp"
#include "sightline/time/clock.hpp"
#include "sightline/velodyne/scan.hpp"

namespace sightline::mission {

// What the camera head can look at: a group it cannot aim at (outside its pan or tilt range,
// at its origin, or farther than max_range_m) is not proposed yet, and not remembered, so that
// it is proposed when the robot has moved and it comes in reach.
struct ReachLimits {
  ptz::HeadModel head;
  double image_fraction = 0.25;
  double max_range_m = 60.0;
};

struct PerceptionStepOptions {
  perception::PerceptionOptions perception;
  std::optional<ReachLimits> reach;  // none: every unique group is proposed
  // A scan whose pose has not arrived when sensor time is this far past its end is dropped.
  double max_pose_latency_s = 0.5;
  perception::PoseGateOptions pose_gate;
};

enum class ScanReadiness : std::uint8_t {
  kReady,    // odometry covers the scan
  kWait,     // its pose may still come
  kExpired,  // its pose is later than max_pose_latency_s, or the scan precedes all odometry
};

// New unique proposals, with perception's fields and the frame's pose filled in.
class ProposalListener {
 public:
  virtual ~ProposalListener() = default;
  virtual void on_proposal(const ProposalRecord& proposal) = 0;
};

// Per-frame CPU times, per stage and in all (milliseconds on the step's clock).
struct FrameTiming {
  std::array<double, perception::kStageCount> stage_ms{};
  double total_ms = 0.0;
};

// Sees every frame right after it ran, with the pipeline's images: timing statistics, the
// replay's stage images and artifact-pixel log. Runs on the perception thread.
class FrameObserver {
 public:
  virtual ~FrameObserver() = default;
  virtual void on_frame(const perception::FramePipeline& pipeline,
                        const perception::FrameResult& frame, const FrameTiming& timing) = 0;
};

struct PerceptionCounters {
  std::uint64_t poses = 0;
  std::uint64_t poses_rejected = 0;      // not a unit quaternion
  std::uint64_t poses_out_of_order = 0;  // before the newest pose
  std::uint64_t poses_duplicate = 0;     // at the newest pose's time
  std::uint64_t pose_jumps = 0;          // beyond max speed or turn rate: not used
  std::uint64_t relocalisations = 0;     // lasting jumps: window and proposal memory restarted
  std::uint64_t scans = 0;               // handed to process()
  std::uint64_t scans_partial = 0;       // part of a revolution: not accumulated
  std::uint64_t scans_without_pose = 0;  // expired waiting for odometry, or outside it
  std::uint64_t frames = 0;
  std::uint64_t proposals = 0;
  std::uint64_t out_of_reach = 0;  // groups not proposed: the head cannot look at them yet
};

// A scan's line of scans.jsonl.
ScanRecord scan_record(const Scan& scan);

class PerceptionStep final : private perception::ProposalGate {
 public:
  // `clock` times the frame stages (it never decides what is computed).
  PerceptionStep(const PerceptionStepOptions& options, time::Clock& clock);

  // Poses in time order; the others, and implausible ones, are counted and skipped.
  // Returns true when the pose relocalised perception (a lasting jump).
  bool add_pose(const perception::TimedPose& pose);
  ScanReadiness readiness(const Scan& scan, double newest_sensor_time_s) const;
  // Accumulates a ready scan; when a frame is due, runs it, writes its clusters and frame
  // record to `records` and hands each new proposal to `proposals`.
  void process(const Scan& scan, RecordSink& records, ProposalListener& proposals);
  // A scan that will never get its pose (expired, or the input ended): counted.
  void drop_without_pose(const Scan& scan);
  // New tunables between frames (perception::with_tunables decides what may change).
  void retune(const perception::PerceptionOptions& options);

  void set_frame_observer(FrameObserver* observer) { observer_ = observer; }
  // The newest frame's depth, one exchange per reader (head stage, detector stage).
  DepthExchange& depth_for_head() { return depth_head_; }
  DepthExchange& depth_for_detector() { return depth_detector_; }
  const perception::FramePipeline& pipeline() const { return *pipeline_; }
  const perception::PoseBuffer& poses() const { return poses_; }
  const PerceptionCounters& counters() const { return counters_; }
  std::size_t memory_bytes() const;

 private:
  void run_frame(RecordSink& records, ProposalListener& proposals);
  void push_pose(const perception::TimedPose& pose);
  void relocalise();
  bool admits(const perception::Cluster& group) const override;

  PerceptionStepOptions options_;
  time::Clock& clock_;
  std::unique_ptr<perception::FramePipeline> pipeline_;  // large: on the heap
  perception::PoseBuffer poses_;
  perception::PoseGate gate_;
  DepthExchange depth_head_;
  DepthExchange depth_detector_;
  FrameObserver* observer_ = nullptr;
  FrameTiming timing_;
  ClusterRecord cluster_;
  ProposalRecord proposal_;
  PerceptionCounters counters_;
};

}  // namespace sightline::mission
