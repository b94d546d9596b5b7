#pragma once
// Where to point the head to look at a point: pan and tilt from the point in the PTZ frame,
// zoom so an object of a given size fills a chosen fraction of the image width.

#include <Eigen/Core>

#include "sightline/ptz/head_model.hpp"

namespace sightline::ptz {

struct PtzPose {
  double pan_deg = 0.0;
  double tilt_deg = 0.0;
  double zoom = 0.0;  // protocol zoom position
};

enum class AimError : std::uint8_t {
  kNone,
  kTooClose,  // the point is (nearly) at the PTZ origin: no direction
  kPanOutOfRange,
  kTiltOutOfRange,
};
const char* aim_error_name(AimError error);

struct AimRequest {
  Eigen::Vector3d center_lidar = Eigen::Vector3d::Zero();
  double object_size_m = 1.0;   // largest extent of the object
  double image_fraction = 0.5;  // wanted share of the image width the object spans, (0, 1]
};

struct AimResult {
  PtzPose pose;
  double range_m = 0.0;   // PTZ origin to the point
  double hfov_deg = 0.0;  // field of view at the chosen zoom (after clamping to the lens)
};

AimError aim_at(const HeadModel& model, const AimRequest& request, AimResult& out);

// Unit vector of the optical axis at (pan, tilt) in the PTZ frame.
Eigen::Vector3d ptz_axis(double pan_deg, double tilt_deg);

// Angle between two viewing directions [deg].
double angle_between_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

}  // namespace sightline::ptz
