// The whole frame on the seeded synthetic tunnel: every box near the robot gets its own passed
// cluster and exactly one proposal, walls never pass in full mode, uniqueness holds across
// frames, admission follows d_min/theta_min, deskew straightens a walking robot's floor, and the
// window's transform into the LiDAR frame stays precise kilometres from the world origin.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "sightline/perception/frame_pipeline.hpp"
#include "sightline/sim/synthetic_tunnel.hpp"

namespace sightline::perception {
namespace {

using sim::generate_synthetic_tunnel;
using sim::SyntheticBox;
using sim::SyntheticCapture;
using sim::SyntheticTunnelOptions;

bool matches(const Eigen::Vector3f& centre, const SyntheticBox& box, double margin_m) {
  return ((centre.cast<double>() - box.center).cwiseAbs() - 0.5 * box.size).maxCoeff() <= margin_m;
}

struct TunnelRun {
  SyntheticCapture capture;
  std::unique_ptr<PoseBuffer> poses;
  std::unique_ptr<FramePipeline> pipeline;
};

TunnelRun make_run(const SyntheticTunnelOptions& tunnel, const PerceptionOptions& options) {
  TunnelRun run;
  run.capture = generate_synthetic_tunnel(tunnel);
  run.poses = std::make_unique<PoseBuffer>(options.poses);
  for (const TimedPose& p : run.capture.poses) run.poses->push(p);
  run.pipeline = std::make_unique<FramePipeline>(options);
  for (const Scan& scan : run.capture.scans) run.pipeline->add_scan(scan, *run.poses);
  return run;
}

TEST(FramePipeline, EveryBoxWithinEightMetresGetsItsOwnClusterAndOneProposal) {
  SyntheticTunnelOptions tunnel;
  tunnel.noise_m = 0.01;
  TunnelRun run = make_run(tunnel, PerceptionOptions{});
  ASSERT_EQ(run.pipeline->window().scans(), 10U);
  const FrameResult& frame = run.pipeline->process_frame();
  EXPECT_GT(frame.window_points, 250'000U);
  const Eigen::Vector3f sensor = frame.pose.position.cast<float>();
  int near_boxes = 0;
  for (const SyntheticBox& box : run.capture.boxes) {
    if ((box.center.cast<float>() - sensor).head<2>().norm() > 8.0F) continue;
    ++near_boxes;
    int passed = 0;
    for (const Cluster& c : frame.clusters) passed += c.passed && matches(c.center_world, box, 0.3);
    EXPECT_GE(passed, 1) << "box at x=" << box.center.x();
    int proposals = 0;
    for (const Proposal& p : frame.proposals)
      proposals += matches(p.cluster.center_world, box, 0.3);
    EXPECT_EQ(proposals, 1) << "box at x=" << box.center.x();
  }
  EXPECT_EQ(near_boxes, 8);
  // Precision: no proposal away from every box (dark walls are background in full mode), and
  // no cluster that covers two boxes.
  for (const Proposal& p : frame.proposals) {
    int boxes = 0;
    for (const SyntheticBox& box : run.capture.boxes)
      boxes += matches(p.cluster.center_world, box, 0.3);
    EXPECT_EQ(boxes, 1) << "proposal at " << p.cluster.center_world.transpose();
  }
}

// The frame estimates normals only for cluster pixels: there they are the whole-image
// estimator's to the bit (its vectorised rows and its per-pixel code agree), elsewhere zero,
// also where the previous frame had a cluster.
TEST(FramePipeline, ClusterPixelsGetTheWholeImageNormalsAndTheRestZero) {
  SyntheticTunnelOptions tunnel;
  tunnel.noise_m = 0.01;
  const PerceptionOptions options;
  TunnelRun run = make_run(tunnel, options);
  const NormalEstimator whole_image(options.projection, options.normals);
  std::vector<Eigen::Vector3f> expected(run.pipeline->image().pixels());
  std::vector<std::int32_t> previous_labels;
  for (int frame = 0; frame < 2; ++frame) {
    run.pipeline->process_frame();
    whole_image.estimate(run.pipeline->image(), expected);
    const std::vector<std::int32_t>& labels = run.pipeline->labels();
    const std::vector<Eigen::Vector3f>& normals = run.pipeline->normals();
    int cluster_pixels = 0;
    int with_normal = 0;
    for (std::size_t p = 0; p < labels.size(); ++p) {
      if (labels[p] > 0) {
        ++cluster_pixels;
        with_normal += normals[p].squaredNorm() > 0.0F;
        ASSERT_EQ(normals[p], expected[p]) << "pixel " << p;
      } else {
        ASSERT_EQ(normals[p], Eigen::Vector3f::Zero()) << "pixel " << p;
      }
    }
    EXPECT_GT(cluster_pixels, 1000) << "frame " << frame;
    EXPECT_GT(with_normal, cluster_pixels / 2) << "frame " << frame;
    // The second frame, of a window refilled with other noise, labels other pixels.
    if (frame == 0) {
      previous_labels = labels;
      tunnel.seed = 11;
      tunnel.noise_m = 0.03;
      TunnelRun next = make_run(tunnel, options);
      run.pipeline->reset_track();
      for (const Scan& scan : next.capture.scans) run.pipeline->add_scan(scan, *next.poses);
      ASSERT_EQ(run.pipeline->window().scans(), 10U);
    }
  }
  EXPECT_NE(previous_labels, run.pipeline->labels());
}

TEST(FramePipeline, LaterFramesOfTheSameWindowProposeNothingNew) {
  TunnelRun run = make_run(SyntheticTunnelOptions{}, PerceptionOptions{});
  const std::size_t first = run.pipeline->process_frame().proposals.size();
  EXPECT_GE(first, 8U);
  EXPECT_EQ(run.pipeline->process_frame().proposals.size(), 0U);
  EXPECT_EQ(run.pipeline->process_frame().frame, 2U);
}

TEST(FramePipeline, DepthModeLetsTheWallsThroughAndFullModeDoesNot) {
  PerceptionOptions depth;
  depth.label.mode = SegmentationMode::kDepth;
  TunnelRun a = make_run(SyntheticTunnelOptions{}, depth);
  TunnelRun b = make_run(SyntheticTunnelOptions{}, PerceptionOptions{});
  const auto off_box = [](const TunnelRun& run, const FrameResult& frame) {
    int n = 0;
    for (const Cluster& c : frame.clusters) {
      bool on = false;
      for (const SyntheticBox& box : run.capture.boxes) on |= matches(c.center_world, box, 0.3);
      n += c.passed && !on;
    }
    return n;
  };
  const int depth_false = off_box(a, a.pipeline->process_frame());
  const int full_false = off_box(b, b.pipeline->process_frame());
  EXPECT_GT(depth_false, 5);
  EXPECT_EQ(full_false, 0);
}

TEST(FramePipeline, AdmitsAScanOnlyAfterEnoughMotion) {
  SyntheticTunnelOptions tunnel;
  tunnel.scans = 4;
  tunnel.step_m = 0.1;  // below d_min = 0.15 m: every second scan is admitted
  tunnel.gait_pitch_deg = tunnel.gait_roll_deg = 0.0;
  const SyntheticCapture capture = generate_synthetic_tunnel(tunnel);
  PerceptionOptions options;
  PoseBuffer poses(options.poses);
  for (const TimedPose& p : capture.poses) poses.push(p);
  FramePipeline pipeline(options);
  EXPECT_EQ(pipeline.add_scan(capture.scans[0], poses), Admission::kAdmitted);
  EXPECT_EQ(pipeline.add_scan(capture.scans[1], poses), Admission::kNotMoved);
  EXPECT_EQ(pipeline.add_scan(capture.scans[2], poses), Admission::kAdmitted);
  EXPECT_EQ(pipeline.add_scan(capture.scans[3], poses), Admission::kNotMoved);
  EXPECT_EQ(pipeline.window().scans(), 2U);
  // Frames come at f = 2 Hz of scan time: 0.3 s after the first scan, none is due yet.
  EXPECT_FALSE(pipeline.frame_due());
  PoseBuffer empty(options.poses);
  EXPECT_EQ(pipeline.add_scan(capture.scans[3], empty), Admission::kNoPose);
}

// Floor flatness (spread of the world height of floor points) with and without deskew, on a
// robot with a strong gait.
double floor_spread_m(bool deskew) {
  SyntheticTunnelOptions tunnel;
  tunnel.noise_m = 0.0;
  tunnel.gait_pitch_deg = 6.0;
  tunnel.gait_roll_deg = 4.0;
  tunnel.gait_hz = 3.0;
  tunnel.add_default_boxes = false;
  PerceptionOptions options;
  options.accumulation.deskew = deskew;
  TunnelRun run = make_run(tunnel, options);
  run.pipeline->process_frame();
  const AccumulationWindow& window = run.pipeline->window();
  Cloud cloud(window.capacity_points());
  window.transform_into(window.last_admitted(), cloud);
  const Eigen::Isometry3d world = window.last_admitted().isometry();
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < cloud.size; ++i) {
    const CloudPoint& p = cloud.points[i];
    const Eigen::Vector3d w = world * Eigen::Vector3d(p.x, p.y, p.z);
    if (w.z() > 0.3 || std::abs(w.y()) > 1.5) continue;  // floor points only
    sum += w.z() * w.z();
    ++n;
  }
  return std::sqrt(sum / n);
}

TEST(FramePipeline, DeskewPutsAWalkingRobotsFloorBackOnThePlane) {
  const double with = floor_spread_m(true);
  const double without = floor_spread_m(false);
  EXPECT_LT(with, 0.005);
  EXPECT_GT(without, 3.0 * with);
}

// The float transform splits the frame origin into a float and the float of its remainder. Far
// from the world origin a plain float origin would be off by up to half its ulp (1.2e-4 m at
// 2.5 km) for every point of the window; the split keeps the error at the float rounding of the
// result (about 1e-6 m at 10 m).
TEST(WorldToLidar, StaysPreciseKilometresFromTheWorldOrigin) {
  TimedPose pose;
  pose.position = Eigen::Vector3d(2503.123456789, -1800.987654321, 412.5555555);
  pose.rotation =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, -0.3, 1.0).normalized()));
  const WorldToLidar transform(pose);
  const Eigen::Matrix3d rt = pose.rotation.toRotationMatrix().transpose();
  std::mt19937 random(5);
  std::uniform_real_distribution<double> offset(-20.0, 20.0);
  double worst = 0.0;
  for (int i = 0; i < 10000; ++i) {
    // A stored world point is a float; the reference transforms exactly that float in double.
    const Eigen::Vector3f world =
        (pose.position + Eigen::Vector3d(offset(random), offset(random), offset(random)))
            .cast<float>();
    const Eigen::Vector3d expected = rt * (world.cast<double>() - pose.position);
    float x;
    float y;
    float z;
    transform.apply({world.x(), world.y(), world.z(), 0.0F}, x, y, z);
    worst = std::max(worst, (Eigen::Vector3d(x, y, z) - expected).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-5);
}

}  // namespace
}  // namespace sightline::perception
