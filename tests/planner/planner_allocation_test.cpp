// The planner runs in the PTZ thread next to the real-time loop: after construction, plan,
// next and mark_observed must not touch the heap. Counted by replacing operator new.
#include <gtest/gtest.h>

#include "ptz/test_heads.hpp"
#include "sightline/planner/waypoint_planner.hpp"
#include "support/allocation_counter.hpp"

namespace sightline::planner {
namespace {

TEST(PlannerAllocation, PlanNextAndMarkDoNotAllocate) {
  PlannerConfig config;
  config.map.capacity = 256;           // small, so eviction passes run inside the measured part too
  config.observed_fov_fraction = 1.0;  // ... marking the whole frame
  config.queue.capacity = 8;
  config.image_fraction = 0.5;  // zoomed in far enough that marks reach the 12 m wall
  WaypointPlanner planner(test::fast_visca_head(), config);
  const auto wall = [](const Eigen::Vector3d&) { return 12.0; };
  const std::size_t before = test::allocation_count();
  for (int frame = 0; frame < 30; ++frame) {
    for (int i = 0; i < 12; ++i) {
      const double a = i * 0.5;
      const Eigen::Vector3d c(8.0 * std::cos(a), 8.0 * std::sin(a), 0.2 * i);
      planner.plan({c, c, Eigen::Vector3d(0.6, 0.6, 0.6), frame * 0.1});
    }
    Waypoint w;
    if (planner.next(frame * 0.1, w)) {
      planner.mark_observed(Eigen::Isometry3d::Identity(), w.pose, wall, frame * 0.1);
    }
  }
  EXPECT_EQ(test::allocation_count() - before, 0U);
  EXPECT_GT(planner.map().counters().eviction_passes, 0U);
  EXPECT_GT(planner.counters().planned, 0U);
}

}  // namespace
}  // namespace sightline::planner
