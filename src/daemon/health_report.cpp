#include "sightline/daemon/health_report.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>

namespace sightline::daemon {
namespace {

constexpr std::array<const char*, 4> kRecordQueueNames = {"records_loop", "records_perception",
                                                          "records_ptz", "records_detector"};

}  // namespace

std::uint64_t resident_bytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (f == nullptr) return 0;
  unsigned long size = 0, resident = 0;
  const int n = std::fscanf(f, "%lu %lu", &size, &resident);
  std::fclose(f);
  if (n != 2) return 0;
  return static_cast<std::uint64_t>(resident) * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
}

void HealthReport::counter(StatsdBatcher& b, const char* name, std::uint64_t total,
                           std::uint64_t& last, const std::string& tags) {
  b.counter(name, static_cast<std::int64_t>(total >= last ? total - last : 0), tags);
  last = total;
}

void HealthReport::add_queue_metrics(StatsdBatcher& b) {
  const QueueCounters pq = s_.packet_queue.counters();
  const QueueCounters poq = s_.pose_queue.counters();
  const QueueCounters prq = s_.proposal_queue.counters();
  b.gauge("queue.depth", static_cast<double>(pq.depth), "queue:packets");
  b.gauge("queue.depth", static_cast<double>(poq.depth), "queue:poses");
  b.gauge("queue.depth", static_cast<double>(s_.scans.waiting()), "queue:scans");
  b.gauge("queue.depth", static_cast<double>(prq.depth), "queue:proposals");
  counter(b, "queue.drops", poq.drops(), last_pose_drop_, "queue:poses");
  counter(b, "queue.drops", s_.scans.dropped(), last_scan_drop_, "queue:scans");
  counter(b, "queue.drops", prq.drops(), last_proposal_drop_, "queue:proposals");
  for (std::size_t i = 0; i < s_.record_queues.size(); ++i) {
    if (s_.record_queues[i] == nullptr) continue;
    const QueueCounters c = s_.record_queues[i]->counters();
    const std::string tag = std::string("queue:") + kRecordQueueNames[i];
    b.gauge("queue.depth", static_cast<double>(c.depth), tag);
    counter(b, "queue.drops", c.drops(), last_record_drops_[i], tag);
  }
}

void HealthReport::add_perception_metrics(StatsdBatcher& b) {
  const mission::PerceptionCounters pc =
      s_.perception.counters.load().value_or(mission::PerceptionCounters{});
  counter(b, "frames", pc.frames, last_frames_);
  counter(b, "proposals", pc.proposals, last_proposals_);
  counter(b, "scans.no_pose", pc.scans_without_pose, last_no_pose_);
  b.gauge("perception.tunables_version",
          static_cast<double>(s_.tunables.applied_version.load(std::memory_order_relaxed)));
  if (const auto lat = s_.perception.latency.load()) {
    for (int i = 0; i < lat->count; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const std::string tag = std::string("stage:") + lat->names[k].data();
      b.gauge("frame.latency_ms", lat->p50_ms[k], tag + ",quantile:p50");
      b.gauge("frame.latency_ms", lat->p99_ms[k], tag + ",quantile:p99");
    }
    b.gauge("frame.latency_ms", lat->total_p50_ms, "stage:total,quantile:p50");
    b.gauge("frame.latency_ms", lat->total_p99_ms, "stage:total,quantile:p99");
  }
}

void HealthReport::add_head_metrics(StatsdBatcher& b) {
  // The head counts as available only while its driver is connected and answering.
  const mission::HeadState state =
      s_.head ? s_.head->state.load(std::memory_order_relaxed) : mission::HeadState::kDisabled;
  const bool up = state == mission::HeadState::kIdle || state == mission::HeadState::kMoving;
  b.gauge("ptz.available", up ? 1.0 : 0.0, std::string("state:") + mission::head_state_name(state));
  if (s_.head != nullptr) {
    counter(b, "ptz.moves", s_.head->moves.load(), last_ptz_moves_);
    counter(b, "ptz.errors", s_.head->errors.load(), last_ptz_errors_);
    counter(b, "ptz.reconnects", s_.head->reconnects.load(), last_ptz_reconnects_);
    counter(b, "ptz.waypoints_dropped_at_relocalisation", s_.head->dropped_at_restart.load(),
            last_ptz_dropped_at_restart_);
    b.gauge("ptz.waypoints_pending", static_cast<double>(s_.head->pending.load()));
    b.gauge("ptz.observed_voxels", static_cast<double>(s_.head->voxels.load()));
  }
  if (s_.detection != nullptr && s_.detector != nullptr) {
    counter(b, "detector.frames", s_.detection->frames.load(), last_det_frames_);
    counter(b, "detector.detections", s_.detection->detections.load(), last_det_detections_);
    counter(b, "detector.drops", s_.detector->dropped_views.load(), last_det_drops_);
    b.gauge("detector.reports", static_cast<double>(s_.detection->reports.load()));
    b.gauge("detector.latency_ms", static_cast<double>(s_.detector->latency_us_p50.load()) / 1000.0,
            "quantile:p50");
    b.gauge("detector.latency_ms", static_cast<double>(s_.detector->latency_us_max.load()) / 1000.0,
            "quantile:max");
  }
}

