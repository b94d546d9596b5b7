// The walking robot: speed along the path, yaw along the tangent, a few degrees of gait rocking.
#include "sightline/sim/trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace sightline::sim {
namespace {

TEST(LeggedTrajectory, WalksThePathAtItsSpeedWithGaitRollAndPitch) {
  const std::vector<Eigen::Vector3d> path = {{0, 0, 0}, {10, 0, 0}, {10, 10, 0}};
  GaitOptions gait;
  gait.start_time_s = 100.0;
  const LeggedTrajectory traj(path, gait);
  EXPECT_NEAR(traj.path_length_m(), 20.0, 0.6);  // the corner is rounded
  const Eigen::Isometry3d start = traj.pose(100.0);
  EXPECT_NEAR(start.translation().x(), 0.0, 1e-9);
  EXPECT_NEAR(start.translation().z(), gait.lidar_height_m, 1e-9);
  // After 5 s at 0.65 m/s the robot is 3.25 m down the first leg, heading +x.
  const Eigen::Isometry3d p = traj.pose(105.0);
  EXPECT_NEAR(p.translation().x(), 3.25, 0.01);
  EXPECT_NEAR(p.translation().y(), 0.0, 1e-6);
  const Eigen::Vector3d forward = p.linear().col(0);
  EXPECT_NEAR(std::atan2(forward.y(), forward.x()), 0.0, 1.1 * std::numbers::pi / 180.0);
  // On the second leg the robot heads +y.
  const Eigen::Vector3d f2 = traj.pose(100.0 + 16.0 / 0.65).linear().col(0);
  EXPECT_NEAR(std::atan2(f2.y(), f2.x()), std::numbers::pi / 2, 0.03);
  // Roll and pitch oscillate within the gait amplitudes and really do move.
  double max_tilt = 0.0;
  for (double t = 101.0; t < 106.0; t += 0.01) {
    const Eigen::Vector3d up = traj.pose(t).linear().col(2);
    max_tilt =
        std::max(max_tilt, std::acos(std::clamp(up.z(), -1.0, 1.0)) * 180.0 / std::numbers::pi);
  }
  EXPECT_GT(max_tilt, 2.0);
  EXPECT_LT(max_tilt, 4.0);
  // Past the end the robot stands still at the last waypoint.
  const Eigen::Isometry3d end = traj.pose(1000.0);
  EXPECT_NEAR((end.translation() - Eigen::Vector3d(10, 10, gait.lidar_height_m)).norm(), 0.0, 1e-6);
}

TEST(LeggedTrajectory, RejectsAPathWithoutTwoDistinctPoints) {
  EXPECT_THROW(LeggedTrajectory({{1, 1, 0}, {1, 1, 0}}, GaitOptions{}), std::invalid_argument);
}

}  // namespace
}  // namespace sightline::sim
