#include "replay_planner.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace sightline::tools {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// Range from `eye_lidar` to the LiDAR surface along a LiDAR-frame unit direction: the pixel the
// direction falls in (seen from the LiDAR origin; the head sits centimetres from it), and the
// distance from the eye to that pixel's point. Infinity where the image has no return.
double range_image_depth(const perception::RangeImage& image,
                         const perception::ProjectionOptions& projection,
                         const Eigen::Vector3d& eye_lidar, const Eigen::Vector3d& dir_lidar) {
  constexpr double kNone = std::numeric_limits<double>::infinity();
  const double elevation = std::asin(std::clamp(dir_lidar.z(), -1.0, 1.0));
  const double e0 = projection.elevation_min_deg * kDegToRad;
  const double span = (projection.elevation_max_deg - projection.elevation_min_deg) * kDegToRad;
  const double row_f = (elevation - e0) / span * image.rows;
  if (!(row_f >= 0.0) || row_f >= image.rows) return kNone;
  double azimuth = std::atan2(-dir_lidar.y(), dir_lidar.x());  // clockwise from x
  if (azimuth < 0.0) azimuth += 2.0 * std::numbers::pi;
  int col = static_cast<int>(azimuth / (2.0 * std::numbers::pi) * image.cols);
  if (col >= image.cols) col -= image.cols;
  const int pixel = image.at(static_cast<int>(row_f), col);
  if (!image.valid(pixel)) return kNone;
  return (image.xyz[pixel].cast<double>() - eye_lidar).norm();
}

}  // namespace

std::string replay_head_profile(const std::string& head_file, const config::DaemonHeadConfig& head,
                                const std::string& config_file) {
  namespace fs = std::filesystem;
  if (!head_file.empty()) return head_file;
  if (fs::exists(head.profile)) return head.profile;
  const fs::path from_cwd = "config/heads/sony_evi_d70.yaml";
  if (!head.profile_given && fs::exists(from_cwd)) return from_cwd.string();
  throw std::runtime_error(
      config_file + ": head.profile: " + head.profile + " does not exist" +
      (head.profile_given ? "" : " (the default; nor does " + from_cwd.string() + ")") +
      "; name a profile (config/heads/*.yaml) there or pass --head FILE");
}

ReplayPlanner::ReplayPlanner(const ptz::HeadModel& head, const planner::PlannerConfig& config)
    : planner_(std::make_unique<planner::WaypointPlanner>(head, config)) {}

planner::PlanResult ReplayPlanner::visit(const perception::Proposal& proposal,
                                         const perception::FrameResult& frame,
                                         const perception::RangeImage& image,
                                         const perception::ProjectionOptions& projection) {
  const perception::Cluster& c = proposal.cluster;
  planner::ProposalView view;
  view.center_lidar = c.center_lidar.cast<double>();
  view.center_world = c.center_world.cast<double>();
  view.extent_m = c.extent_world.cast<double>();
  view.t_s = proposal.time_s;
  view.T_world_lidar = frame.pose.isometry();
  const planner::PlanResult result = planner_->evaluate(view);
  if (!result.unique()) return result;

  // The ideal head: the achieved pose is the waypoint's, and the capture happens now.
  const ptz::PtzPose& achieved = result.waypoint.pose;
  const Eigen::Vector3d eye_lidar =
      planner::camera_in_lidar(planner_->head(), achieved).translation();
  const Eigen::Matrix3d R_lidar_world = view.T_world_lidar.linear().transpose();
  planner_->mark_observed(
      view.T_world_lidar, achieved,
      [&](const Eigen::Vector3d& dir_world) {
        return range_image_depth(image, projection, eye_lidar, R_lidar_world * dir_world);
      },
      view.t_s);
  return result;
}

}  // namespace sightline::tools
