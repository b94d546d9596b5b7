// End to end without hardware: proposals of a synthetic scene go through the planner, the
// waypoints drive the simulated head over a real pty with the libserial driver, and each
// capture is marked at the pose the head REPORTS. Every object is looked at exactly once and
// the head reaches every waypoint within tolerance. A process-level test on the monotonic clock
// (the driver's timeouts are real ones; nothing here waits for a fixed time).
#include <gtest/gtest.h>
#include <unistd.h>

#include <limits>
#include <vector>

#include "ptz/test_heads.hpp"
#include "sightline/drivers/head_driver.hpp"
#include "sightline/drivers/serial_port.hpp"
#include "sightline/drivers/system_clock.hpp"
#include "sightline/planner/waypoint_planner.hpp"
#include "sightline/sim_devices/pty_head.hpp"

namespace sightline {
namespace {

struct Sphere {
  Eigen::Vector3d center;
  double radius_m;
};

// The LiDAR's depth along a direction from the head: the nearest sphere, else a 25 m wall.
struct SphereWorld {
  std::vector<Sphere> objects;
  Eigen::Vector3d eye = Eigen::Vector3d::Zero();
  double operator()(const Eigen::Vector3d& d) const {
    double best = 25.0;
    for (const Sphere& s : objects) {
      const Eigen::Vector3d oc = eye - s.center;
      const double b = oc.dot(d);
      const double disc = b * b - (oc.squaredNorm() - s.radius_m * s.radius_m);
      if (disc < 0) continue;
      const double t = -b - std::sqrt(disc);
      if (t > 0) best = std::min(best, t);
    }
    return best;
  }
};

TEST(PlannerWithSimulatedHead, EveryObjectSeenOnceAtAConfirmedPose) {
  ptz::HeadModel model = test::fast_visca_head();
  model.T_lidar_ptz = Eigen::Isometry3d(Eigen::Translation3d(0.1, 0.0, 0.3));
  const std::vector<Sphere> objects = {{{7, 1, 0}, 0.4},
                                       {{4, 6, 0.5}, 0.3},
                                       {{-3, 8, 0}, 0.5},
                                       {{6, -6, -0.3}, 0.35},
                                       {{10, -1, 1}, 0.4}};
  SphereWorld world{objects, model.T_lidar_ptz.translation()};

  char dir[] = "/tmp/sightline-plan-XXXXXX";
  ASSERT_NE(mkdtemp(dir), nullptr);
  const std::string link_path = std::string(dir) + "/ttyPTZ";
  drivers::MonotonicClock clock;
  sim_devices::PtySimulator sim(model, link_path, clock, 0.002);
  std::string error;
  ASSERT_TRUE(sim.start(error)) << error;
  drivers::SerialSettings serial;
  serial.device = link_path;
  serial.baud = 38400;
  drivers::SerialLink link(serial, clock);
  drivers::HeadDriverTiming timing;
  timing.reply_timeout = std::chrono::milliseconds(150);
  drivers::HeadDriver driver(model, link, clock, timing);
  ASSERT_TRUE(driver.connect()) << driver.link_error();

  planner::PlannerConfig config;
  config.map.voxel_size_m = 0.2;
  config.map.capacity = 1 << 17;
  config.frustum_rays_h = 48;
  config.frustum_rays_v = 32;
  config.image_fraction = 0.5;  // narrow views: no view covers a neighbour, each gets its own
  planner::WaypointPlanner planner(model, config);
  std::vector<int> visits(objects.size(), 0);
  for (int frame = 0; frame < 12; ++frame) {
    const double t = frame * 0.5;
    for (const Sphere& s : objects) {
      planner.plan({s.center, s.center, Eigen::Vector3d::Constant(2 * s.radius_m), t});
    }
    planner::Waypoint w;
    if (!planner.next(t, w)) continue;
    const drivers::MoveResult r = driver.move_to(w.pose);
    ASSERT_EQ(r.status, drivers::MoveStatus::kArrived) << drivers::move_status_name(r.status);
    EXPECT_NEAR(r.achieved.pan_deg, w.pose.pan_deg, model.pan_tolerance_deg);
    EXPECT_NEAR(r.achieved.tilt_deg, w.pose.tilt_deg, model.tilt_tolerance_deg);
    EXPECT_NEAR(r.achieved.zoom, w.pose.zoom, model.zoom_tolerance);
    for (std::size_t i = 0; i < objects.size(); ++i) {
      if ((w.center_world - objects[i].center).norm() < 1e-9) ++visits[i];
    }
    planner.mark_observed(Eigen::Isometry3d::Identity(), r.achieved, world, t);
  }
  for (std::size_t i = 0; i < objects.size(); ++i) EXPECT_EQ(visits[i], 1) << "object " << i;
  EXPECT_EQ(driver.counters().arrived, objects.size());
  sim.stop();
  rmdir(dir);
}

}  // namespace
}  // namespace sightline
