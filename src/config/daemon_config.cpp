#include "sightline/config/daemon_config.hpp"

#include <cmath>

namespace sightline::config {
namespace {

ThreadConfig parse_thread(Section s, const ThreadConfig& fallback) {
  ThreadConfig c;
  c.fifo_priority = static_cast<int>(s.integer("priority", fallback.fifo_priority, 0, 99));
  const auto cpus = s.numbers("cpus", {}, 0, 1023);
  for (double cpu : cpus) {
    if (cpu != std::floor(cpu)) s.fail("cpus", "CPU indices are whole numbers");
    c.cpus.push_back(static_cast<int>(cpu));
  }
  s.finish();
  return c;
}

void parse_threads(Section s, ThreadsConfig& c) {
  const ThreadsConfig d;
  c.receiver = parse_thread(s.child("receiver"), d.receiver);
  c.odometry = parse_thread(s.child("odometry"), d.odometry);
  c.realtime = parse_thread(s.child("realtime"), d.realtime);
  c.ptz = parse_thread(s.child("ptz"), d.ptz);
  c.output = parse_thread(s.child("output"), d.output);
  c.metrics = parse_thread(s.child("metrics"), d.metrics);
  c.lock_memory = s.flag("lock_memory", d.lock_memory);
  c.prefault_stack_kib =
      static_cast<std::uint32_t>(s.integer("prefault_stack_kib", d.prefault_stack_kib, 0, 8192));
  c.cycle_us = static_cast<std::uint32_t>(s.integer("cycle_us", d.cycle_us, 100, 1'000'000));
  c.packet_queue =
      static_cast<std::uint32_t>(s.integer("packet_queue", d.packet_queue, 16, 1 << 20));
  c.pose_queue = static_cast<std::uint32_t>(s.integer("pose_queue", d.pose_queue, 16, 1 << 20));
  c.output_queue =
      static_cast<std::uint32_t>(s.integer("output_queue", d.output_queue, 16, 1 << 20));
  c.proposal_queue =
      static_cast<std::uint32_t>(s.integer("proposal_queue", d.proposal_queue, 16, 1 << 20));
  c.ready_timeout_s = s.number("ready_timeout_s", d.ready_timeout_s, 0.0, 600.0);
  s.finish();
}

void parse_outputs(Section s, OutputsConfig& c) {
  const OutputsConfig d;
  c.folder = s.text("folder", d.folder);
  if (c.folder.empty()) s.fail("folder", "must name a folder");
  c.max_file_bytes = static_cast<std::uint64_t>(
      s.integer("max_file_bytes", static_cast<std::int64_t>(d.max_file_bytes), 4096, 1LL << 40));
  c.keep_files = static_cast<int>(s.integer("keep_files", d.keep_files, 0, 1000));
  c.udp_target = s.text("udp_target", d.udp_target);
  s.finish();
}

void parse_metrics(Section s, MetricsConfig& c) {
  const MetricsConfig d;
  c.enabled = s.flag("enabled", d.enabled);
  c.target = s.text("target", d.target);
  c.interval_s = s.number("interval_s", d.interval_s, 0.1, 60.0);
  c.prefix = s.text("prefix", d.prefix);
  c.tags = s.text("tags", d.tags);
  c.datagram_limit_bytes = static_cast<std::uint32_t>(
      s.integer("datagram_limit_bytes", d.datagram_limit_bytes, 256, 65000));
  s.finish();
}

void parse_odometry_udp(Section s, OdometryUdpConfig& c) {
  const OdometryUdpConfig d;
  c.enabled = s.flag("enabled", d.enabled);
  c.bind_address = s.text("bind_address", d.bind_address);
  c.port = static_cast<std::uint16_t>(s.integer("port", d.port, 1, 65535));
  c.allowed_source = s.text("allowed_source", d.allowed_source);
  c.replay_lookahead_s = s.number("replay_lookahead_s", d.replay_lookahead_s, 0.0, 60.0);
  s.finish();
}

}  // namespace

DaemonConfig parse_daemon_config(Section& root) {
  DaemonConfig c;
  parse_threads(root.child("threads"), c.threads);
  parse_outputs(root.child("outputs"), c.outputs);
  parse_metrics(root.child("metrics"), c.metrics);
  parse_odometry_udp(root.child("odometry_udp"), c.odometry_udp);
  return c;
}

}  // namespace sightline::config
