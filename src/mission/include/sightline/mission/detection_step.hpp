#pragma once
// The mission's detector stage: for each settled view the frame the PTZ camera took there goes
// through the detector; each detection gets a world position (the camera pose at capture gives
// the bearing of the box centre, the LiDAR gives the range along it) and joins the artifact
// report within `merge_radius_m`, or starts a new one; every report update is a
// detections.jsonl record. One place holds one object: a detection of another class there joins
// the report too, and the report's class is that of its most confident detection (the detector
// often names one object two ways, a survivor and a backpack). Frames of the static cameras go
// through the same detector and reports of their own. After a PTZ frame the head stage is told what
// the detector has seen, so that it can mark it observed. One thread (sightlined's detector thread,
// or the replay's).

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "sightline/detection/detector.hpp"
#include "sightline/drivers/crop_sink.hpp"
#include "sightline/drivers/frame_source.hpp"
#include "sightline/mission/depth_panorama.hpp"
#include "sightline/mission/head_step.hpp"
#include "sightline/mission/record_sink.hpp"
#include "sightline/time/clock.hpp"

namespace sightline::mission {

// A pinhole camera on the robot: where it sits and how wide it sees.
struct CameraGeometry {
  Eigen::Isometry3d T_lidar_camera = Eigen::Isometry3d::Identity();  // x optical axis, y left
  double hfov_deg = 60.0;
};

// The world ray through pixel (u, v) of a `width` x `height` image (square pixels, principal
// point at the centre) of a camera at `T_world_camera`.
Eigen::Vector3d pixel_ray_world(const Eigen::Isometry3d& T_world_camera, double hfov_deg, int width,
                                int height, double u, double v);
// The pixel a world point falls on (false behind the camera).
bool project_to_pixel(const Eigen::Isometry3d& T_world_camera, double hfov_deg, int width,
                      int height, const Eigen::Vector3d& point_world, double& u, double& v);

using drivers::CropSink;

class CaptureListener {
 public:
  virtual ~CaptureListener() = default;
  virtual void on_capture(const CaptureReport& capture) = 0;
};

struct DetectionStepOptions {
  double merge_radius_m = 1.0;       // this close: the same artifact
  bool merge_across_classes = true;  // false: only detections of the same class merge
  std::size_t max_reports = 1024;    // reports kept (preallocated)
  double min_confidence = 0.0;       // detections below are ignored (the detector has its own)
  double max_range_m = 60.0;         // a bearing without LiDAR depth within this: no report
};

struct DetectionCounters {
  std::atomic<std::uint64_t> views{0};   // settled PTZ views handed in
  std::atomic<std::uint64_t> frames{0};  // frames run through the detector
  std::atomic<std::uint64_t> views_without_frame{0};
  std::atomic<std::uint64_t> detections{0};
  std::atomic<std::uint64_t> without_range{0};  // no LiDAR depth along the bearing
  std::atomic<std::uint64_t> reports{0};        // distinct reports
  std::atomic<std::uint64_t> report_updates{0};
  std::atomic<std::uint64_t> reports_full{0};     // beyond max_reports: dropped
  std::atomic<std::uint64_t> latency_us_last{0};  // settle -> result, on the step's clock
};

class DetectionStep {
 public:
  // `detector` null: frames are not examined (a capture is still reported for marking).
  // `crops` null: no crops. `clock` measures latency only.
  DetectionStep(const DetectionStepOptions& options, detection::Detector* detector,
                const ptz::HeadModel& head, CropSink* crops, time::Clock& clock);

  // One settled PTZ view and the frame taken there (null: none).
  void process_view(const SettledView& view, const drivers::CapturedFrame* frame,
                    const DepthPanorama& depth, RecordSink& records, CaptureListener& captures);
  // One frame of a static camera at robot pose `robot`.
  void process_static(std::string_view camera, const CameraGeometry& geometry,
                      const drivers::CapturedFrame& frame, const perception::TimedPose& robot,
                      double t, const DepthPanorama& depth, RecordSink& records);

  const DetectionCounters& counters() const { return counters_; }

 private:
  struct Report {
    std::uint32_t id = 0;
    int class_id = 0;
    bool ptz = true;
    Eigen::Vector3d world = Eigen::Vector3d::Zero();
    double weight = 0.0;  // sum of confidences merged into the position
    double best_confidence = 0.0;
    std::uint32_t updates = 0;
  };
  struct Located {
    bool ok = false;
    Eigen::Vector3d world = Eigen::Vector3d::Zero();
    double range_m = 0.0;
  };
  Located locate(const detection::Detection& d, const Eigen::Isometry3d& T_world_camera,
                 double hfov_deg, int width, int height, const DepthPanorama& depth,
                 const SettledView* view) const;
  void report(const detection::Detection& d, const Located& where, bool ptz,
              const image::BgrImage& image, DetectionRecord& record, RecordSink& records);

  DetectionStepOptions options_;
  detection::Detector* detector_;
  ptz::HeadModel head_;
  CropSink* crops_;
  time::Clock& clock_;
  std::vector<detection::Detection> detections_;
  std::vector<Report> reports_;
  std::uint32_t next_report_id_ = 1;
  DetectionCounters counters_;
};

}  // namespace sightline::mission
