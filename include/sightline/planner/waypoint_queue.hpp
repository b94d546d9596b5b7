#pragma once
// Pending camera waypoints, fixed capacity. Nearest first by default (or oldest first); a
// waypoint older than the stale timeout is dropped rather than visited (the robot has moved
// on); a proposal that an already-queued view covers is merged into it instead of queued.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "sightline/ptz/waypoint_math.hpp"

namespace sightline::planner {

enum class QueueOrder : std::uint8_t { kNearestFirst, kOldestFirst };

struct WaypointQueueConfig {
  std::size_t capacity = 64;
  double stale_after_s = 10.0;
  QueueOrder order = QueueOrder::kNearestFirst;
  double merge_margin_deg = 1.0;  // the merged object must sit this far inside the view edge
};

struct Waypoint {
  std::uint32_t id = 0;
  std::uint64_t proposal_id = 0;  // the proposal the view was planned for
  ptz::PtzPose pose;              // pan/tilt/zoom in the PTZ frame when planned
  Eigen::Vector3d center_lidar = Eigen::Vector3d::Zero();
  Eigen::Vector3d center_world = Eigen::Vector3d::Zero();
  Eigen::Vector3d extent_m = Eigen::Vector3d::Ones();
  Eigen::Vector3d eye_world = Eigen::Vector3d::Zero();  // PTZ origin when planned
  double range_m = 0.0;
  double hfov_deg = 0.0;
  double vfov_deg = 0.0;
  double angular_radius_deg = 0.0;  // half the angle the object spans
  double created_s = 0.0;
  std::uint16_t merged = 0;  // proposals merged into this view
};

enum class PushResult : std::uint8_t { kQueued, kMerged, kFull };

struct WaypointQueueCounters {
  std::uint64_t queued = 0;
  std::uint64_t merged = 0;
  std::uint64_t full = 0;
  std::uint64_t stale = 0;
  std::uint64_t popped = 0;
};

class WaypointQueue {
 public:
  explicit WaypointQueue(const WaypointQueueConfig& config);

  // `merged_into` gets the id of the waypoint a merged proposal joined.
  PushResult push(const Waypoint& waypoint, std::uint32_t* merged_into = nullptr);
  // Drops stale waypoints, then takes the best one. False when nothing is pending.
  bool pop(double now_s, Waypoint& out);
  std::size_t drop_stale(double now_s);

  std::size_t size() const { return items_.size(); }
  void clear() { items_.clear(); }  // keeps the reserved capacity
  const WaypointQueueCounters& counters() const { return counters_; }

 private:
  bool covers(const Waypoint& view, const Waypoint& object) const;

  WaypointQueueConfig config_;
  std::vector<Waypoint> items_;  // reserved to capacity at construction, never grows beyond
  WaypointQueueCounters counters_;
};

}  // namespace sightline::planner
