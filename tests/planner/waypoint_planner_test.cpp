// The planner on a small synthetic world: boxes in front of a wall, a camera that captures at
// the pose the head reports, and a depth callback that ray-casts the same boxes (as the LiDAR
// range image would). Checks that what was seen is never revisited and what was hidden is.
#include "sightline/planner/waypoint_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "ptz/test_heads.hpp"

namespace sightline::planner {
namespace {

struct Box {
  Eigen::Vector3d center;
  Eigen::Vector3d extent;
};

// Slab-method ray/box intersection; infinity if the ray misses.
double hit(const Box& b, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double t0 = 0.0;
  double t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    const double lo = b.center[a] - b.extent[a] / 2;
    const double hi = b.center[a] + b.extent[a] / 2;
    if (std::abs(d[a]) < 1e-12) {
      if (o[a] < lo || o[a] > hi) return std::numeric_limits<double>::infinity();
      continue;
    }
    double ta = (lo - o[a]) / d[a];
    double tb = (hi - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return std::numeric_limits<double>::infinity();
  }
  return t0;
}

struct World {
  std::vector<Box> boxes;
  Eigen::Vector3d camera_origin = Eigen::Vector3d::Zero();
  double operator()(const Eigen::Vector3d& dir) const {
    double best = 30.0;  // a wall at 30 m all around
    for (const Box& b : boxes) best = std::min(best, hit(b, camera_origin, dir));
    return best;
  }
};

PlannerConfig test_config() {
  PlannerConfig c;
  c.map.voxel_size_m = 0.2;
  c.map.capacity = 1 << 18;
  c.image_fraction = 0.5;
  c.min_unobserved_voxels = 4;
  c.frustum_rays_h = 48;
  c.frustum_rays_v = 32;
  c.resolved_range_wide_m = 1000.0;  // these tests are about the view's geometry, not resolution
  c.observed_fov_fraction = 1.0;     // ... of the whole frame
  return c;
}

ProposalView proposal_of(const Box& b, double t_s) {
  return {b.center, b.center, b.extent, t_s};  // LiDAR frame = world frame in these tests
}

TEST(WaypointPlanner, AimsAndQueuesAUniqueProposal) {
  WaypointPlanner planner(test::fast_visca_head(), test_config());
  const PlanResult r = planner.plan(proposal_of({{10, 10, 0}, {1, 1, 1}}, 0.0));
  ASSERT_EQ(r.skip, SkipReason::kNone) << skip_reason_name(r.skip);
  EXPECT_TRUE(r.unique());
  EXPECT_NEAR(r.waypoint.pose.pan_deg, 45.0, 1e-9);  // left is positive
  EXPECT_NEAR(r.waypoint.pose.tilt_deg, 0.0, 1e-9);
  EXPECT_GT(r.waypoint.pose.zoom, 0.0);
  EXPECT_EQ(r.coverage.unobserved, r.coverage.voxels);
  EXPECT_EQ(planner.queue().size(), 1U);
  // Behind the head beyond its 170 deg pan: out of reach.
  EXPECT_EQ(planner.plan(proposal_of({{-10, -0.5, 0}, {1, 1, 1}}, 0.0)).skip,
            SkipReason::kPanOutOfRange);
}

TEST(WaypointPlanner, CapturedObjectIsSkippedHiddenOneIsNot) {
  const Box front{{8, 0, 0}, {1.0, 1.0, 1.0}};
  const Box hidden{{14, 0, 0}, {1.0, 1.0, 1.0}};  // straight behind `front`
  const Box aside{{0, 8, 0}, {1.0, 1.0, 1.0}};    // 90 deg left, outside the view
  World world{{front, hidden, aside}};
  PlannerConfig config = test_config();
  config.image_fraction = 0.15;  // a wide view that also spans the hidden box's direction
  WaypointPlanner planner(test::fast_visca_head(), config);
  const PlanResult first = planner.plan(proposal_of(front, 0.0));
  ASSERT_TRUE(first.unique());
  Waypoint w;
  ASSERT_TRUE(planner.next(0.1, w));
  planner.mark_observed(Eigen::Isometry3d::Identity(), w.pose, world, 0.2);
  EXPECT_GT(planner.map().size(), 100U);
  const PlanResult again = planner.plan(proposal_of(front, 0.3));
  EXPECT_EQ(again.skip, SkipReason::kAlreadyObserved);
  EXPECT_LT(again.coverage.unobserved, config.min_unobserved_voxels);
  // The view ends at the front box's surface: the box behind it stays unobserved.
  const PlanResult behind = planner.plan(proposal_of(hidden, 0.3));
  EXPECT_TRUE(behind.unique()) << skip_reason_name(behind.skip);
  EXPECT_EQ(planner.plan(proposal_of(aside, 0.3)).skip, SkipReason::kNone);
  EXPECT_EQ(planner.counters().already_observed, 1U);
}

TEST(WaypointPlanner, AWideViewDoesNotMarkWhatItCannotResolve) {
  const Box front{{8, 0, 0}, {1.0, 1.0, 1.0}};
  World world{{front}};
  PlannerConfig config = test_config();
  config.image_fraction = 0.15;  // wide: magnification about 1
  config.resolved_range_wide_m = 3.5;
  WaypointPlanner planner(test::fast_visca_head(), config);
  ASSERT_TRUE(planner.plan(proposal_of(front, 0.0)).unique());
  Waypoint w;
  ASSERT_TRUE(planner.next(0.1, w));
  const double hfov = ptz::hfov_deg_at_zoom(planner.head(), w.pose.zoom);
  const double resolved =
      3.5 * ptz::hfov_deg_at_zoom(planner.head(), planner.head().zoom_min) / hfov;
  ASSERT_LT(resolved, 7.0);  // the box's face, 7.5 m away, is beyond it
  planner.mark_observed(Eigen::Isometry3d::Identity(), w.pose, world, 0.2);
  EXPECT_EQ(planner.map().size(), 0U);
  EXPECT_TRUE(planner.plan(proposal_of(front, 0.3)).unique());
}

TEST(WaypointPlanner, AViewZoomedForALargeObjectDoesNotResolveASmallOneBehindIt) {
  // The view for a 1 m box at 8 m (magnification ~3.4) also holds a 0.2 m box at 10 m: a
  // widest-zoom view from ~2.9 m, enough for the 1 m box, not for one 0.2 m across (1.4 m).
  const Box large{{8, 0, 0}, {1.0, 1.0, 1.0}};
  const Box small{{10, 0.9, 0}, {0.2, 0.2, 0.2}};
  World world{{large, small}};
  PlannerConfig config = test_config();
  config.resolved_range_wide_m = 3.5;
  config.resolved_object_size_m = 0.5;
  WaypointPlanner planner(test::fast_visca_head(), config);
  ASSERT_TRUE(planner.plan(proposal_of(large, 0.0)).unique());
  Waypoint w;
  ASSERT_TRUE(planner.next(0.1, w));
  const double magnification = 48.0 / ptz::hfov_deg_at_zoom(planner.head(), w.pose.zoom);
  ASSERT_GT(magnification, 2.5);
  ASSERT_LT(magnification, 4.5);
  planner.mark_observed(Eigen::Isometry3d::Identity(), w.pose, world, 0.2);
  // The small box's face was in the view and within its range...
  EXPECT_TRUE(planner.map().observed(planner.map().key_of({9.85, 0.9, 0.0})));
  // ...but not resolved: it still gets its own look; the large one does not.
  EXPECT_EQ(planner.plan(proposal_of(large, 0.3)).skip, SkipReason::kAlreadyObserved);
  const PlanResult look = planner.plan(proposal_of(small, 0.3));
  ASSERT_TRUE(look.unique()) << skip_reason_name(look.skip);
  // Once the camera zoomed in on it, it is seen.
  ASSERT_TRUE(planner.next(0.4, w));
  ASSERT_NEAR(w.center_world.y(), 0.9, 1e-9);
  planner.mark_observed(Eigen::Isometry3d::Identity(), w.pose, world, 0.5);
  EXPECT_EQ(planner.plan(proposal_of(small, 0.6)).skip, SkipReason::kAlreadyObserved);
}

TEST(WaypointPlanner, AnObjectNearTheEdgeOfAViewAimedAtAnotherGetsItsOwnLook) {
  // A wide view for a 1 m box at 8 m (image_fraction 0.15: about 48 deg across) also holds a
  // box 15.5-20.6 deg to the side, near its edge, and one 5-10 deg to the other side.
  const Box target{{8, 0, 0}, {1.0, 1.0, 1.0}};
  const Box near_edge{{8, 2.6, 0}, {0.6, 0.6, 0.6}};
  const Box near_centre{{8, -1.0, 0}, {0.6, 0.6, 0.6}};
  World world{{target, near_edge, near_centre}};
  for (const double fraction : {1.0, 0.5}) {
    PlannerConfig config = test_config();
    config.image_fraction = 0.15;
    config.observed_fov_fraction = fraction;
    WaypointPlanner planner(test::fast_visca_head(), config);
    ASSERT_TRUE(planner.plan(proposal_of(target, 0.0)).unique());
    Waypoint w;
    ASSERT_TRUE(planner.next(0.1, w));
    const double hfov = ptz::hfov_deg_at_zoom(planner.head(), w.pose.zoom);
    constexpr double kDeg = 3.14159265358979323846 / 180.0;
    const double central_half_deg = std::atan(0.5 * std::tan(hfov / 2.0 * kDeg)) / kDeg;
    ASSERT_GT(hfov / 2.0, 21.0);        // the edge box lies inside the frame
    ASSERT_LT(central_half_deg, 15.0);  // ... but outside its central half
    ASSERT_GT(central_half_deg, 10.0);  // the other box inside it
    planner.mark_observed(Eigen::Isometry3d::Identity(), w.pose, world, 0.2);
    EXPECT_EQ(planner.plan(proposal_of(near_centre, 0.3)).skip, SkipReason::kAlreadyObserved)
        << "fraction " << fraction;
    const PlanResult edge = planner.plan(proposal_of(near_edge, 0.3));
    if (fraction == 1.0) {
      EXPECT_EQ(edge.skip, SkipReason::kAlreadyObserved);
    } else {
      EXPECT_TRUE(edge.unique()) << skip_reason_name(edge.skip);
    }
  }
}

TEST(WaypointPlanner, NoObservedObjectIsRevisitedOverManyFrames) {
  // Six objects around the robot re-proposed every frame (as clustering does) for 20 frames.
  const std::vector<Box> boxes = {
      {{9, 0, 0}, {0.8, 0.8, 1.2}},     {{6, 6, 0}, {1.0, 0.6, 0.5}},
      {{0, 10, 1}, {0.5, 0.5, 1.8}},    {{-7, 5, 0}, {1.2, 1.2, 0.6}},
      {{5, -8, -0.5}, {0.6, 0.6, 0.6}}, {{12, -3, 0.5}, {0.9, 0.4, 1.0}}};
  World world{boxes};
  WaypointPlanner planner(test::fast_visca_head(), test_config());
  std::vector<int> visits(boxes.size(), 0);
  for (int frame = 0; frame < 20; ++frame) {
    const double t = frame * 0.5;
    for (const Box& b : boxes) planner.plan(proposal_of(b, t));
    Waypoint w;
    if (!planner.next(t, w)) continue;
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      if ((w.center_world - boxes[i].center).norm() < 1e-9) ++visits[i];
    }
    planner.mark_observed(Eigen::Isometry3d::Identity(), w.pose, world, t);
  }
  for (std::size_t i = 0; i < boxes.size(); ++i) EXPECT_EQ(visits[i], 1) << "object " << i;
  EXPECT_GT(planner.counters().already_observed, 50U);
}

TEST(WaypointPlanner, ReaimsFromTheWorldCentreWithTheCurrentPose) {
  WaypointPlanner planner(test::fast_visca_head(), test_config());
  const Box b{{10, 0, 0}, {1, 1, 1}};
  ASSERT_TRUE(planner.plan(proposal_of(b, 0.0)).unique());
  // The robot turned 90 deg left before the head's turn came: the object is now on its right.
  const Eigen::Isometry3d turned(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  Waypoint w;
  ASSERT_TRUE(planner.next(0.5, turned, w));
  EXPECT_NEAR(w.pose.pan_deg, -90.0, 1e-9);
  EXPECT_NEAR(w.center_lidar.y(), -10.0, 1e-9);
  // Turned 180 deg: behind the head, beyond its 170 deg pan; skipped and counted.
  ASSERT_TRUE(planner.plan(proposal_of(b, 1.0)).unique());
  const Eigen::Isometry3d behind(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()));
  EXPECT_FALSE(planner.next(1.5, behind, w));
  EXPECT_EQ(planner.counters().out_of_reach_at_pop, 1U);
}

}  // namespace
}  // namespace sightline::planner
