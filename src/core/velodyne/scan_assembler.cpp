#include "sightline/velodyne/scan_assembler.hpp"

#include <algorithm>
#include <cmath>

namespace sightline {

ScanAssembler::ScanAssembler(const ScanAssemblerOptions& options) : options_(options) {
  current_.reserve_resident(options_.max_points_per_scan, options_.max_firings_per_scan);
  start_scan(true);  // the stream starts wherever the sensor happens to point
}

bool ScanAssembler::crosses_cut(const FiringInfo& firing) {
  // Azimuth measured from the cut: it falls by about a full turn exactly when the sensor sweeps
  // past the cut. Small backward steps (jitter) are not a new revolution.
  // Both angles lie in [0, 360), so one conditional turn brings the difference there too.
  double relative = firing.azimuth_deg - options_.cut_azimuth_deg;
  if (relative < 0.0) relative += 360.0;
  const bool crossed = have_previous_ && relative < previous_relative_deg_ - 180.0;
  previous_relative_deg_ = relative;
  return crossed;
}

std::uint32_t ScanAssembler::lost_past_cut(const DecodedPacket& packet, std::uint32_t lost) const {
  const int n = packet.firing_count;
  if (lost == 0 || n < 2) return 0;
  double span = packet.firings[n - 1].azimuth_deg - packet.firings[0].azimuth_deg;
  if (span < 0.0) span += 360.0;
  // Consecutive packets start one packet's sweep apart: n firing steps.
  const double step = span * n / (n - 1);
  if (!(step > 0.0)) return 0;
  double past = packet.firings[0].azimuth_deg - options_.cut_azimuth_deg;
  if (past < 0.0) past += 360.0;
  const double fitting = std::floor(past / step);  // lost packets between the cut and this one
  return fitting >= lost ? lost : static_cast<std::uint32_t>(fitting);
}

void ScanAssembler::start_scan(bool partial) {
  current_.index = next_index_++;
  current_.partial = partial;
  current_.overflowed = false;
  current_.lost_packets = 0;
  current_.dropped_points = 0;
  current_.ring_count = options_.ring_count;
  current_.points.clear();
  current_.firings.clear();
  current_.start_time_s = 0.0;
  current_.end_time_s = 0.0;
}

void ScanAssembler::append_firings(const DecodedPacket& packet, int begin, int end,
                                   std::uint32_t packet_index) {
  for (int f = begin; f < end; ++f) {
    const FiringInfo& info = packet.firings[f];
    const std::size_t room_points = current_.points.capacity() - current_.points.size();
    if (current_.firings.size() == current_.firings.capacity() || info.point_count > room_points) {
      current_.overflowed = true;
      current_.dropped_points += info.point_count;
      continue;
    }
    if (current_.firings.empty()) current_.start_time_s = info.time_s;
    ScanFiring& out = current_.firings.emplace_back();
    out.time_s = info.time_s;
    out.azimuth_deg = info.azimuth_deg;
    out.packet_index = packet_index;
    out.first_point = static_cast<std::uint32_t>(current_.points.size());
    out.point_count = info.point_count;
    out.firing_in_packet = static_cast<std::uint8_t>(f);
    out.return_mask = info.return_mask;
    // Points of consecutive firings are contiguous in the packet: copy each run once.
    const LidarPoint* first = packet.points.data() + info.first_point;
    int last = f;
    std::size_t count = info.point_count;
    while (last + 1 < end && current_.firings.size() < current_.firings.capacity() &&
           count + packet.firings[last + 1].point_count <= room_points) {
      ++last;
      const FiringInfo& next = packet.firings[last];
      ScanFiring& more = current_.firings.emplace_back();
      more.time_s = next.time_s;
      more.azimuth_deg = next.azimuth_deg;
      more.packet_index = packet_index;
      more.first_point = static_cast<std::uint32_t>(current_.points.size() + count);
      more.point_count = next.point_count;
      more.firing_in_packet = static_cast<std::uint8_t>(last);
      more.return_mask = next.return_mask;
      count += next.point_count;
    }
    // Within the reserved capacity (checked above): insert never reallocates here.
    current_.points.insert(current_.points.end(), first, first + count);
    current_.end_time_s = packet.firings[last].time_s;
    if (count > 0) current_.end_time_s = std::max(current_.end_time_s, first[count - 1].time_s);
    f = last;
  }
}

}  // namespace sightline
