#include "sightline/daemon/realtime_loop.hpp"

#include <time.h>

#include <span>

#include "sightline/daemon/monotonic_clock.hpp"

namespace sightline::daemon {

namespace {

timespec to_timespec(std::int64_t ns) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(ns / 1'000'000'000);
  ts.tv_nsec = static_cast<long>(ns % 1'000'000'000);
  return ts;
}

}  // namespace

RealTimeLoop::RealTimeLoop(const LoopOptions& options, LoopQueues queues, FrameStage* stage,
                           LoopShared& shared)
    : options_(options),
      queues_(queues),
      stage_(stage),
      shared_(shared),
      stream_(options.stream),
      sink_(queues.outputs),
      stats_(static_cast<std::int64_t>(options.cycle_us) * 1000) {}

void RealTimeLoop::on_scan(const Scan& scan) {
  scratch_.kind = OutputKind::kScan;
  ScanRecord& r = scratch_.scan;
  r.index = scan.index;
  r.start_time_s = scan.start_time_s;
  r.end_time_s = scan.end_time_s;
  r.points = static_cast<std::uint32_t>(scan.points.size());
  r.firings = static_cast<std::uint32_t>(scan.firings.size());
  r.lost_packets = scan.lost_packets;
  r.dropped_points = scan.dropped_points;
  r.partial = scan.partial;
  r.overflowed = scan.overflowed;
  sink_.emit(scratch_);
  if (stage_ != nullptr) stage_->add_scan(scan, sink_);
}

void RealTimeLoop::handle_packet(const PacketSlot& slot) {
  if (!shared_.first_packet.load(std::memory_order_relaxed)) {
    shared_.first_packet.store(true, std::memory_order_release);
  }
  if (slot.dst_port == options_.position_port) {
    shared_.position_packets.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  if (slot.dst_port != options_.data_port) {
    shared_.foreign_port_packets.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  if (slot.size > PacketSlot::kMaxBytes) {
    shared_.oversized_packets.fetch_add(1, std::memory_order_relaxed);
  }
  const std::size_t n = slot.size > PacketSlot::kMaxBytes ? PacketSlot::kMaxBytes : slot.size;
  stream_.push(std::span<const std::uint8_t>(slot.bytes.data(), n), slot.time_s, slot.index,
               [this](const Scan& scan) { on_scan(scan); });
}

std::size_t RealTimeLoop::cycle() {
  if (stage_ != nullptr) {
    PoseSample pose;
    while (queues_.poses.pop(pose)) stage_->add_pose(pose);
  }
  std::size_t handled = 0;
  while (handled < options_.max_packets_per_cycle &&
         queues_.packets.consume_one([this](const PacketSlot& slot) { handle_packet(slot); })) {
    ++handled;
  }
  if (stage_ != nullptr && stage_->run_frame_if_due(sink_)) {
    shared_.frames.store(stage_->frames(), std::memory_order_relaxed);
    shared_.proposals.store(stage_->proposals(), std::memory_order_relaxed);
  }
  return handled;
}

void RealTimeLoop::publish() {
  shared_.stream.store(stream_.counters());
  shared_.warnings.store(stream_.warnings());
  if (stage_ != nullptr) {
    shared_.rejected_scans.store(stage_->rejected_scans(), std::memory_order_relaxed);
    stage_->latency(latency_);
    shared_.stages.store(latency_);
  }
}

void RealTimeLoop::finish() {
  // Drain whatever the receiver queued before the stop, then close the stream.
  while (cycle() > 0) {
  }
  stream_.finish([this](const Scan& scan) { on_scan(scan); });
  if (stage_ != nullptr) stage_->run_frame_if_due(sink_);
  if (stage_ != nullptr) {
    shared_.frames.store(stage_->frames(), std::memory_order_relaxed);
    shared_.proposals.store(stage_->proposals(), std::memory_order_relaxed);
  }
  publish();
  shared_.finished.store(true, std::memory_order_release);
}

void RealTimeLoop::run(const RunState& run_state) {
  const std::int64_t period = stats_.period_ns();
  std::int64_t next = monotonic_ns() + period;
  std::int64_t next_window = monotonic_ns() + 1'000'000'000;
  std::int64_t next_publish = 0;
  while (!run_state.stopping()) {
    const timespec deadline = to_timespec(next);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr) != 0) {
    }
    const std::int64_t woke = monotonic_ns();
    cycle();
    const std::int64_t now = monotonic_ns();
    if (now >= next_publish) {
      publish();
      next_publish = now + 100'000'000;  // 10 Hz is plenty for metrics and status
    }
    if (now >= next_window) {
      shared_.cycle.store(stats_.take_window());
      next_window += 1'000'000'000;
    }
    stats_.record(now - woke, woke - next);
    shared_.total_overruns.store(stats_.total_overruns(), std::memory_order_relaxed);
    shared_.heartbeat.fetch_add(1, std::memory_order_release);
    next += period;
    // After a long stall, do not replay every missed deadline back to back.
    if (now - next > 10 * period) next = now + period;
  }
  finish();
}

}  // namespace sightline::daemon