void HealthReport::add_camera_metrics(StatsdBatcher& b) {
  const drivers::CameraState state =
      s_.camera ? s_.camera->state() : drivers::CameraState::kDisabled;
  b.gauge("camera.available", state == drivers::CameraState::kStreaming ? 1.0 : 0.0,
          std::string("state:") + drivers::camera_state_name(state));
  if (s_.camera == nullptr) return;
  const drivers::CameraCounters& c = s_.camera->counters();
  counter(b, "camera.frames", c.frames.load(), last_cam_frames_);
  counter(b, "camera.losses", c.losses.load(), last_cam_losses_);
  counter(b, "camera.reopens", c.reopens.load(), last_cam_reopens_);
}

FaultInputs HealthReport::fault_inputs() const {
  const mission::PerceptionCounters pc =
      s_.perception.counters.load().value_or(mission::PerceptionCounters{});
  FaultInputs in;
  in.receiving = s_.loop.first_packet.load(std::memory_order_relaxed);
  in.input_ended = s_.receiver.source_done.load(std::memory_order_relaxed);
  in.data_packets = s_.receiver.data_datagrams.load(std::memory_order_relaxed);
  if (const auto pose = s_.latest_pose.load()) in.pose_age_s = clock_.now_s() - pose->received_s;
  if (s_.sensor_refused != nullptr) in.sensor_refused = s_.sensor_refused->load();
  in.poses_out_of_order = pc.poses_out_of_order;
  in.poses_duplicate = pc.poses_duplicate;
  if (s_.odometry_udp != nullptr) {
    in.odometry_refused = s_.odometry_udp->foreign_source.load();
    in.poses_out_of_order += s_.odometry_udp->out_of_order.load();
    in.poses_duplicate += s_.odometry_udp->duplicates.load();
  }
  in.pose_jumps = pc.pose_jumps;
  in.relocalisations = pc.relocalisations;
  in.scans_without_pose = pc.scans_without_pose;
  return in;
}

void HealthReport::observe_faults() {
  for (const FaultLogLine& line : faults_.observe(fault_inputs(), clock_.now_s())) {
    if (line.warning) {
      spdlog::warn("{}", line.text);
    } else {
      spdlog::info("{}", line.text);
    }
  }
  sensor_silent_.store(faults_.sensor_silent(), std::memory_order_relaxed);
  odometry_stale_.store(faults_.odometry_stale(), std::memory_order_relaxed);
}

void HealthReport::add_fault_metrics(StatsdBatcher& b) {
  const FaultInputs in = fault_inputs();
  counter(b, "packets.refused", in.sensor_refused, last_sensor_refused_);
  counter(b, "odometry.refused", in.odometry_refused, last_odom_refused_);
  counter(b, "odometry.out_of_order", in.poses_out_of_order, last_out_of_order_);
  counter(b, "odometry.duplicates", in.poses_duplicate, last_duplicates_);
  counter(b, "odometry.jumps", in.pose_jumps, last_jumps_);
  counter(b, "odometry.relocalisations", in.relocalisations, last_relocalisations_);
  // As the main thread's fault watch judged them last.
  b.gauge("sensor.silent", sensor_silent_.load(std::memory_order_relaxed) ? 1.0 : 0.0);
  b.gauge("odometry.stale", odometry_stale_.load(std::memory_order_relaxed) ? 1.0 : 0.0);
  const OutputSnapshot out = s_.outputs.snapshot();
  b.gauge("outputs.failing", out.writes_failing ? 1.0 : 0.0);
}

