#include "sightline/ptz/waypoint_math.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sightline::ptz {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr double kMinRangeM = 0.05;

}  // namespace

const char* aim_error_name(AimError error) {
  switch (error) {
    case AimError::kNone:
      return "none";
    case AimError::kTooClose:
      return "too close to the head";
    case AimError::kPanOutOfRange:
      return "pan out of range";
    case AimError::kTiltOutOfRange:
      return "tilt out of range";
  }
  return "unknown";
}

Eigen::Vector3d ptz_axis(double pan_deg, double tilt_deg) {
  const double p = pan_deg / kDegPerRad;
  const double t = tilt_deg / kDegPerRad;
  return {std::cos(t) * std::cos(p), std::cos(t) * std::sin(p), std::sin(t)};
}

double angle_between_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  // atan2 of cross and dot stays accurate for small angles, unlike acos.
  return std::atan2(a.cross(b).norm(), a.dot(b)) * kDegPerRad;
}

AimError aim_at(const HeadModel& model, const AimRequest& request, AimResult& out) {
  const Eigen::Vector3d p = model.T_lidar_ptz.inverse() * request.center_lidar;
  const double range = p.norm();
  if (range < kMinRangeM) return AimError::kTooClose;
  AimResult r;
  r.range_m = range;
  r.pose.pan_deg = std::atan2(p.y(), p.x()) * kDegPerRad;
  r.pose.tilt_deg = std::atan2(p.z(), std::hypot(p.x(), p.y())) * kDegPerRad;
  if (r.pose.pan_deg < model.pan_min_deg || r.pose.pan_deg > model.pan_max_deg) {
    return AimError::kPanOutOfRange;
  }
  if (r.pose.tilt_deg < model.tilt_min_deg || r.pose.tilt_deg > model.tilt_max_deg) {
    return AimError::kTiltOutOfRange;
  }
  // Angular size of the object, then the field of view in which it spans `image_fraction`.
  const double half = std::max(request.object_size_m, 0.0) / 2.0;
  const double object_deg = 2.0 * std::atan2(half, range) * kDegPerRad;
  const double fraction = std::clamp(request.image_fraction, 1e-3, 1.0);
  r.pose.zoom = zoom_for_hfov_deg(model, object_deg / fraction);
  r.hfov_deg = hfov_deg_at_zoom(model, r.pose.zoom);
  out = r;
  return AimError::kNone;
}

}  // namespace sightline::ptz
