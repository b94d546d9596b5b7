#include "sightline/daemon/health_report.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

#include "sightline/daemon/monotonic_clock.hpp"
#include "sightline/daemon/perception_stage.hpp"
#include "sightline/daemon/ptz_stage.hpp"

namespace sightline::daemon {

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
                           std::uint64_t& last, const char* tags) {
  b.counter(name, static_cast<std::int64_t>(total >= last ? total - last : 0), tags);
  last = total;
}

void HealthReport::add_metrics(StatsdBatcher& b) {
  const auto now = std::chrono::steady_clock::now();
  const double dt = have_last_ ? std::chrono::duration<double>(now - last_time_).count() : 0.0;
  last_time_ = now;
  have_last_ = true;

  const StreamCounters stream = s_.loop.stream.load().value_or(StreamCounters{});
  const QueueCounters pq = s_.packet_queue.counters();
  const QueueCounters poq = s_.pose_queue.counters();
  const QueueCounters oq = s_.output_queue.counters();

  counter(b, "packets.received", s_.receiver.datagrams.load(std::memory_order_relaxed),
          last_packets_);
  counter(b, "packets.dropped", pq.drops(), last_dropped_, "queue:packets");
  counter(b, "packets.malformed", stream.malformed_packets, last_malformed_);
  counter(b, "packets.lost", stream.lost_packets, last_lost_);
  counter(b, "scans", stream.scans, last_scans_);
  const std::uint64_t frames = s_.loop.frames.load(std::memory_order_relaxed);
  const std::uint64_t proposals = s_.loop.proposals.load(std::memory_order_relaxed);
  counter(b, "frames", frames, last_frames_);
  counter(b, "proposals", proposals, last_proposals_);
  if (dt > 0.0) {
    b.gauge("scans.per_s", static_cast<double>(stream.scans - scans_for_rate_) / dt);
    b.gauge("frames.per_s", static_cast<double>(frames - frames_for_rate_) / dt);
  }
  scans_for_rate_ = stream.scans;
  frames_for_rate_ = frames;

  const std::uint64_t overruns = s_.loop.total_overruns.load(std::memory_order_relaxed);
  counter(b, "loop.overruns", overruns, last_overruns_);
  if (const auto cycle = s_.loop.cycle.load()) {
    b.gauge("loop.cycles", static_cast<double>(cycle->cycles));
    b.gauge("loop.work_us", cycle->work_p50_us, "quantile:p50");
    b.gauge("loop.work_us", cycle->work_p99_us, "quantile:p99");
    b.gauge("loop.work_us", cycle->work_max_us, "quantile:max");
    b.gauge("loop.jitter_us", cycle->jitter_p50_us, "quantile:p50");
    b.gauge("loop.jitter_us", cycle->jitter_p99_us, "quantile:p99");
    b.gauge("loop.jitter_us", cycle->jitter_max_us, "quantile:max");
  }

  b.gauge("queue.depth", static_cast<double>(pq.depth), "queue:packets");
  b.gauge("queue.depth", static_cast<double>(poq.depth), "queue:poses");
  b.gauge("queue.depth", static_cast<double>(oq.depth), "queue:outputs");
  counter(b, "queue.drops", poq.drops(), last_pose_drop_, "queue:poses");
  counter(b, "queue.drops", oq.drops(), last_out_drop_, "queue:outputs");
  if (s_.proposal_queue != nullptr) {
    const QueueCounters prq = s_.proposal_queue->counters();
    b.gauge("queue.depth", static_cast<double>(prq.depth), "queue:proposals");
    counter(b, "queue.drops", prq.drops(), last_proposal_drop_, "queue:proposals");
  }

  if (const auto pose = s_.latest_pose.load()) {
    b.gauge("odometry.age_ms", (monotonic_s() - pose->received_s) * 1000.0);
  }
  counter(b, "odometry.poses", poq.pushed, last_pose_);
  if (s_.odometry_udp != nullptr) {
    counter(b, "odometry.malformed", s_.odometry_udp->malformed_lines.load(), last_odom_bad_);
  }

  if (s_.perception_wired) {
    counter(b, "scans.no_pose", s_.loop.rejected_scans.load(std::memory_order_relaxed),
            last_no_pose_);
    if (s_.tunables != nullptr) {
      b.gauge("perception.tunables_version",
              static_cast<double>(s_.tunables->applied_version.load(std::memory_order_relaxed)));
    }
    if (const auto lat = s_.loop.stages.load()) {
      for (int i = 0; i < lat->count; ++i) {
        const std::string tag = std::string("stage:") + lat->names[i].data();
        b.gauge("frame.latency_ms", lat->p50_ms[i], tag + ",quantile:p50");
        b.gauge("frame.latency_ms", lat->p99_ms[i], tag + ",quantile:p99");
      }
      b.gauge("frame.latency_ms", lat->total_p50_ms, "stage:total,quantile:p50");
      b.gauge("frame.latency_ms", lat->total_p99_ms, "stage:total,quantile:p99");
    }
  }
  // The head counts as available only while its driver is connected and answering.
  const PtzState ptz_state = s_.ptz ? s_.ptz->state.load() : PtzState::kDisabled;
  const bool ptz_up = ptz_state == PtzState::kIdle || ptz_state == PtzState::kMoving;
  b.gauge("ptz.available", ptz_up ? 1.0 : 0.0, std::string("state:") + ptz_state_name(ptz_state));
  if (s_.ptz != nullptr) {
    counter(b, "ptz.moves", s_.ptz->moves.load(), last_ptz_moves_);
    counter(b, "ptz.errors", s_.ptz->errors.load(), last_ptz_errors_);
    counter(b, "ptz.reconnects", s_.ptz->reconnects.load(), last_ptz_reconnects_);
    b.gauge("ptz.waypoints_pending", static_cast<double>(s_.ptz->pending.load()));
    b.gauge("ptz.observed_voxels", static_cast<double>(s_.ptz->voxels.load()));
  }
  if (s_.outputs != nullptr) {
    b.gauge("outputs.write_errors", static_cast<double>(s_.outputs->write_errors.load()));
  }
  b.gauge("process.rss_bytes", static_cast<double>(resident_bytes()));
}

std::string HealthReport::ptz_summary() const {
  if (s_.ptz == nullptr) return "disabled";
  const PtzState st = s_.ptz->state.load();
  return fmt::format("{} ({} moves, {} arrived, {} errors, {} reconnects)", ptz_state_name(st),
                     s_.ptz->moves.load(), s_.ptz->arrived.load(), s_.ptz->errors.load(),
                     s_.ptz->reconnects.load());
}

std::string HealthReport::status_line() const {
  const StreamCounters stream = s_.loop.stream.load().value_or(StreamCounters{});
  const QueueCounters pq = s_.packet_queue.counters();
  std::string odo = "no odometry";
  if (const auto pose = s_.latest_pose.load()) {
    odo = fmt::format("odometry {:.1f} s old", monotonic_s() - pose->received_s);
  }
  const bool receiving = s_.loop.first_packet.load(std::memory_order_relaxed);
  return fmt::format(
      "{}: {} pkts ({} dropped, {} malformed, {} lost), {} scans, {} frames, {} "
      "proposals, {}, perception {}, PTZ {}",
      receiving ? "running" : "waiting for VLP-16",
      s_.receiver.datagrams.load(std::memory_order_relaxed), pq.drops(), stream.malformed_packets,
      stream.lost_packets, stream.scans, s_.loop.frames.load(), s_.loop.proposals.load(), odo,
      s_.perception_wired ? "on" : "not wired", ptz_summary());
}

}  // namespace sightline::daemon
