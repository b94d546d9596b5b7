#pragma once
// Decides what the camera looks at next and remembers what it has seen. For each proposal:
// aim (pan/tilt from its centre in the PTZ frame, zoom from its size and distance), skip it if
// the observed-voxel map says fewer than `min_unobserved_voxels` of its voxels are still
// unseen, else queue (or merge) a waypoint. After each capture at the head's ACHIEVED pose,
// mark the voxels inside the camera's frustum, up to the depth the LiDAR shows, as observed.
// Allocation-free after construction.

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "sightline/planner/observed_voxel_map.hpp"
#include "sightline/planner/waypoint_queue.hpp"
#include "sightline/ptz/head_model.hpp"
#include "sightline/ptz/waypoint_math.hpp"

namespace sightline::planner {

struct PlannerConfig {
  ObservedVoxelMapConfig map;
  WaypointQueueConfig queue;
  double image_fraction = 0.25;   // share of the image width an object should span
  int min_unobserved_voxels = 4;  // fewer unseen voxels than this: already observed, skip
  double max_range_m = 60.0;      // farther proposals are not worth a look
  int frustum_rays_h = 64;        // rays cast across the view when marking
  int frustum_rays_v = 36;
  double frustum_max_range_m = 40.0;  // marking stops here even if the LiDAR saw farther
  // Share of the view's width and height, about its centre, whose voxels a capture marks. An
  // object near the edge of a view aimed at another may be cut off or blurred by the slew, and
  // the detector is weakest there; it gets a look of its own. 1 marks the whole frame.
  double observed_fov_fraction = 0.5;
  // Depth band in front of the LiDAR surface that is marked too. The skip test looks at
  // surfaces only; marking all free space (a huge band) costs map capacity and would make an
  // object that later walks into seen-empty space look observed.
  double mark_band_m = 1.0;
  // A capture observes a surface only if the detector can resolve it there: up to this range at
  // the widest zoom (the static cameras' range in the dark, 2.5-5 m in the paper), farther in
  // proportion to the magnification. Without it a wide view taken for a near object would mark
  // a distant one behind it as seen, and that one would never get its own zoomed look.
  double resolved_range_wide_m = 3.5;
  // ... for an object this large. A smaller one needs proportionally more magnification for the
  // same pixels on target: a proposal's voxels count as seen only where a view resolved them
  // like a widest-zoom view from resolved_range_wide_m * size / resolved_object_size_m (size:
  // the proposal's largest extent; larger objects are held to resolved_range_wide_m). Without
  // it, a view zoomed for a 0.5 m object 15 m away marks a 7 cm rope coil 23 m away as seen.
  double resolved_object_size_m = 0.5;
};

// What the planner needs of a proposal (the perception output maps onto this).
struct ProposalView {
  Eigen::Vector3d center_lidar = Eigen::Vector3d::Zero();  // LiDAR frame at time t_s
  Eigen::Vector3d center_world = Eigen::Vector3d::Zero();  // odometry (world) frame
  Eigen::Vector3d extent_m = Eigen::Vector3d::Ones();      // full box size
  double t_s = 0.0;
  Eigen::Isometry3d T_world_lidar = Eigen::Isometry3d::Identity();  // odometry at t_s
  std::uint64_t id = 0;  // the proposal's id, carried by its waypoint
};

enum class SkipReason : std::uint8_t {
  kNone,
  kAlreadyObserved,
  kPanOutOfRange,
  kTiltOutOfRange,
  kTooClose,
  kTooFar,
  kQueueFull,
};
const char* skip_reason_name(SkipReason reason);

struct PlanResult {
  SkipReason skip = SkipReason::kNone;
  bool merged = false;  // joined an already queued view
  std::uint32_t waypoint_id = 0;
  Waypoint waypoint;  // the aim, also when skipped as already observed
  BoxCoverage coverage;
  bool unique() const { return skip == SkipReason::kNone; }
};

struct PlannerCounters {
  std::uint64_t proposals = 0;
  std::uint64_t planned = 0;
  std::uint64_t merged = 0;
  std::uint64_t already_observed = 0;
  std::uint64_t skipped_at_pop = 0;       // queued, then seen by another capture before its turn
  std::uint64_t out_of_reach_at_pop = 0;  // the robot turned away before its turn
  std::uint64_t out_of_reach = 0;
  std::uint64_t captures_marked = 0;
  std::uint64_t track_restarts = 0;
  std::uint64_t dropped_at_restart = 0;  // waypoints queued on the abandoned track
};

// Pose of the camera (x optical axis, y left, z up) in the LiDAR frame at a head pose.
Eigen::Isometry3d camera_in_lidar(const ptz::HeadModel& model, const ptz::PtzPose& pose);

class WaypointPlanner {
 public:
  WaypointPlanner(const ptz::HeadModel& head, const PlannerConfig& config);

