#include "sightline/sim/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sightline::sim {

using Eigen::Vector3d;

namespace {

constexpr double kSampleSpacingM = 0.05;
constexpr double kHeadingWindowM = 0.6;  // the body turns over about a body length

Vector3d catmull_rom(const Vector3d& p0, const Vector3d& p1, const Vector3d& p2, const Vector3d& p3,
                     double t) {
  const double t2 = t * t, t3 = t2 * t;
  return 0.5 * ((2.0 * p1) + (-p0 + p2) * t + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * t2 +
                (-p0 + 3.0 * p1 - 3.0 * p2 + p3) * t3);
}

}  // namespace

LeggedTrajectory::LeggedTrajectory(const std::vector<Vector3d>& floor_path,
                                   const GaitOptions& options)
    : options_(options) {
  std::vector<Vector3d> distinct;
  for (const Vector3d& p : floor_path) {
    if (distinct.empty() || (p - distinct.back()).norm() > 1e-6) distinct.push_back(p);
  }
  if (distinct.size() < 2) throw std::invalid_argument("trajectory needs two distinct waypoints");
  // Waypoints at most 0.5 m apart first: the spline then rounds corners only locally instead
  // of overshooting along long legs.
  std::vector<Vector3d> way{distinct[0]};
  for (std::size_t i = 1; i < distinct.size(); ++i) {
    const Vector3d d = distinct[i] - distinct[i - 1];
    const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / 0.5)));
    for (int k = 1; k <= n; ++k) way.push_back(distinct[i - 1] + d * (static_cast<double>(k) / n));
  }
  // Dense Catmull-Rom samples through the waypoints.
  for (std::size_t i = 0; i + 1 < way.size(); ++i) {
    const Vector3d& p0 = way[i == 0 ? 0 : i - 1];
    const Vector3d& p3 = way[std::min(i + 2, way.size() - 1)];
    const int n =
        std::max(1, static_cast<int>(std::ceil((way[i + 1] - way[i]).norm() / kSampleSpacingM)));
    for (int k = 0; k < n; ++k) {
      points_.push_back(catmull_rom(p0, way[i], way[i + 1], p3, static_cast<double>(k) / n));
    }
  }
  points_.push_back(way.back());
  arc_.resize(points_.size());
  arc_[0] = 0.0;
  for (std::size_t i = 1; i < points_.size(); ++i) {
    arc_[i] = arc_[i - 1] + (points_[i] - points_[i - 1]).norm();
  }
  // Heading from the chord over a window around each sample, unwrapped so it interpolates.
  yaw_.resize(points_.size());
  const auto window = static_cast<std::ptrdiff_t>(kHeadingWindowM / kSampleSpacingM);
  const auto last = static_cast<std::ptrdiff_t>(points_.size()) - 1;
  for (std::ptrdiff_t i = 0; i <= last; ++i) {
    const Vector3d d = points_[static_cast<std::size_t>(std::min(i + window, last))] -
                       points_[static_cast<std::size_t>(std::max(i - window, std::ptrdiff_t{0}))];
    double yaw = std::atan2(d.y(), d.x());
    if (i > 0) {
      const double prev = yaw_[static_cast<std::size_t>(i - 1)];
      yaw = prev + std::remainder(yaw - prev, 2.0 * std::numbers::pi);
    }
    yaw_[static_cast<std::size_t>(i)] = yaw;
  }
}

Eigen::Isometry3d LeggedTrajectory::pose(double t) const {
  const double walked = std::max(0.0, t - options_.start_time_s);
  const double s = std::min(walked * options_.speed_mps, arc_.back());
  const auto upper = std::upper_bound(arc_.begin(), arc_.end(), s);
  const std::size_t i1 =
      std::min<std::size_t>(static_cast<std::size_t>(upper - arc_.begin()), arc_.size() - 1);
  const std::size_t i0 = i1 == 0 ? 0 : i1 - 1;
  const double span = arc_[i1] - arc_[i0];
  const double f = span > 0.0 ? std::clamp((s - arc_[i0]) / span, 0.0, 1.0) : 0.0;
  const Vector3d floor = points_[i0] + f * (points_[i1] - points_[i0]);
  const double heading = yaw_[i0] + f * (yaw_[i1] - yaw_[i0]);

  // The gait runs while walking; standing still at either end it fades out.
  const bool walking = t > options_.start_time_s && s < arc_.back();
  const double phase = 2.0 * std::numbers::pi * options_.step_hz * walked;
  const double deg = std::numbers::pi / 180.0;
  const double roll = walking ? options_.roll_amplitude_deg * deg * std::sin(phase) : 0.0;
  const double pitch =
      walking ? options_.pitch_amplitude_deg * deg * std::sin(2.0 * phase + 0.7) : 0.0;
  const double sway = walking ? options_.yaw_sway_deg * deg * std::sin(phase + 1.9) : 0.0;
  const double bob = walking ? options_.bob_amplitude_m * std::sin(2.0 * phase) : 0.0;

  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() =
      (Eigen::AngleAxisd(heading + sway, Vector3d::UnitZ()) *
       Eigen::AngleAxisd(pitch, Vector3d::UnitY()) * Eigen::AngleAxisd(roll, Vector3d::UnitX()))
          .toRotationMatrix();
  pose.translation() = floor + Vector3d(0.0, 0.0, options_.lidar_height_m + bob);
  return pose;
}

}  // namespace sightline::sim
