#include "sightline/ptz/head_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sightline/ptz/waypoint_math.hpp"

namespace sightline::ptz {
namespace {

// EVI-D70-like head: 0.075 deg/unit, three table points (hand-made, monotonic).
HeadModel test_head() {
  HeadModel m;
  m.zoom_table[0] = {0.0, 48.0};
  m.zoom_table[1] = {0x2000, 12.0};
  m.zoom_table[2] = {0x4000, 2.7};
  m.zoom_table_size = 3;
  m.zoom_min = 0;
  m.zoom_max = 0x4000;
  return m;
}

TEST(HeadModel, TestHeadIsValidAndBrokenTablesAreNamed) {
  HeadModel m = test_head();
  EXPECT_EQ(head_model_problem(m), nullptr);
  m.zoom_table[1].hfov_deg = 50.0;
  ASSERT_NE(head_model_problem(m), nullptr);
  EXPECT_STREQ(head_model_problem(m),
               "zoom_fov table field of view must decrease as zoom increases");
}

TEST(HeadModel, FovInterpolatesAndInverts) {
  const HeadModel m = test_head();
  EXPECT_DOUBLE_EQ(hfov_deg_at_zoom(m, 0), 48.0);
  EXPECT_DOUBLE_EQ(hfov_deg_at_zoom(m, 0x1000), 30.0);  // halfway between 48 and 12
  EXPECT_DOUBLE_EQ(hfov_deg_at_zoom(m, 0x3000), 7.35);
  EXPECT_DOUBLE_EQ(hfov_deg_at_zoom(m, -5), 48.0);  // clamped at the ends
  EXPECT_DOUBLE_EQ(hfov_deg_at_zoom(m, 0x9000), 2.7);
  EXPECT_DOUBLE_EQ(zoom_for_hfov_deg(m, 30.0), 0x1000);
  EXPECT_DOUBLE_EQ(zoom_for_hfov_deg(m, 100.0), 0);
  EXPECT_DOUBLE_EQ(zoom_for_hfov_deg(m, 1.0), 0x4000);
  for (double z = 0; z <= 0x4000; z += 97) {
    EXPECT_NEAR(zoom_for_hfov_deg(m, hfov_deg_at_zoom(m, z)), z, 1e-6);
  }
  // 16:9 with 48 deg horizontal: 2 atan(tan 24 / (16/9)) = 2 atan(0.25044) = 28.12 deg.
  EXPECT_NEAR(vfov_deg_for_hfov(48.0, 16.0 / 9.0), 28.12, 0.01);
}

TEST(HeadModel, UnitsFollowTheSonySignConvention) {
  const HeadModel m = test_head();
  // EVI-D70: 0x0085 = 10 deg right; our pan_deg is positive left.
  EXPECT_EQ(pan_deg_to_units(m, -10.0), 0x0085);
  EXPECT_EQ(tilt_deg_to_units(m, 30.0), 0x0190);
  EXPECT_EQ(pan_deg_to_units(m, 170.0), -2267);  // 0xF725, the left end
  EXPECT_NEAR(pan_units_to_deg(m, -2267), 170.0, 0.075);
  EXPECT_DOUBLE_EQ(pan_speed_deg_s(m, 1), 2.0);
  EXPECT_DOUBLE_EQ(pan_speed_deg_s(m, 0x18), 300.0);
}

TEST(WaypointMath, PanTiltFromTheCentreInThePtzFrame) {
  HeadModel m = test_head();
  // Head 0.5 m above the LiDAR and yawed 90 deg left: a point 10 m left of the LiDAR at the
  // head's height lies straight ahead of the head.
  m.T_lidar_ptz =
      Eigen::Translation3d(0, 0, 0.5) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());
  AimResult r;
  ASSERT_EQ(aim_at(m, {{0, 10, 0.5}, 1.0, 0.5}, r), AimError::kNone);
  EXPECT_NEAR(r.pose.pan_deg, 0.0, 1e-9);
  EXPECT_NEAR(r.pose.tilt_deg, 0.0, 1e-9);
  EXPECT_NEAR(r.range_m, 10.0, 1e-9);
  // Ahead of the LiDAR is to the head's right, and 10 m up at 10 m is 45 deg up.
  ASSERT_EQ(aim_at(m, {{10, 0, 10.5}, 1.0, 0.5}, r), AimError::kNone);
  EXPECT_NEAR(r.pose.pan_deg, -90.0, 1e-9);
  EXPECT_NEAR(r.pose.tilt_deg, 45.0, 1e-9);
  // Behind the head beyond the 170 deg pan limit; below the -30 deg tilt limit.
  EXPECT_EQ(aim_at(m, {{0, -10, 0.5}, 1.0, 0.5}, r), AimError::kPanOutOfRange);
  EXPECT_EQ(aim_at(m, {{0, 10, -20}, 1.0, 0.5}, r), AimError::kTiltOutOfRange);
  EXPECT_EQ(aim_at(m, {{0, 0, 0.5}, 1.0, 0.5}, r), AimError::kTooClose);
}

TEST(WaypointMath, ZoomMakesTheObjectSpanTheWantedFraction) {
  const HeadModel m = test_head();
  AimResult r;
  // A 1 m object at 20 m spans 2 atan(0.5/20) = 2.8642 deg; half the image: hfov 5.728 deg.
  ASSERT_EQ(aim_at(m, {{20, 0, 0}, 1.0, 0.5}, r), AimError::kNone);
  EXPECT_NEAR(r.hfov_deg, 5.7284, 1e-3);
  EXPECT_GT(r.pose.zoom, 0x2000);
  EXPECT_LT(r.pose.zoom, 0x4000);
  // Far and small: clamped to full tele. Near and big: clamped to full wide.
  ASSERT_EQ(aim_at(m, {{200, 0, 0}, 0.2, 0.5}, r), AimError::kNone);
  EXPECT_DOUBLE_EQ(r.pose.zoom, 0x4000);
  EXPECT_DOUBLE_EQ(r.hfov_deg, 2.7);
  ASSERT_EQ(aim_at(m, {{2, 0, 0}, 3.0, 0.5}, r), AimError::kNone);
  EXPECT_DOUBLE_EQ(r.pose.zoom, 0);
}

}  // namespace
}  // namespace sightline::ptz