  // Aims at the proposal and checks the map, without queueing (replay uses this for
  // pan_deg/tilt_deg/zoom/unique).
  PlanResult evaluate(const ProposalView& proposal) const;
  // The finest-view requirement for an object of this extent (resolved_object_size_m).
  double max_wide_range_m(const Eigen::Vector3d& extent_m) const;
  // evaluate(), then queue or merge the waypoint if the proposal is unique.
  PlanResult plan(const ProposalView& proposal);
  // The next waypoint to visit: stale ones are dropped, and ones whose object a capture has
  // covered since they were queued are skipped (counted as already observed). False when none
  // is pending.
  bool next(double now_s, Waypoint& out);
  // As next(), then re-aims the waypoint from its world centre with the robot's pose now (the
  // robot moved since it was planned). Waypoints now out of the head's reach are skipped.
  bool next(double now_s, const Eigen::Isometry3d& T_world_lidar_now, Waypoint& out);

  // After a capture: marks the frustum of the camera at the ACHIEVED head pose as observed.
  // `depth_m(dir_world)` returns the LiDAR range along a world-frame unit direction from the
  // camera (infinity or a large value where the LiDAR saw nothing).
  template <class DepthFn>
  void mark_observed(const Eigen::Isometry3d& T_world_lidar, const ptz::PtzPose& achieved,
                     DepthFn&& depth_m, double t_s);

  // Odometry relocalised: the queued waypoints and the observed map are in the abandoned
  // track's world frame, so both are forgotten (the objects will be proposed again).
  void restart_track();

  const ObservedVoxelMap& map() const { return map_; }
  ObservedVoxelMap& map() { return map_; }
  const WaypointQueue& queue() const { return queue_; }
  const PlannerCounters& counters() const { return counters_; }
  const ptz::HeadModel& head() const { return head_; }

 private:
  ptz::HeadModel head_;
  PlannerConfig config_;
  ObservedVoxelMap map_;
  WaypointQueue queue_;
  std::uint32_t next_id_ = 1;
  PlannerCounters counters_;
};

template <class DepthFn>
void WaypointPlanner::mark_observed(const Eigen::Isometry3d& T_world_lidar,
                                    const ptz::PtzPose& achieved, DepthFn&& depth_m, double t_s) {
  constexpr double kRadPerDeg = std::numbers::pi / 180.0;
  const Eigen::Isometry3d T_world_camera = T_world_lidar * camera_in_lidar(head_, achieved);
  const double hfov = ptz::hfov_deg_at_zoom(head_, achieved.zoom) * kRadPerDeg;
  const double vfov = ptz::vfov_deg_for_hfov(hfov / kRadPerDeg, head_.image_aspect) * kRadPerDeg;
  const Eigen::Vector3d origin = T_world_camera.translation();
  const double magnification = ptz::hfov_deg_at_zoom(head_, head_.zoom_min) * kRadPerDeg / hfov;
  // (the map keeps range / magnification per voxel: how finely this view resolved it)
  const double resolved_m = config_.resolved_range_wide_m * magnification;
  const int nh = std::max(config_.frustum_rays_h, 1);
  const int nv = std::max(config_.frustum_rays_v, 1);
  // Rays through a regular grid on the central observed_fov_fraction of the image plane
  // (tangent space), so they cover it evenly.
  const double th = config_.observed_fov_fraction * std::tan(hfov / 2.0);
  const double tv = config_.observed_fov_fraction * std::tan(vfov / 2.0);
  for (int i = 0; i < nh; ++i) {
    const double u = nh == 1 ? 0.0 : th * (2.0 * i / (nh - 1) - 1.0);
    for (int j = 0; j < nv; ++j) {
      const double v = nv == 1 ? 0.0 : tv * (2.0 * j / (nv - 1) - 1.0);
      // Camera frame: x forward, y left, z up; image u to the right is -y.
      const Eigen::Vector3d dir =
          (T_world_camera.linear() * Eigen::Vector3d(1.0, -u, v)).normalized();
      const double depth = depth_m(static_cast<const Eigen::Vector3d&>(dir));
      const double length = std::min(std::isfinite(depth) ? depth : config_.frustum_max_range_m,
                                     config_.frustum_max_range_m);
      if (length > resolved_m) continue;  // too far to be resolved at this zoom
      map_.mark_ray(origin, dir, length, t_s, length - config_.mark_band_m, magnification);
    }
  }
  ++counters_.captures_marked;
}

}  // namespace sightline::planner
