#pragma once
// A timed pose of the LiDAR frame in the world frame: p_world = rotation * p_lidar + position.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sightline::perception {

struct TimedPose {
  double time_s = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();

  Eigen::Isometry3d isometry() const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = rotation.toRotationMatrix();
    t.translation() = position;
    return t;
  }
};

// Linear position, slerp rotation; u in [0, 1] from a to b.
TimedPose interpolate(const TimedPose& a, const TimedPose& b, double time_s);

// Distance and rotation angle between two poses (for the accumulation admission test).
double translation_between_m(const TimedPose& a, const TimedPose& b);
double rotation_between_deg(const TimedPose& a, const TimedPose& b);

}  // namespace sightline::perception