void HealthReport::add_metrics(StatsdBatcher& b) {
  const time::Duration now = clock_.now();
  const double dt = have_last_ ? time::to_seconds(now - last_time_) : 0.0;
  last_time_ = now;
  have_last_ = true;

  const StreamCounters stream = s_.loop.stream.load().value_or(StreamCounters{});
  const QueueCounters pq = s_.packet_queue.counters();
  counter(b, "packets.received", s_.receiver.datagrams.load(std::memory_order_relaxed),
          last_packets_);
  counter(b, "packets.dropped", pq.drops(), last_dropped_, "queue:packets");
  counter(b, "packets.malformed", stream.malformed_packets, last_malformed_);
  counter(b, "packets.lost", stream.lost_packets, last_lost_);
  counter(b, "scans", stream.scans, last_scans_);
  const mission::PerceptionCounters pc =
      s_.perception.counters.load().value_or(mission::PerceptionCounters{});
  if (dt > 0.0) {
    b.gauge("scans.per_s", static_cast<double>(stream.scans - scans_for_rate_) / dt);
    b.gauge("frames.per_s", static_cast<double>(pc.frames - frames_for_rate_) / dt);
  }
  scans_for_rate_ = stream.scans;
  frames_for_rate_ = pc.frames;

  counter(b, "loop.overruns", s_.loop.total_overruns.load(std::memory_order_relaxed),
          last_overruns_);
  if (const auto cycle = s_.loop.cycle.load()) {
    b.gauge("loop.cycles", static_cast<double>(cycle->cycles));
    b.gauge("loop.work_us", cycle->work_p50_us, "quantile:p50");
    b.gauge("loop.work_us", cycle->work_p99_us, "quantile:p99");
    b.gauge("loop.work_us", cycle->work_max_us, "quantile:max");
    b.gauge("loop.jitter_us", cycle->jitter_p50_us, "quantile:p50");
    b.gauge("loop.jitter_us", cycle->jitter_p99_us, "quantile:p99");
    b.gauge("loop.jitter_us", cycle->jitter_max_us, "quantile:max");
  }
  add_queue_metrics(b);
  if (const auto pose = s_.latest_pose.load()) {
    b.gauge("odometry.age_ms", (clock_.now_s() - pose->received_s) * 1000.0);
  }
  counter(b, "odometry.poses", s_.pose_queue.counters().pushed, last_pose_);
  if (s_.odometry_udp != nullptr) {
    counter(b, "odometry.malformed", s_.odometry_udp->malformed_lines.load(), last_odom_bad_);
  }
  add_perception_metrics(b);
  add_head_metrics(b);
  add_camera_metrics(b);
  add_fault_metrics(b);
  b.gauge("outputs.write_errors", static_cast<double>(s_.outputs.snapshot().write_errors()));
  b.gauge("process.rss_bytes", static_cast<double>(resident_bytes()));
}

std::string HealthReport::head_summary() const {
  if (s_.head == nullptr) return "disabled";
  const mission::HeadState st = s_.head->state.load();
  return fmt::format("{} ({} moves, {} arrived, {} errors, {} reconnects)",
                     mission::head_state_name(st), s_.head->moves.load(), s_.head->arrived.load(),
                     s_.head->errors.load(), s_.head->reconnects.load());
}

std::string HealthReport::state() const {
  if (!s_.loop.first_packet.load(std::memory_order_relaxed)) return "waiting for VLP-16";
  std::string faults = faults_.active(clock_.now_s());
  const OutputSnapshot out = s_.outputs.snapshot();
  if (out.writes_failing) {
    if (!faults.empty()) faults += ", ";
    faults += fmt::format("outputs failing: {} records not written ({})", out.failing_lines,
                          std::strerror(out.last_error));
  }
  return faults.empty() ? "running" : "degraded (" + faults + ")";
}

std::string HealthReport::status_line() const {
  const StreamCounters stream = s_.loop.stream.load().value_or(StreamCounters{});
  const QueueCounters pq = s_.packet_queue.counters();
  const mission::PerceptionCounters pc =
      s_.perception.counters.load().value_or(mission::PerceptionCounters{});
  std::string odo = "no odometry";
  if (const auto pose = s_.latest_pose.load()) {
    odo = fmt::format("odometry {:.1f} s old", clock_.now_s() - pose->received_s);
  }
  std::string detector;
  if (s_.detection != nullptr) {
    detector = fmt::format(", detector {} frames, {} reports", s_.detection->frames.load(),
                           s_.detection->reports.load());
  }
  const std::string camera = s_.camera ? drivers::camera_state_name(s_.camera->state()) : "none";
  return fmt::format(
      "{}: {} pkts ({} dropped, {} malformed, {} lost), {} scans, {} frames, {} proposals, {}, "
      "PTZ {}, camera {}{}",
      state(), s_.receiver.datagrams.load(std::memory_order_relaxed), pq.drops(),
      stream.malformed_packets, stream.lost_packets, stream.scans, pc.frames, pc.proposals, odo,
      head_summary(), camera, detector);
}

}  // namespace sightline::daemon
