// --check-config: the configuration as the daemon will use it, defaults filled in.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "sightline/daemon/daemon_app.hpp"

namespace sightline::daemon {

namespace {

void print_thread(const char* name, const config::ThreadConfig& t) {
  fmt::print("  {}: {{priority: {}, cpus: [{}]}}\n", name, t.fifo_priority,
             fmt::join(t.cpus, ", "));
}

}  // namespace

void print_effective_config(const config::SightlineConfig& c) {
  fmt::print("# effective configuration of {}\n", c.source);
  const auto& s = c.sensor;
  fmt::print("sensor:\n  model: {}\n  min_range_m: {}\n  max_range_m: {}\n  cut_azimuth_deg: {}\n",
             model_name(s.stream.calibration.model), s.stream.range.min_range_m,
             s.stream.range.max_range_m, s.stream.assembler.cut_azimuth_deg);
  fmt::print("  max_points_per_scan: {}\n  max_firings_per_scan: {}\n",
             s.stream.assembler.max_points_per_scan, s.stream.assembler.max_firings_per_scan);
  fmt::print("  data_port: {}\n  position_port: {}\n  bind_address: {}\n  allowed_source: \"{}\"\n",
             s.data_port, s.position_port, s.bind_address, s.allowed_source);
  fmt::print("  receive_buffer_bytes: {}\n", s.receive_buffer_bytes);
  const auto& t = c.daemon.threads;
  fmt::print("threads:\n");
  print_thread("receiver", t.receiver);
  print_thread("odometry", t.odometry);
  print_thread("realtime", t.realtime);
  print_thread("ptz", t.ptz);
  print_thread("output", t.output);
  print_thread("metrics", t.metrics);
  fmt::print("  lock_memory: {}\n  prefault_stack_kib: {}\n  cycle_us: {}\n", t.lock_memory,
             t.prefault_stack_kib, t.cycle_us);
  fmt::print("  packet_queue: {}\n  pose_queue: {}\n  output_queue: {}\n  proposal_queue: {}\n",
             t.packet_queue, t.pose_queue, t.output_queue, t.proposal_queue);
  fmt::print("  ready_timeout_s: {}\n", t.ready_timeout_s);
  const auto& o = c.daemon.outputs;
  fmt::print(
      "outputs:\n  folder: {}\n  max_file_bytes: {}\n  keep_files: {}\n  udp_target: \"{}\"\n",
      o.folder, o.max_file_bytes, o.keep_files, o.udp_target);
  const auto& m = c.daemon.metrics;
  fmt::print("metrics:\n  enabled: {}\n  target: {}\n  interval_s: {}\n  prefix: {}\n", m.enabled,
             m.target, m.interval_s, m.prefix);
  fmt::print("  tags: \"{}\"\n  datagram_limit_bytes: {}\n", m.tags, m.datagram_limit_bytes);
  const auto& u = c.daemon.odometry_udp;
  fmt::print("odometry_udp:\n  enabled: {}\n  bind_address: {}\n  port: {}\n", u.enabled,
             u.bind_address, u.port);
  fmt::print("  allowed_source: \"{}\"\n  replay_lookahead_s: {}\n", u.allowed_source,
             u.replay_lookahead_s);
  const auto& h = c.head;
  fmt::print("head:\n  enabled: {}\n  profile: {}\n  device: \"{}\"\n  baud: {}\n", h.enabled,
             h.profile, h.device, h.baud);
  const auto& p = c.planner;
  fmt::print("planner:\n  image_fraction: {}\n  min_unobserved_voxels: {}\n  max_range_m: {}\n",
             p.image_fraction, p.min_unobserved_voxels, p.max_range_m);
  fmt::print("  frustum_rays_h: {}\n  frustum_rays_v: {}\n  frustum_max_range_m: {}\n",
             p.frustum_rays_h, p.frustum_rays_v, p.frustum_max_range_m);
  fmt::print("  observed_fov_fraction: {}\n", p.observed_fov_fraction);
  fmt::print("  mark_band_m: {}\n  resolved_range_wide_m: {}\n  resolved_object_size_m: {}\n",
             p.mark_band_m, p.resolved_range_wide_m, p.resolved_object_size_m);
  fmt::print("  map: {{voxel_size_m: {}, capacity: {}, evict_fraction: {}}}\n", p.map.voxel_size_m,
             p.map.capacity, p.map.evict_fraction);
  fmt::print("  queue: {{capacity: {}, stale_after_s: {}, order: {}, merge_margin_deg: {}}}\n",
             p.queue.capacity, p.queue.stale_after_s,
             p.queue.order == planner::QueueOrder::kNearestFirst ? "nearest_first" : "oldest_first",
             p.queue.merge_margin_deg);
}

}  // namespace sightline::daemon
