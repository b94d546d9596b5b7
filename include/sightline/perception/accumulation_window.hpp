#pragma once
// The sliding window of the last N_c admitted scans, stored in the world frame (each point
// deskewed by its own firing time when deskew is on), and its transform into a LiDAR frame.

#include <cstdint>
#include <span>
#include <vector>

#include "sightline/perception/cloud.hpp"
#include "sightline/perception/deskew_grid.hpp"
#include "sightline/perception/perception_options.hpp"
#include "sightline/perception/pose.hpp"
#include "sightline/perception/pose_buffer.hpp"
#include "sightline/velodyne/scan.hpp"

namespace sightline::perception {

enum class Admission {
  kAdmitted,
  kNotMoved,  // moved less than d_min and turned less than theta_min since the last admitted
  kNoPose,    // odometry does not cover the scan (outside the span or across a gap)
  kEmptyScan,
};

const char* to_string(Admission admission);

struct AccumulationCounters {
  std::uint64_t scans_offered = 0;
  std::uint64_t scans_admitted = 0;
  std::uint64_t scans_not_moved = 0;
  std::uint64_t scans_without_pose = 0;
  std::uint64_t points_without_pose = 0;  // deskew: this point's own time is not covered
  std::uint64_t points_over_capacity = 0;
};

// p_lidar = R^T (p_world - t) for one frame pose. The origin is split into a float and the
// float of its remainder, so that far from the world origin the subtraction keeps nearly double
// precision in float arithmetic: the vectorised projection converts nothing to double (that
// conversion was a fifth of its polar pass). One definition for transform_into() and the fused
// projection, so both give the same bits.
struct WorldToLidar {
  explicit WorldToLidar(const TimedPose& frame_pose);
  float rt[9];  // R^T, row-major
  float origin_high[3];
  float origin_low[3];  // origin - origin_high

  void apply(const CloudPoint& in, float& x, float& y, float& z) const {
    const float dx = (in.x - origin_high[0]) - origin_low[0];
    const float dy = (in.y - origin_high[1]) - origin_low[1];
    const float dz = (in.z - origin_high[2]) - origin_low[2];
    x = rt[0] * dx + (rt[1] * dy + rt[2] * dz);
    y = rt[3] * dx + (rt[4] * dy + rt[5] * dz);
    z = rt[6] * dx + (rt[7] * dy + rt[8] * dz);
  }
};

class AccumulationWindow {
 public:
  explicit AccumulationWindow(const AccumulationOptions& options);
  // New thresholds (d_min, theta_min, deskew, f); the sizes must be the constructor's.
  void retune(const AccumulationOptions& options) { options_ = options; }
  // Forgets every admitted scan (the track they were placed on was abandoned); counters stay.
  void clear() {
    next_slot_ = 0;
    filled_ = 0;
    have_admitted_ = false;
  }

  // Admits the scan if the robot moved enough; `scan_pose` is the pose at the scan's end time.
  Admission offer(const Scan& scan, const PoseBuffer& poses, TimedPose& scan_pose);
  // Writes every point of the window into `lidar` (the inverse of `frame_pose`) into `out`.
  void transform_into(const TimedPose& frame_pose, Cloud& out) const;

  // The points of admitted slot s < scans() in the world frame, as stored: storage index
  // (what the range image's `index` holds) = s * max_points_per_scan + i.
  std::span<const CloudPoint> slot_points(std::uint32_t s) const {
    return {points_.data() + slots_[s].first, slots_[s].count};
  }
  std::uint32_t slot_first(std::uint32_t s) const { return slots_[s].first; }
  const CloudPoint* storage() const { return points_.data(); }

  std::uint32_t scans() const { return filled_; }
  std::size_t points() const;
  std::size_t capacity_points() const {
    return static_cast<std::size_t>(options_.window_scans) * options_.max_points_per_scan;
  }
  const AccumulationCounters& counters() const { return counters_; }
  const TimedPose& last_admitted() const { return last_admitted_; }
  std::size_t memory_bytes() const {
    return capacity_points() * sizeof(CloudPoint) +
           DeskewGrid::memory_bytes(deskew_grid_.capacity());
  }

 private:
  struct Slot {
    std::uint32_t first = 0;  // offset of this slot's points in points_
    std::uint32_t count = 0;
  };

  std::uint32_t deskew_into(const Scan& scan, std::size_t n, const PoseBuffer& poses,
                            CloudPoint* out);

  AccumulationOptions options_;
  DeskewGrid deskew_grid_;
  std::vector<CloudPoint> points_;  // world frame, window_scans slots of max_points_per_scan
  std::vector<Slot> slots_;
  std::uint32_t next_slot_ = 0;
  std::uint32_t filled_ = 0;
  bool have_admitted_ = false;
  TimedPose last_admitted_;
  AccumulationCounters counters_;
};

}  // namespace sightline::perception
