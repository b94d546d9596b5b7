#include "sightline/mission/detection_step.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "sightline/planner/waypoint_planner.hpp"

namespace sightline::mission {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

double focal_px(double hfov_deg, int width) {
  return 0.5 * width / std::tan(0.5 * hfov_deg * kDegToRad);
}

void bump(std::atomic<std::uint64_t>& c, std::uint64_t by = 1) {
  c.fetch_add(by, std::memory_order_relaxed);
}

}  // namespace

Eigen::Vector3d pixel_ray_world(const Eigen::Isometry3d& T_world_camera, double hfov_deg, int width,
                                int height, double u, double v) {
  const double f = focal_px(hfov_deg, width);
  // Camera frame: x forward, y left, z up; image u grows to the right (-y), v down (-z).
  const Eigen::Vector3d ray(1.0, -(u - 0.5 * width) / f, -(v - 0.5 * height) / f);
  return (T_world_camera.linear() * ray).normalized();
}

bool project_to_pixel(const Eigen::Isometry3d& T_world_camera, double hfov_deg, int width,
                      int height, const Eigen::Vector3d& point_world, double& u, double& v) {
  const Eigen::Vector3d p = T_world_camera.inverse() * point_world;
  if (p.x() <= 1e-6) return false;
  const double f = focal_px(hfov_deg, width);
  u = 0.5 * width - f * p.y() / p.x();
  v = 0.5 * height - f * p.z() / p.x();
  return true;
}

DetectionStep::DetectionStep(const DetectionStepOptions& options, detection::Detector* detector,
                             const ptz::HeadModel& head, CropSink* crops, time::Clock& clock)
    : options_(options), detector_(detector), head_(head), crops_(crops), clock_(clock) {
  detections_.reserve(256);
  reports_.reserve(options.max_reports);
}

DetectionStep::Located DetectionStep::locate(const detection::Detection& d,
                                             const Eigen::Isometry3d& T_world_camera,
                                             double hfov_deg, int width, int height,
                                             const DepthPanorama& depth,
                                             const SettledView* view) const {
  Located out;
  const Eigen::Vector3d eye = T_world_camera.translation();
  const Eigen::Vector3d ray =
      pixel_ray_world(T_world_camera, hfov_deg, width, height, d.box.center_x(), d.box.center_y());
  // The view's own object, if the box holds its projection: its LiDAR distance from the eye.
  if (view != nullptr) {
    const Eigen::Vector3d target(view->target_world[0], view->target_world[1],
                                 view->target_world[2]);
    double u = 0.0;
    double v = 0.0;
    if (project_to_pixel(T_world_camera, hfov_deg, width, height, target, u, v) && u >= d.box.x0 &&
        u <= d.box.x1 && v >= d.box.y0 && v <= d.box.y1) {
      out.range_m = (target - eye).norm();
      out.world = eye + ray * out.range_m;
      out.ok = true;
      return out;
    }
  }
  // Otherwise the LiDAR surface under the box: the rays through a 3 x 3 grid over its inner
  // half, each marched from the eye through the panorama, and the lowest third of their hits. A
  // ray through the centre of a thin or small object's box may pass beside it and hit the wall
  // behind; three rays on the object suffice.
  std::array<double, 9> hits{};
  std::size_t count = 0;
  for (const double fy : {0.25, 0.5, 0.75}) {
    for (const double fx : {0.25, 0.5, 0.75}) {
      const double u = d.box.x0 + fx * (d.box.x1 - d.box.x0);
      const double v = d.box.y0 + fy * (d.box.y1 - d.box.y0);
      const double r =
          depth.hit_along(eye, pixel_ray_world(T_world_camera, hfov_deg, width, height, u, v),
                          options_.max_range_m);
      if (std::isfinite(r)) hits[count++] = r;
    }
  }
  if (count == 0) return out;
  std::sort(hits.begin(), hits.begin() + static_cast<std::ptrdiff_t>(count));
  out.range_m = hits[(count - 1) / 3];
  out.world = eye + ray * out.range_m;
  out.ok = true;
  return out;
}

