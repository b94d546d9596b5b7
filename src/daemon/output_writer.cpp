#include "sightline/daemon/output_writer.hpp"

#include <fmt/format.h>

#include <chrono>
#include <thread>

#include "sightline/daemon/base_station_link.hpp"

namespace sightline::daemon {

std::string scan_json(const ScanRecord& r) {
  return fmt::format(
      "{{\"scan\":{},\"start\":{:.6f},\"end\":{:.6f},\"points\":{},\"firings\":{},"
      "\"partial\":{},\"lost_packets\":{},\"dropped_points\":{},\"overflowed\":{}}}",
      r.index, r.start_time_s, r.end_time_s, r.points, r.firings, r.partial, r.lost_packets,
      r.dropped_points, r.overflowed);
}

std::string frame_json(const FrameRecord& r) {
  return fmt::format(
      "{{\"t\":{:.6f},\"frame\":{},\"window_points\":{},\"clusters\":{},\"proposals\":{},"
      "\"total_ms\":{:.3f}}}",
      r.time_s, r.frame, r.window_points, r.clusters, r.proposals, r.total_ms);
}

std::string proposal_json(const ProposalRecord& r) {
  auto v3 = [](const std::array<double, 3>& v) {
    return fmt::format("[{:.4f},{:.4f},{:.4f}]", v[0], v[1], v[2]);
  };
  return fmt::format(
      "{{\"t\":{:.6f},\"id\":{},\"center_world\":{},\"center_lidar\":{},\"extent\":{},"
      "\"points\":{},\"mean_intensity\":{:.3f},\"normal_std\":{:.5f},\"range\":{:.4f}}}",
      r.time_s, r.id, v3(r.center_world), v3(r.center_lidar), v3(r.extent), r.points,
      r.mean_intensity, r.normal_std, r.range_m);
}

OutputWriter::OutputWriter(const OutputOptions& o)
    : scans_(o.folder, "scans.jsonl", o.max_file_bytes, o.keep_files),
      frames_(o.folder, "frames.jsonl", o.max_file_bytes, o.keep_files),
      proposals_(o.folder, "proposals.jsonl", o.max_file_bytes, o.keep_files) {
  if (!o.udp_target.empty()) udp_ = std::make_unique<BaseStationLink>(o.udp_target);
}

OutputWriter::~OutputWriter() = default;

void OutputWriter::write(const OutputRecord& r) {
  bool ok = true;
  switch (r.kind) {
    case OutputKind::kScan:
      ok = scans_.write_line(scan_json(r.scan));
      counters_.scans.fetch_add(1, std::memory_order_relaxed);
      break;
    case OutputKind::kFrame:
      ok = frames_.write_line(frame_json(r.frame));
      counters_.frames.fetch_add(1, std::memory_order_relaxed);
      break;
    case OutputKind::kProposal: {
      const std::string line = proposal_json(r.proposal);
      ok = proposals_.write_line(line);
      counters_.proposals.fetch_add(1, std::memory_order_relaxed);
      if (udp_) {
        (udp_->send(line) ? counters_.datagrams_sent : counters_.datagram_errors)
            .fetch_add(1, std::memory_order_relaxed);
      }
      break;
    }
  }
  if (!ok) counters_.write_errors.fetch_add(1, std::memory_order_relaxed);
}

std::size_t OutputWriter::drain(DropOldestQueue<OutputRecord>& queue) {
  std::size_t n = 0;
  while (queue.consume_one([&](const OutputRecord& r) { write(r); })) ++n;
  if (n > 0) flush();
  return n;
}

void OutputWriter::flush() {
  scans_.flush();
  frames_.flush();
  proposals_.flush();
}

void OutputWriter::run(DropOldestQueue<OutputRecord>& queue,
                       const std::atomic<bool>& producer_finished) {
  while (!producer_finished.load(std::memory_order_acquire)) {
    if (drain(queue) == 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  drain(queue);
  flush();
}

}  // namespace sightline::daemon
