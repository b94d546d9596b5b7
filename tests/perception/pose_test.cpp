// TUM parsing and the pose buffer: exact values, every error case, interpolation.
#include <gtest/gtest.h>

#include <cmath>

#include "sightline/perception/pose_buffer.hpp"
#include "sightline/perception/tum_parser.hpp"

namespace sightline::perception {
namespace {

TEST(TumParser, ParsesAPoseWithTrailingComment) {
  const TumLineResult r = parse_tum_line(
      "1702.5 1 -2 3.25 0 0 0.7071067811865476 "
      "0.7071067811865476  # yaw 90");
  ASSERT_EQ(r.status, TumLineStatus::kPose);
  EXPECT_DOUBLE_EQ(r.pose.time_s, 1702.5);
  EXPECT_DOUBLE_EQ(r.pose.position.y(), -2.0);
  EXPECT_DOUBLE_EQ(r.pose.position.z(), 3.25);
  const Eigen::Vector3d x = r.pose.rotation * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(x.y(), 1.0, 1e-12);  // qz = sin(45 deg): x turns into y
}

TEST(TumParser, BlankAndCommentLinesAreEmpty) {
  EXPECT_EQ(parse_tum_line("").status, TumLineStatus::kEmpty);
  EXPECT_EQ(parse_tum_line("   \t\r").status, TumLineStatus::kEmpty);
  EXPECT_EQ(parse_tum_line("# timestamp tx ty tz qx qy qz qw").status, TumLineStatus::kEmpty);
}

TEST(TumParser, RejectsMalformedLines) {
  EXPECT_EQ(parse_tum_line("1 2 3 4 0 0 0").status, TumLineStatus::kMalformed);
  EXPECT_EQ(parse_tum_line("1 2 3 4 0 0 0 1 9").status, TumLineStatus::kMalformed);
  EXPECT_EQ(parse_tum_line("1 2 3 x 0 0 0 1").status, TumLineStatus::kMalformed);
  EXPECT_EQ(parse_tum_line("1 2 3 4,0 0 0 1").status, TumLineStatus::kMalformed);
  EXPECT_EQ(parse_tum_line("nan 2 3 4 0 0 0 1").status, TumLineStatus::kNonFinite);
  const TumLineResult r = parse_tum_line("1 2 3 4 0 0 0 0.9");
  EXPECT_EQ(r.status, TumLineStatus::kNonUnitQuaternion);
  EXPECT_NE(std::string(r.problem).find("unit"), std::string::npos);
}

TimedPose pose(double t, double x, double yaw_rad) {
  TimedPose p;
  p.time_s = t;
  p.position = Eigen::Vector3d(x, 0, 0);
  p.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
  return p;
}

TEST(PoseBuffer, InterpolatesPositionLinearlyAndRotationBySlerp) {
  PoseBuffer buffer(PoseBufferOptions{16, 0.5, 1e-3});
  ASSERT_EQ(buffer.push(pose(10.0, 0.0, 0.0)), PosePushStatus::kOk);
  ASSERT_EQ(buffer.push(pose(10.2, 2.0, 1.0)), PosePushStatus::kOk);
  TimedPose out;
  ASSERT_EQ(buffer.query(10.05, out), PoseQueryStatus::kOk);
  EXPECT_NEAR(out.position.x(), 0.5, 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(out.rotation).angle(), 0.25, 1e-9);
  ASSERT_EQ(buffer.query(10.2, out), PoseQueryStatus::kOk);  // the end point is inside
  EXPECT_NEAR(out.position.x(), 2.0, 1e-12);
}

TEST(PoseBuffer, OutsideTheSpanOrAcrossAGapIsAnError) {
  PoseBuffer buffer(PoseBufferOptions{16, 0.5, 1e-3});
  TimedPose out;
  EXPECT_EQ(buffer.query(1.0, out), PoseQueryStatus::kEmpty);
  buffer.push(pose(1.0, 0, 0));
  buffer.push(pose(1.1, 0, 0));
  buffer.push(pose(2.0, 0, 0));  // 0.9 s gap
  EXPECT_EQ(buffer.query(0.99, out), PoseQueryStatus::kBeforeSpan);
  EXPECT_EQ(buffer.query(2.01, out), PoseQueryStatus::kAfterSpan);
  EXPECT_EQ(buffer.query(1.5, out), PoseQueryStatus::kGap);
  EXPECT_EQ(buffer.query(1.05, out), PoseQueryStatus::kOk);
}

TEST(PoseBuffer, RejectsNonIncreasingTimesAndDropsTheOldestWhenFull) {
  PoseBuffer buffer(PoseBufferOptions{4, 1.0, 1e-3});
  for (int i = 0; i < 6; ++i) ASSERT_EQ(buffer.push(pose(i, i, 0)), PosePushStatus::kOk);
  EXPECT_EQ(buffer.push(pose(5.0, 0, 0)), PosePushStatus::kNotIncreasing);
  EXPECT_EQ(buffer.size(), 4U);
  EXPECT_DOUBLE_EQ(buffer.first_time_s(), 2.0);
  EXPECT_DOUBLE_EQ(buffer.last_time_s(), 5.0);
  TimedPose out;
  EXPECT_EQ(buffer.query(1.5, out), PoseQueryStatus::kBeforeSpan);
  ASSERT_EQ(buffer.query(4.25, out), PoseQueryStatus::kOk);
  EXPECT_NEAR(out.position.x(), 4.25, 1e-12);
  TimedPose bad = pose(9, 0, 0);
  bad.rotation.coeffs() *= 1.1;
  EXPECT_EQ(buffer.push(bad), PosePushStatus::kNonUnitQuaternion);
}

}  // namespace
}  // namespace sightline::perception
