// The detector stage's geometry and reports, against hand-computed cases: a pixel's world ray
// and back, a detection's world position from the LiDAR range, merging of reports of the same
// class within a metre, and the capture that lets the head stage mark the view observed.
#include "sightline/mission/detection_step.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "sightline/perception/projection.hpp"
#include "sightline/planner/waypoint_planner.hpp"

namespace sightline::mission {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

class ScriptedDetector final : public detection::Detector {
 public:
  std::span<const std::string> class_names() const override { return names_; }
  void detect(const image::BgrImage&, std::vector<detection::Detection>& out) override {
    out = next;
  }
  std::vector<detection::Detection> next;

 private:
  std::vector<std::string> names_ = {"backpack", "survivor", "drill", "fire_extinguisher",
                                     "helmet",   "rope",     "vent"};
};

class Sink final : public RecordSink {
 public:
  void scan(const ScanRecord&) override {}
  void cluster(const ClusterRecord&) override {}
  void frame(const FrameRecord&) override {}
  void proposal(const ProposalRecord&) override {}
  void head_move(const HeadMoveRecord&) override {}
  void detection(const DetectionRecord& r) override { detections.push_back(r); }
  std::vector<DetectionRecord> detections;
};

class Captures final : public CaptureListener {
 public:
  void on_capture(const CaptureReport& c) override { reports.push_back(c); }
  std::vector<CaptureReport> reports;
};

ptz::HeadModel head_at_lidar_origin() {
  ptz::HeadModel m;
  m.T_lidar_ptz = Eigen::Isometry3d::Identity();
  return m;
}

drivers::CapturedFrame frame_of(int w, int h) {
  drivers::CapturedFrame f;
  f.image.reshape(w, h);
  return f;
}

detection::Detection box_at(int cls, float cx, float cy, float half, float confidence) {
  return {cls, confidence, {cx - half, cy - half, cx + half, cy + half}};
}

// A range image of the LiDAR frame at the origin: `range_of(direction)` for each pixel centre's
// unit direction (0 where it returns 0).
template <class RangeOf>
perception::RangeImage panorama_of(RangeOf range_of) {
  const perception::ProjectionOptions o;
  perception::RangeImage image(o);
  const perception::Projector grid(o);
  for (int row = 0; row < o.rows; ++row) {
    for (int col = 0; col < o.cols; ++col) {
      const double el = grid.elevation_of_row_rad(row);
      const double az = grid.azimuth_of_col_rad(col);  // clockwise from x
      const Eigen::Vector3d dir(std::cos(el) * std::cos(az), -std::cos(el) * std::sin(az),
                                std::sin(el));
      image.range[static_cast<std::size_t>(row) * o.cols + col] = static_cast<float>(range_of(dir));
    }
  }
  return image;
}

// A wall across x = 10 m in front of the LiDAR.
double wall_at_10(const Eigen::Vector3d& dir) {
  return dir.x() > 0.1 ? 10.0 / dir.x() : 0.0;
}

TEST(DepthPanorama, ARayFromAnEyeAwayFromTheLidarMeetsTheWallWhereItIs) {
  DepthPanorama depth{perception::ProjectionOptions{}};
  depth.assign(panorama_of(wall_at_10), perception::TimedPose{}, 0);
  // The robot walked on: the eye is 1.5 m left of where the LiDAR was, looking 20 deg left.
  const Eigen::Vector3d eye(0.0, 1.5, 0.0);
  const Eigen::Vector3d dir(std::cos(20 * kDeg), std::sin(20 * kDeg), 0.0);
  const double expected = 10.0 / std::cos(20 * kDeg);
  // Within a pixel's size (0.2 deg at 10 m: 3.5 cm) of the wall.
  EXPECT_NEAR(depth.hit_along(eye, dir, 40.0), expected, 0.05);
  // The LiDAR's own range along that direction puts the point 0.4 m short of the wall.
  EXPECT_GT(std::abs(depth.depth_along(eye, dir) - expected), 0.3);
  EXPECT_TRUE(std::isinf(depth.hit_along(eye, dir, 8.0))) << "beyond the range asked for";
  EXPECT_TRUE(std::isinf(depth.hit_along(eye, -dir, 40.0))) << "nothing behind";
}

TEST(DetectionGeometry, APixelsRayAndTheProjectionOfAPointOnItAgree) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(30 * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(1, 2, 0.5);
  // The image centre looks along the optical axis (camera x).
  const Eigen::Vector3d axis = pixel_ray_world(T, 60.0, 640, 480, 320, 240);
  EXPECT_NEAR((axis - T.linear() * Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-12);
  // The right image edge is half the horizontal field of view to the right (-y).
  const Eigen::Vector3d edge =
      T.linear().transpose() * pixel_ray_world(T, 60.0, 640, 480, 640, 240);
  EXPECT_NEAR(std::atan2(-edge.y(), edge.x()) / kDeg, 30.0, 1e-9);
  double u = 0, v = 0;
  const Eigen::Vector3d p = T.translation() + 7.0 * pixel_ray_world(T, 60.0, 640, 480, 100, 400);
  ASSERT_TRUE(project_to_pixel(T, 60.0, 640, 480, p, u, v));
  EXPECT_NEAR(u, 100.0, 1e-9);
  EXPECT_NEAR(v, 400.0, 1e-9);
  EXPECT_FALSE(project_to_pixel(T, 60.0, 640, 480, T.translation() - 3.0 * axis, u, v));
}

class DetectionStepTest : public ::testing::Test {
 protected:
  DetectionStepTest()
      : step_(DetectionStepOptions{}, &detector_, head_at_lidar_origin(), nullptr, clock_),
        depth_(perception::ProjectionOptions{}) {}

  // The robot at the origin, head straight ahead (pan 0, tilt 0), 60 deg view, the view's
  // object 8 m ahead on the axis.
  SettledView view() const {
    SettledView v;
    v.waypoint = 1;
    v.proposal = 11;
    v.t = 5.0;
    v.hfov_deg = 60.0;
    v.target_world = {8.0, 0.0, 0.0};
    v.range_m = 8.0;
    return v;
  }

  time::VirtualClock clock_;
  ScriptedDetector detector_;
  DetectionStep step_;
  DepthPanorama depth_;
  Sink sink_;
  Captures captures_;
};

TEST_F(DetectionStepTest, TheViewsObjectInsideTheBoxGivesTheRangeAndAWorldPositionOnTheBearing) {
  detector_.next = {box_at(4, 320, 240, 20, 0.9F)};  // a helmet at the image centre
  const drivers::CapturedFrame frame = frame_of(640, 480);
  step_.process_view(view(), &frame, depth_, sink_, captures_);
  ASSERT_EQ(sink_.detections.size(), 1U);
  const DetectionRecord& d = sink_.detections[0];
  EXPECT_EQ(d.cls.view(), "helmet");
  EXPECT_EQ(d.camera.view(), "ptz");
  EXPECT_TRUE(d.has_proposal);
  EXPECT_EQ(d.proposal_id, 11U);
  EXPECT_NEAR(d.range_m, 8.0, 1e-9);
  EXPECT_NEAR(d.world[0], 8.0, 1e-9);
  EXPECT_NEAR(d.world[1], 0.0, 1e-9);
  EXPECT_TRUE(d.first);
  ASSERT_EQ(captures_.reports.size(), 1U) << "the head stage may mark the view";
  EXPECT_EQ(captures_.reports[0].waypoint, 1U);
}

TEST_F(DetectionStepTest, ABoxAwayFromTheViewsObjectTakesItsRangeFromTheLiDARAlongItsBearing) {
  // The LiDAR frame at the origin saw a surface 5 m away in every direction.
  perception::RangeImage image(perception::ProjectionOptions{});
  std::fill(image.range.begin(), image.range.end(), 5.0F);
  depth_.assign(image, perception::TimedPose{}, 0);
  detector_.next = {box_at(0, 500, 240, 10, 0.7F)};  // a backpack right of centre
  const drivers::CapturedFrame frame = frame_of(640, 480);
  step_.process_view(view(), &frame, depth_, sink_, captures_);
  ASSERT_EQ(sink_.detections.size(), 1U);
  const DetectionRecord& d = sink_.detections[0];
  EXPECT_NEAR(d.range_m, 5.0, 1e-6);
  const double bearing = std::atan2(-d.world[1], d.world[0]) / kDeg;
  const double expected = std::atan((500.0 - 320.0) / (320.0 / std::tan(30 * kDeg))) / kDeg;
  EXPECT_NEAR(bearing, expected, 1e-6);
}

TEST_F(DetectionStepTest, ABoxWhoseCentreMissesAThinObjectTakesTheObjectsRange) {
  // A pole 6 m away, 0.8 deg wide and 1.5 deg left of the axis, in front of a wall 10 m away.
  depth_.assign(panorama_of([](const Eigen::Vector3d& dir) {
                  const double left_deg = std::atan2(dir.y(), dir.x()) / kDeg;
                  return std::abs(left_deg - 1.5) < 0.4 ? 6.0 / dir.x() : wall_at_10(dir);
                }),
                perception::TimedPose{}, 0);
  // The box is 6 deg wide about the axis: its centre ray passes right of the pole, the rays
  // through its left quarter (1.5 deg left) hit it.
  const double f = 320.0 / std::tan(30 * kDeg);
  const auto half = static_cast<float>(f * std::tan(3 * kDeg));
  detector_.next = {box_at(5, 320, 240, half, 0.8F)};
  CameraGeometry front;  // at the LiDAR origin, looking along x
  const drivers::CapturedFrame frame = frame_of(640, 480);
  step_.process_static("front", front, frame, perception::TimedPose{}, 6.0, depth_, sink_);
  ASSERT_EQ(sink_.detections.size(), 1U);
  EXPECT_NEAR(sink_.detections[0].range_m, 6.0 / std::cos(1.5 * kDeg), 0.05);
  EXPECT_NEAR(sink_.detections[0].world[0], 6.0, 0.05) << "on the box's central bearing";
  EXPECT_NEAR(sink_.detections[0].world[1], 0.0, 1e-6);
}

TEST_F(DetectionStepTest, DetectionsOfTheSameClassWithinAMetreRefineOneReport) {
  const drivers::CapturedFrame frame = frame_of(640, 480);
  detector_.next = {box_at(2, 320, 240, 20, 0.6F)};
  step_.process_view(view(), &frame, depth_, sink_, captures_);
  SettledView closer = view();
  closer.target_world = {8.5, 0.0, 0.0};  // the same drill seen again, 0.5 m off
  detector_.next = {box_at(2, 320, 240, 20, 0.9F)};
  step_.process_view(closer, &frame, depth_, sink_, captures_);
  SettledView other = view();
  other.target_world = {8.0, 3.0, 0.0};  // 3 m away: another drill, left of centre
  detector_.next = {box_at(2, 112, 240, 20, 0.8F)};
  step_.process_view(other, &frame, depth_, sink_, captures_);
  ASSERT_EQ(sink_.detections.size(), 3U);
  EXPECT_EQ(sink_.detections[0].report_id, sink_.detections[1].report_id);
  EXPECT_FALSE(sink_.detections[1].first);
  EXPECT_EQ(sink_.detections[1].detections, 2U);
  EXPECT_NEAR(sink_.detections[1].confidence, 0.9, 1e-6) << "the best confidence is kept";
  // Confidence-weighted: (8 * 0.6 + 8.5 * 0.9) / 1.5.
  EXPECT_NEAR(sink_.detections[1].world[0], (8.0 * 0.6 + 8.5 * 0.9) / 1.5, 1e-5);
  EXPECT_NE(sink_.detections[2].report_id, sink_.detections[0].report_id);
  EXPECT_EQ(step_.counters().reports.load(), 2U);
}

TEST_F(DetectionStepTest, OnePlaceIsOneReportNamedByItsMostConfidentDetection) {
  const drivers::CapturedFrame frame = frame_of(640, 480);
  detector_.next = {box_at(2, 320, 240, 20, 0.6F), box_at(4, 320, 240, 20, 0.5F)};
  step_.process_view(view(), &frame, depth_, sink_, captures_);
  ASSERT_EQ(sink_.detections.size(), 2U);
  EXPECT_EQ(sink_.detections[0].report_id, sink_.detections[1].report_id);
  EXPECT_EQ(sink_.detections[1].cls.view(), "drill") << "the helmet (0.5) does not rename it";
  detector_.next = {box_at(4, 320, 240, 20, 0.8F)};  // seen again, a helmet more surely
  step_.process_view(view(), &frame, depth_, sink_, captures_);
  ASSERT_EQ(sink_.detections.size(), 3U);
  EXPECT_EQ(sink_.detections[2].report_id, sink_.detections[0].report_id);
  EXPECT_EQ(sink_.detections[2].cls.view(), "helmet");
  EXPECT_NEAR(sink_.detections[2].confidence, 0.8, 1e-6);
  EXPECT_EQ(step_.counters().reports.load(), 1U);
}

TEST_F(DetectionStepTest, WithoutMergingAcrossClassesEachClassIsAReportOfItsOwn) {
  DetectionStepOptions options;
  options.merge_across_classes = false;
  DetectionStep step(options, &detector_, head_at_lidar_origin(), nullptr, clock_);
  const drivers::CapturedFrame frame = frame_of(640, 480);
  detector_.next = {box_at(2, 320, 240, 20, 0.6F), box_at(4, 320, 240, 20, 0.5F)};
  step.process_view(view(), &frame, depth_, sink_, captures_);
  ASSERT_EQ(sink_.detections.size(), 2U);
  EXPECT_NE(sink_.detections[0].report_id, sink_.detections[1].report_id);
  EXPECT_EQ(sink_.detections[1].cls.view(), "helmet");
}

TEST_F(DetectionStepTest, AViewWithoutAFrameIsCountedAndNotMarked) {
  detector_.next = {box_at(2, 320, 240, 20, 0.6F)};
  step_.process_view(view(), nullptr, depth_, sink_, captures_);
  EXPECT_TRUE(sink_.detections.empty());
  EXPECT_TRUE(captures_.reports.empty());
  EXPECT_EQ(step_.counters().views_without_frame.load(), 1U);
}

TEST_F(DetectionStepTest, ADetectionWithNoLiDARDepthAlongItsBearingGivesNoReport) {
  detector_.next = {box_at(0, 600, 100, 10, 0.9F)};  // depth_ has no returns at all
  const drivers::CapturedFrame frame = frame_of(640, 480);
  step_.process_view(view(), &frame, depth_, sink_, captures_);
  EXPECT_TRUE(sink_.detections.empty());
  EXPECT_EQ(step_.counters().without_range.load(), 1U);
  EXPECT_EQ(captures_.reports.size(), 1U) << "the frame was still seen";
}

TEST_F(DetectionStepTest, StaticCameraReportsAreKeptApartFromThePtzs) {
  perception::RangeImage image(perception::ProjectionOptions{});
  std::fill(image.range.begin(), image.range.end(), 8.0F);
  depth_.assign(image, perception::TimedPose{}, 0);
  const drivers::CapturedFrame frame = frame_of(640, 480);
  detector_.next = {box_at(2, 320, 240, 20, 0.6F)};
  step_.process_view(view(), &frame, depth_, sink_, captures_);
  CameraGeometry front;  // at the LiDAR origin, looking along x
  step_.process_static("front", front, frame, perception::TimedPose{}, 6.0, depth_, sink_);
  ASSERT_EQ(sink_.detections.size(), 2U);
  EXPECT_NE(sink_.detections[0].report_id, sink_.detections[1].report_id);
  EXPECT_EQ(sink_.detections[1].camera.view(), "front");
  EXPECT_FALSE(sink_.detections[1].has_proposal);
  EXPECT_NEAR(sink_.detections[1].world[0], 8.0, 1e-5);
}

TEST(DepthExchange, TheReaderGetsTheNewestPublishedPanoramaAndKeepsItUntilANewerOne) {
  perception::ProjectionOptions p;
  p.rows = 4;
  p.cols = 8;
  DepthExchange x(p);
  EXPECT_FALSE(x.newest().valid) << "nothing published yet";
  perception::RangeImage image(p);
  for (std::uint64_t frame = 1; frame <= 3; ++frame) {
    x.back().assign(image, perception::TimedPose{}, frame);
    x.publish();
  }
  EXPECT_EQ(x.newest().frame, 3U) << "older ones are overwritten, never read";
  EXPECT_EQ(x.newest().frame, 3U);
  x.back().assign(image, perception::TimedPose{}, 4);
  x.publish();
  EXPECT_EQ(x.newest().frame, 4U);
}

}  // namespace
}  // namespace sightline::mission
