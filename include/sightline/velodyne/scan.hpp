#pragma once
// One revolution of the sensor, organised by firing so that no-return cells stay visible.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "sightline/velodyne/lidar_point.hpp"

namespace sightline {

// One firing sequence of the scan: a column of the organised scan. A ring whose bit is clear in
// `return_mask` had no return (or one outside the range gate) in this firing.
struct ScanFiring {
  double time_s = 0.0;
  float azimuth_deg = 0.0F;
  std::uint32_t packet_index = 0;  // index of the packet among those on the data port
  std::uint32_t first_point = 0;
  std::uint16_t point_count = 0;
  std::uint8_t firing_in_packet = 0;
  std::uint32_t return_mask = 0;
};

struct Scan {
  std::uint64_t index = 0;  // 0-based count of scans emitted by the assembler
  double start_time_s = 0.0;
  double end_time_s = 0.0;
  // Started mid-revolution (the stream's first scan, or after a gap longer than a revolution)
  // or ended without reaching the cut (the stream's last scan).
  bool partial = false;
  // Points or firings beyond the preallocated capacity were dropped (counted in dropped_points).
  bool overflowed = false;
  std::uint32_t lost_packets = 0;  // packets missing inside this scan
  std::uint32_t dropped_points = 0;
  int ring_count = 16;
  std::vector<LidarPoint> points;   // capacity fixed at construction, never grown
  std::vector<ScanFiring> firings;  // capacity fixed at construction, never grown

  bool has_gap() const { return lost_packets > 0; }
  bool complete() const { return !partial; }

  // Fixes the capacities (empty buffers) and writes every page of them now: reserved but
  // untouched, the pages would be faulted in one by one as ever larger scans arrive, mid-mission,
  // in the real-time loop, and the resident memory would creep up for hours.
  void reserve_resident(std::size_t max_points, std::size_t max_firings) {
    points.reserve(max_points);
    firings.reserve(max_firings);
    points.resize(max_points);
    firings.resize(max_firings);
    points.clear();
    firings.clear();
  }
};

}  // namespace sightline