void DetectionStep::report(const detection::Detection& d, const Located& where, bool ptz,
                           const image::BgrImage& image, DetectionRecord& record,
                           RecordSink& records) {
  Report* match = nullptr;
  double best = options_.merge_radius_m;
  for (Report& r : reports_) {
    if (r.ptz != ptz || (r.class_id != d.class_id && !options_.merge_across_classes)) continue;
    const double dist = (r.world - where.world).norm();
    if (dist <= best) {
      best = dist;
      match = &r;
    }
  }
  const double confidence = d.confidence;
  if (match == nullptr) {
    if (reports_.size() >= options_.max_reports) {
      bump(counters_.reports_full);
      return;
    }
    reports_.push_back(Report{next_report_id_++, d.class_id, ptz, where.world, 0.0, 0.0, 0});
    match = &reports_.back();
    bump(counters_.reports);
  }
  // Position: the confidence-weighted mean of the detections merged so far.
  match->world = (match->world * match->weight + where.world * confidence) /
                 std::max(match->weight + confidence, 1e-9);
  match->weight += confidence;
  if (confidence > match->best_confidence) {
    match->best_confidence = confidence;
    match->class_id = d.class_id;  // the most confident detection names the object
  }
  ++match->updates;
  bump(counters_.report_updates);

  const auto names = detector_->class_names();
  record.report_id = match->id;
  record.cls.set(match->class_id >= 0 && static_cast<std::size_t>(match->class_id) < names.size()
                     ? std::string_view(names[static_cast<std::size_t>(match->class_id)])
                     : std::string_view("unknown"));
  record.confidence = match->best_confidence;
  record.box = {d.box.x0, d.box.y0, d.box.x1, d.box.y1};
  record.world = {match->world.x(), match->world.y(), match->world.z()};
  record.range_m = where.range_m;
  record.detections = match->updates;
  record.first = match->updates == 1;
  record.crop.set("");
  if (crops_ != nullptr && confidence >= match->best_confidence) {
    record.crop.set(crops_->write_crop(image, d.box, match->id, match->updates));
  }
  records.detection(record);
}

void DetectionStep::process_view(const SettledView& view, const drivers::CapturedFrame* frame,
                                 const DepthPanorama& depth, RecordSink& records,
                                 CaptureListener& captures) {
  bump(counters_.views);
  if (frame == nullptr) {
    bump(counters_.views_without_frame);
    return;
  }
  CaptureReport capture;
  capture.waypoint = view.waypoint;
  capture.t = view.t;
  capture.achieved = view.achieved;
  capture.robot = view.robot;
  if (detector_ != nullptr) {
    detector_->detect(frame->image, detections_);
    bump(counters_.frames);
    const Eigen::Isometry3d T_world_camera =
        view.robot.isometry() * planner::camera_in_lidar(head_, view.achieved);
    DetectionRecord record;
    record.t = view.t;
    record.camera.set("ptz");
    record.has_proposal = true;
    record.proposal_id = view.proposal;
    record.waypoint = view.waypoint;
    record.pan_deg = view.achieved.pan_deg;
    record.tilt_deg = view.achieved.tilt_deg;
    record.zoom = view.achieved.zoom;
    for (const detection::Detection& d : detections_) {
      if (d.confidence < options_.min_confidence) continue;
      bump(counters_.detections);
      const Located where = locate(d, T_world_camera, view.hfov_deg, frame->image.width,
                                   frame->image.height, depth, &view);
      if (!where.ok) {
        bump(counters_.without_range);
        continue;
      }
      report(d, where, true, frame->image, record, records);
    }
    counters_.latency_us_last.store(
        static_cast<std::uint64_t>(std::max<std::int64_t>(
            0, std::chrono::duration_cast<std::chrono::microseconds>(clock_.now() - view.clock_time)
                   .count())),
        std::memory_order_relaxed);
  }
  captures.on_capture(capture);
}

void DetectionStep::process_static(std::string_view camera, const CameraGeometry& geometry,
                                   const drivers::CapturedFrame& frame,
                                   const perception::TimedPose& robot, double t,
                                   const DepthPanorama& depth, RecordSink& records) {
  if (detector_ == nullptr) return;
  detector_->detect(frame.image, detections_);
  bump(counters_.frames);
  const Eigen::Isometry3d T_world_camera = robot.isometry() * geometry.T_lidar_camera;
  DetectionRecord record;
  record.t = t;
  record.camera.set(camera);
  record.has_proposal = false;
  for (const detection::Detection& d : detections_) {
    if (d.confidence < options_.min_confidence) continue;
    bump(counters_.detections);
    const Located where = locate(d, T_world_camera, geometry.hfov_deg, frame.image.width,
                                 frame.image.height, depth, nullptr);
    if (!where.ok) {
      bump(counters_.without_range);
      continue;
    }
    report(d, where, false, frame.image, record, records);
  }
}

}  // namespace sightline::mission
