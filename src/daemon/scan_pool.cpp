#include "sightline/daemon/scan_pool.hpp"

#include <algorithm>

namespace sightline::daemon {

void copy_scan(const Scan& from, Scan& to) {
  to.index = from.index;
  to.start_time_s = from.start_time_s;
  to.end_time_s = from.end_time_s;
  to.partial = from.partial;
  to.overflowed = from.overflowed;
  to.lost_packets = from.lost_packets;
  to.dropped_points = from.dropped_points;
  to.ring_count = from.ring_count;
  // The buffers were reserved for the largest scan the assembler can emit; never grow them.
  const std::size_t points = std::min(from.points.size(), to.points.capacity());
  const std::size_t firings = std::min(from.firings.size(), to.firings.capacity());
  to.points.assign(from.points.begin(), from.points.begin() + static_cast<long>(points));
  to.firings.assign(from.firings.begin(), from.firings.begin() + static_cast<long>(firings));
}

ScanPool::ScanPool(std::size_t buffers, std::size_t max_points, std::size_t max_firings)
    : scans_(std::max<std::size_t>(buffers, 1)), free_(scans_.size()), full_(scans_.size()) {
  for (std::uint32_t i = 0; i < scans_.size(); ++i) {
    scans_[i].reserve_resident(max_points, max_firings);
    free_.push(i);
  }
}

bool ScanPool::offer(const Scan& scan) {
  std::uint32_t i = 0;
  if (!free_.pop(i)) {
    dropped_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  copy_scan(scan, scans_[i]);
  in_use_.fetch_add(1, std::memory_order_acq_rel);
  full_.push(i);
  return true;
}

const Scan* ScanPool::peek() {
  if (!holding_) {
    if (!full_.pop(held_)) return nullptr;
    holding_ = true;
  }
  return &scans_[held_];
}

void ScanPool::release() {
  if (!holding_) return;
  holding_ = false;
  free_.push(held_);
  in_use_.fetch_sub(1, std::memory_order_acq_rel);
  released_.fetch_add(1, std::memory_order_release);
}

std::size_t ScanPool::memory_bytes() const {
  std::size_t bytes = 0;
  for (const Scan& s : scans_) {
    bytes += s.points.capacity() * sizeof(LidarPoint) + s.firings.capacity() * sizeof(ScanFiring);
  }
  return bytes;
}

}  // namespace sightline::daemon
