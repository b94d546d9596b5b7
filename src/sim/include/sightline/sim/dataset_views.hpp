#pragma once
// Random camera views of a simulated mission for the detector's training and held-out data
// (`sightline dataset`, docs/detector.md): along the robot's walk, mostly PTZ views aimed at a
// scene object the way the waypoint planner aims at a LiDAR proposal (ptz::aim_at with a share
// of the image width, from the object's extent and a slightly wrong centre), artifacts in the
// head's useful range and, as hard negatives, clutter, rocks and bare walls or floor; the rest
// from the four static cameras. A view is a function of (seed, index) alone, so any one can be
// re-rendered on its own (the detector tests render a fixed few).

#include <Eigen/Geometry>
#include <cstdint>
#include <string>

#include "sightline/ptz/head_model.hpp"
#include "sightline/ptz/waypoint_math.hpp"
#include "sightline/sim/camera_renderer.hpp"
#include "sightline/sim/ray_caster.hpp"
#include "sightline/sim/rng.hpp"
#include "sightline/sim/scene.hpp"
#include "sightline/sim/trajectory.hpp"

namespace sightline::sim {

// The PTZ camera as a head profile describes it (config/heads/*.yaml `camera:`).
struct PtzCameraSpec {
  ptz::HeadModel model;
  int width = 640;
  int height = 480;
  SpotLight light;  // on the optical axis
};

struct DatasetViewOptions {
  double ptz_share = 0.8;       // of all views; the rest come from the static cameras
  double artifact_share = 0.7;  // of PTZ views aimed at an artifact; the rest at negatives
  double clutter_share = 0.6;   // of the negatives: clutter or a rock; the rest bare surface
  double min_range_m = 1.5;     // PTZ origin to the aimed object
  double max_range_m = 25.0;
  // The share of the image width an aimed object spans: the shipped model's views use 0.5, closer
  // framing than the planner's 0.25 (docs/history.md has the retrain at 0.25) ...
  double image_fraction = 0.5;
  double image_fraction_spread = 0.35;  // ... times uniform(1 - s, 1 + s)
  double extent_spread = 0.3;           // the proposal's extent: the object's times (1 +- s)
  double centre_error = 0.15;           // 1 sigma of the aimed centre, in object extents
  double aim_error_deg = 2.0;           // 1 sigma of pan and tilt errors ...
  double aim_error_fov_share = 0.12;    // ... at most this share of the field of view
  double blur_share = 0.25;             // views with a pan during the exposure
  double blur_fov_share = 0.025;        // largest pan during it, as a share of the field of view
  // Of a blurred view, besides the pan: the robot walks on (and its gait rocks the camera) for
  // this long. Others are sharp: a longer exposure on a rocking robot smears a zoomed view over
  // hundreds of pixels, which no camera worth aiming would be set to.
  double blur_exposure_s = 0.005;
  double light_spread = 0.35;  // LED intensity times uniform(1 - s, 1 + s)
  // The PTZ camera's auto exposure (on this share of its views; the rest keep the sensor's
  // fixed gain, under which anything lit within about 10 m clips): the gain that shows a
  // surface of albedo ae_albedo on the optical axis at the aimed range at linear value
  // ae_target, times uniform(1 - s, 1 + s), at most ae_max_gain_factor x the fixed gain.
  double auto_exposure_share = 0.75;
  double ae_albedo = 0.5;
  double ae_target = 0.4;
  double ae_spread = 0.5;
  double ae_max_gain_factor = 4.0;
  bool noise = true;
};

enum class ViewTarget : std::uint8_t { artifact, clutter, surface, static_camera };
const char* view_target_name(ViewTarget target);

struct DatasetView {
  std::string camera;  // "ptz" or the static camera's name
  ViewTarget target = ViewTarget::surface;
  std::int32_t object = -1;  // Scene::objects index aimed at; -1 for a surface or static view
  double t = 0.0;            // on the walk's clock
  ptz::PtzPose pose;         // PTZ views: at the exposure's start
  PinholeCamera pinhole;
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_world_camera_end = Eigen::Isometry3d::Identity();
  SpotLight light;
  SensorSettings sensor;
  std::uint64_t noise_seed = 0;

  // What to hand the renderer; points at this view's light, so keep the view alive.
  RenderRequest request() const;
};

// A mission as the dataset renders it: the scene `sightline simulate --scene KIND --seed SEED
// --duration D` generates (the same walk length) and the robot's walk through it.
struct DatasetMission {
  DatasetMission(SceneKind kind, std::uint64_t seed, double duration_s = 60.0);
  Scene scene;
  RayCaster caster;  // over scene.mesh
  LeggedTrajectory walk;
};

// The seed of one mission's views: `sightline dataset --seed S` draws mission M's views with
// dataset_views_seed(S, kind, M), so a test can re-render any one of them.
std::uint64_t dataset_views_seed(std::uint64_t seed, SceneKind kind, std::uint64_t mission_seed);

class DatasetViewSampler {
 public:
  // Keeps references to scene, caster and walk; caster must be built over scene.mesh.
  DatasetViewSampler(const Scene& scene, const RayCaster& caster, const LeggedTrajectory& walk,
                     const PtzCameraSpec& ptz, const DatasetViewOptions& options = {});

  // View `index` of the views drawn with `seed`: depends on (seed, index) only.
  DatasetView view(std::uint64_t seed, std::uint64_t index) const;
  double walk_duration_s() const { return duration_s_; }

 private:
  bool aim_at_object(Rng& rng, ViewTarget target, DatasetView& v) const;
  bool aim_at_surface(Rng& rng, DatasetView& v) const;
  void static_view(Rng& rng, DatasetView& v) const;
  bool in_sight(const Eigen::Vector3d& origin, std::size_t object, Rng& rng) const;
  void finish_ptz(Rng& rng, const ptz::AimResult& aim, DatasetView& v) const;

  const Scene& scene_;
  const RayCaster& caster_;
  const LeggedTrajectory& walk_;
  PtzCameraSpec ptz_;
  DatasetViewOptions options_;
  double duration_s_ = 0.0;
};

}  // namespace sightline::sim
