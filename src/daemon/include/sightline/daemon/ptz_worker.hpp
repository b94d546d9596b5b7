#pragma once
// The PTZ thread: the mission's HeadStep between queues. Proposals from the perception thread
// get their planner decision; the head moves to the next waypoint over its driver (blocking
// this thread only); the settled view and its frame go to the detector thread; what the
// detector has looked at comes back and is marked observed. The robot's pose for re-aiming comes
// from this thread's own pose buffer (the odometry thread fans poses out to it).

#include <boost/lockfree/spsc_queue.hpp>
#include <memory>

#include "sightline/daemon/perception_worker.hpp"
#include "sightline/daemon/record_queue.hpp"
#include "sightline/daemon/view_channel.hpp"
#include "sightline/mission/head_step.hpp"
#include "sightline/perception/pose_buffer.hpp"

namespace sightline::daemon {

using CaptureQueue = boost::lockfree::spsc_queue<mission::CaptureReport>;

// The live mission timeline: the sensor's newest packet time, advanced by the loop.
class SensorTimeline final : public mission::MissionTimeline {
 public:
  explicit SensorTimeline(const LoopShared& loop) : loop_(loop) {}
  double now_s() const override { return loop_.newest_sensor_s.load(std::memory_order_acquire); }
  void catch_up(double) override {}

 private:
  const LoopShared& loop_;
};

// Poses this thread has received, interpolated (or the newest, past its end).
class QueuedPoseSource final : public mission::PoseSource {
 public:
  // Poses pass `gate` as in perception (the perception thread counts what it rejects): a jump
  // never aims the head, a relocalisation restarts the buffer on the new track.
  QueuedPoseSource(const perception::PoseBufferOptions& options,
                   const perception::PoseGateOptions& gate)
      : poses_(options), gate_(gate) {}
  // Returns true if the poses relocalised (the head stage then restarts its track).
  bool drain(DropOldestQueue<PoseSample>& queue);
  std::optional<perception::TimedPose> pose_at(double t_s) const override;

 private:
  perception::PoseBuffer poses_;
  perception::PoseGate gate_;
};

struct PtzQueues {
  DropOldestQueue<mission::ProposalRecord>& proposals;  // from the perception thread
  DropOldestQueue<PoseSample>& poses;                   // from the odometry thread
  CaptureQueue& captures;                               // from the detector thread
  RecordQueue& records;                                 // decisions, head moves -> output
  ViewChannel& views;                                   // settled views -> detector
  mission::DepthExchange& depth;                        // the newest LiDAR frame's depth
};

class PtzWorker final : private mission::SettledListener, private mission::HeadEvents {
 public:
  // `head` and `camera` may be null (no head, no camera); both are owned by the caller.
  // `description` names the head in the log ("Sony EVI-D70 (visca) on /dev/ttyPTZ ...").
  PtzWorker(const mission::HeadStepOptions& options, drivers::HeadControl* head,
            std::string description, drivers::FrameSource* camera, PtzQueues queues,
            const LoopShared& loop, const PerceptionShared& perception,
            const perception::PoseBufferOptions& poses, time::Clock& clock);

  // Until stopped and the perception thread has finished and its proposals are decided.
  void run(const RunState& run_state);
  // One pass (tests drive the worker with it): decisions, captures, and (when `move`) the next
  // move. Returns true if anything happened.
  bool step(bool move = true);

  const mission::HeadCounters& counters() const { return head_step_->counters(); }
  std::atomic<bool>& finished() { return finished_; }

 private:
  drivers::CapturedFrame* frame_slot() override { return queues_.views.acquire(); }
  void on_settled(const mission::SettledView& view, drivers::CapturedFrame* slot) override;
  void connected(bool again) override;
  void lost(std::string_view why) override;
  void moved(const mission::HeadMoveRecord& move) override;

  std::string description_;
  PtzQueues queues_;
  QueueRecordSink records_;
  const LoopShared& loop_;
  const PerceptionShared& perception_;
  time::Clock& clock_;
  SensorTimeline timeline_;
  QueuedPoseSource poses_;
  std::unique_ptr<mission::HeadStep> head_step_;
  std::atomic<bool> finished_{false};
};

}  // namespace sightline::daemon
