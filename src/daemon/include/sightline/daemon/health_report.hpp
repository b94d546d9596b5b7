#pragma once
// Reads every thread's published counters (relaxed atomics and seqlocks, never a lock) and
// turns them into StatsD lines once per interval (the metrics thread), and into the one-line
// STATUS= summary and the faults' episode log lines (the main thread: observe_faults, then
// status_line). STATUS starts "running", "waiting for VLP-16", or "degraded (<the faults that
// last>)" while any fault lasts (fault_watch.hpp) or the outputs refuse writes.

#include <cstdint>
#include <string>

#include "sightline/daemon/detector_worker.hpp"
#include "sightline/daemon/drop_oldest_queue.hpp"
#include "sightline/daemon/fault_watch.hpp"
#include "sightline/daemon/odometry_receiver.hpp"
#include "sightline/daemon/output_worker.hpp"
#include "sightline/daemon/packet_sources.hpp"
#include "sightline/daemon/perception_worker.hpp"
#include "sightline/daemon/realtime_loop.hpp"
#include "sightline/daemon/scan_pool.hpp"
#include "sightline/daemon/statsd.hpp"
#include "sightline/drivers/camera_capture.hpp"
#include "sightline/mission/head_step.hpp"
#include "sightline/time/clock.hpp"

namespace sightline::daemon {

struct HealthSources {
  const LoopShared& loop;
  const ReceiverCounters& receiver;
  const DropOldestQueue<PacketSlot>& packet_queue;
  const DropOldestQueue<PoseSample>& pose_queue;  // the perception thread's
  const ScanPool& scans;
  const DropOldestQueue<mission::ProposalRecord>& proposal_queue;
  const std::array<const RecordQueue*, 4>& record_queues;  // loop, perception, PTZ, detector
  const LatestPose& latest_pose;
  const OdometryCounters* odometry_udp;  // null in replay
  const PerceptionShared& perception;
  const PerceptionTunables& tunables;
  const mission::HeadCounters* head;            // null: no PTZ thread
  const mission::DetectionCounters* detection;  // null: no detector thread
  const DetectorShared* detector;
  const OutputWorker& outputs;
  const drivers::CameraCapture* camera = nullptr;  // null: no camera configured
  // Datagrams the live source refused by sensor.allowed_source (null: replay, or not wired).
  const std::atomic<std::uint64_t>* sensor_refused = nullptr;
  FaultOptions faults{};
};

class HealthReport {
 public:
  HealthReport(HealthSources sources, time::Clock& clock)
      : s_(sources), clock_(clock), faults_(sources.faults) {}

  // Adds one interval's lines: counters as deltas since the previous call, rates per second,
  // gauges for depths, ages and latencies.
  void add_metrics(StatsdBatcher& batch);
  // e.g. "running: 84 pkts (0 dropped, 0 malformed, 0 lost), 1 scans, 0 frames, ..."
  std::string status_line() const;
  // Judges the faults now and logs the episodes that started or ended (main thread).
  void observe_faults();
  FaultInputs fault_inputs() const;
  std::string head_summary() const;  // "idle (3 moves, 3 arrived, 0 errors, 0 reconnects)"

 private:
  void counter(StatsdBatcher& b, const char* name, std::uint64_t total, std::uint64_t& last,
               const std::string& tags = "");
  void add_queue_metrics(StatsdBatcher& b);
  void add_perception_metrics(StatsdBatcher& b);
  void add_head_metrics(StatsdBatcher& b);
  void add_camera_metrics(StatsdBatcher& b);
  void add_fault_metrics(StatsdBatcher& b);
  std::string state() const;  // "running", "waiting for VLP-16" or "degraded (...)"

  HealthSources s_;
  time::Clock& clock_;
  time::Duration last_time_{};
  bool have_last_ = false;
  // Totals at the previous interval, per counter name (+ tags).
  std::uint64_t last_packets_ = 0, last_malformed_ = 0, last_lost_ = 0, last_dropped_ = 0;
  std::uint64_t last_scans_ = 0, last_frames_ = 0, last_proposals_ = 0, last_overruns_ = 0;
  std::uint64_t last_pose_ = 0, last_pose_drop_ = 0, last_odom_bad_ = 0, last_no_pose_ = 0;
  std::uint64_t last_proposal_drop_ = 0, last_scan_drop_ = 0;
  std::array<std::uint64_t, 4> last_record_drops_{};
  std::uint64_t last_ptz_moves_ = 0, last_ptz_errors_ = 0, last_ptz_reconnects_ = 0;
  std::uint64_t last_ptz_dropped_at_restart_ = 0;
  std::uint64_t last_det_frames_ = 0, last_det_detections_ = 0, last_det_drops_ = 0;
  std::uint64_t last_cam_frames_ = 0, last_cam_losses_ = 0, last_cam_reopens_ = 0;
  std::uint64_t scans_for_rate_ = 0, frames_for_rate_ = 0;
  std::uint64_t last_sensor_refused_ = 0, last_odom_refused_ = 0, last_out_of_order_ = 0;
  std::uint64_t last_duplicates_ = 0, last_jumps_ = 0, last_relocalisations_ = 0;
  FaultWatch faults_;  // main thread
  // The watch's lasting conditions, for the metrics thread.
  std::atomic<bool> sensor_silent_{false};
  std::atomic<bool> odometry_stale_{false};
};

// Resident set size of this process [bytes] (from /proc/self/statm), 0 if unreadable.
std::uint64_t resident_bytes();

}  // namespace sightline::daemon
