#include "perception_config.hpp"

namespace sightline::config {

using namespace sightline::perception;

std::optional<SegmentationMode> parse_segmentation_mode(const std::string& text) {
  if (text == "depth") return SegmentationMode::kDepth;
  if (text == "depth+intensity") return SegmentationMode::kDepthIntensity;
  if (text == "full") return SegmentationMode::kFull;
  return std::nullopt;
}

namespace {

std::uint32_t count(Section& s, std::string_view key, std::uint32_t fallback, std::int64_t min,
                    std::int64_t max) {
  return static_cast<std::uint32_t>(s.integer(key, fallback, min, max));
}

void parse_accumulation(Section s, AccumulationOptions& a, PoseBufferOptions& p) {
  a.window_scans = count(s, "window_scans", a.window_scans, 1, 100);
  a.max_points_per_scan = count(s, "max_points_per_scan", a.max_points_per_scan, 1000, 500'000);
  a.min_translation_m = s.number("min_translation_m", a.min_translation_m, 0.0, 100.0);
  a.min_rotation_deg = s.number("min_rotation_deg", a.min_rotation_deg, 0.0, 360.0);
  a.frame_rate_hz = s.number("frame_rate_hz", a.frame_rate_hz, 0.01, 100.0);
  a.deskew = s.flag("deskew", a.deskew);
  p.capacity = count(s, "pose_capacity", p.capacity, 2, 10'000'000);
  p.max_gap_s = s.number("max_pose_gap_s", p.max_gap_s, 0.001, 60.0);
  s.finish();
}

void parse_projection(Section s, ProjectionOptions& o) {
  o.rows = static_cast<int>(s.integer("rows", o.rows, 4, 2048));
  o.cols = static_cast<int>(s.integer("cols", o.cols, 16, 8192));
  o.elevation_min_deg = s.number("elevation_min_deg", o.elevation_min_deg, -90.0, 89.0);
  o.elevation_max_deg = s.number("elevation_max_deg", o.elevation_max_deg, -89.0, 90.0);
  if (o.elevation_max_deg <= o.elevation_min_deg) {
    s.fail("elevation_max_deg", "must be greater than perception.projection.elevation_min_deg");
  }
  o.min_range_m = s.number("min_range_m", o.min_range_m, 0.0, 10.0);
  o.max_range_m = s.number("max_range_m", o.max_range_m, 1.0, 500.0);
  s.finish();
}

void parse_images(Section s, FillOptions& f, SmoothOptions& g, NormalOptions& n) {
  f.enabled = s.flag("fill", f.enabled);
  f.max_gap_rows = static_cast<int>(s.integer("fill_max_gap_rows", f.max_gap_rows, 1, 64));
  f.max_range_ratio_jump = s.number("fill_max_range_jump", f.max_range_ratio_jump, 0.0, 1.0);
  g.enabled = s.flag("smooth", g.enabled);
  g.kernel_size = static_cast<int>(s.integer("smooth_kernel_size", g.kernel_size, 1, 9));
  if (g.kernel_size % 2 == 0) s.fail("smooth_kernel_size", "must be odd; allowed: 1, 3, 5, 7, 9");
  g.sigma_px = s.number("smooth_sigma_px", g.sigma_px, 0.1, 10.0);
  n.max_range_ratio_jump = s.number("normal_max_range_jump", n.max_range_ratio_jump, 0.0, 1.0);
  s.finish();
}

void parse_ground(Section s, GroundOptions& g) {
  g.enabled = s.flag("enabled", g.enabled);
  g.min_baseline_m = s.number("min_baseline_m", g.min_baseline_m, 0.0, 2.0);
  g.max_baseline_rows =
      static_cast<int>(s.integer("max_baseline_rows", g.max_baseline_rows, 1, 64));
  g.savitzky_golay_window =
      static_cast<int>(s.integer("savitzky_golay_window", g.savitzky_golay_window, 5, 9));
  if (g.savitzky_golay_window % 2 == 0) {
    s.fail("savitzky_golay_window", "must be odd; allowed: 5, 7, 9");
  }
  g.start_angle_deg = s.number("start_angle_deg", g.start_angle_deg, 0.0, 90.0);
  g.max_angle_deg = s.number("max_angle_deg", g.max_angle_deg, 0.0, 90.0);
  g.max_angle_step_deg = s.number("max_angle_step_deg", g.max_angle_step_deg, 0.0, 90.0);
  g.max_bend_deg = s.number("max_bend_deg", g.max_bend_deg, 0.0, 90.0);
  g.max_height_step_m = s.number("max_height_step_m", g.max_height_step_m, 0.0, 2.0);
  g.seed_rows = static_cast<int>(s.integer("seed_rows", g.seed_rows, 1, 256));
  s.finish();
}

void parse_labeling(Section s, LabelOptions& l) {
  l.mode = *parse_segmentation_mode(
      s.choice("segmentation", "full", {"depth", "depth+intensity", "full"}));
  l.beta_min_deg = s.number("beta_min_deg", l.beta_min_deg, 0.1, 89.0);
  l.intensity_min = s.number("intensity_min", l.intensity_min, 0.0, 255.0);
  l.intensity_jump = s.number("intensity_jump", l.intensity_jump, 0.0, 255.0);
  l.min_cluster_points = count(s, "min_cluster_points", l.min_cluster_points, 1, 100'000);
  l.max_clusters = count(s, "max_clusters", l.max_clusters, 1, 1'000'000);
  s.finish();
}

void parse_filters(Section s, FilterOptions& f) {
  f.volume_box = s.choice("volume_box", "oriented", {"oriented", "axis_aligned"}) == "oriented"
                     ? VolumeBox::kOriented
                     : VolumeBox::kAxisAligned;
  f.volume_min_m3 = s.number("volume_min_m3", f.volume_min_m3, 0.0, 1000.0);
  f.volume_max_m3 = s.number("volume_max_m3", f.volume_max_m3, 0.0, 1000.0);
  if (f.volume_max_m3 < f.volume_min_m3) s.fail("volume_max_m3", "must be >= volume_min_m3");
  f.points_min = count(s, "points_min", f.points_min, 0, 10'000'000);
  f.points_max = count(s, "points_max", f.points_max, 1, 10'000'000);
  if (f.points_max < f.points_min) s.fail("points_max", "must be >= points_min");
  f.normal_std_min = s.number("normal_std_min", f.normal_std_min, 0.0, 1.0);
  f.points_full_range_m = s.number("points_full_range_m", f.points_full_range_m, 0.0, 1000.0);
  f.points_min_far = count(s, "points_min_far", f.points_min_far, 0, 10'000'000);
  if (f.points_min_far > f.points_min) s.fail("points_min_far", "must be <= points_min");
  f.volume_full_range_m = s.number("volume_full_range_m", f.volume_full_range_m, 0.0, 1000.0);
  f.volume_min_far_m3 = s.number("volume_min_far_m3", f.volume_min_far_m3, 0.0, 1000.0);
  if (f.volume_min_far_m3 > f.volume_min_m3) {  // the floor would lift V_min far away
    if (s.has("volume_min_far_m3")) s.fail("volume_min_far_m3", "must be <= volume_min_m3");
    f.volume_min_far_m3 = f.volume_min_m3;  // the default floor under a lower V_min
  }
  f.normal_std_max = s.number("normal_std_max", f.normal_std_max, 0.0, 1.0);
  if (f.normal_std_max < f.normal_std_min) s.fail("normal_std_max", "must be >= normal_std_min");
  f.intensity_mean_min = s.number("intensity_mean_min", f.intensity_mean_min, 0.0, 255.0);
  f.height_max_m = s.number("height_max_m", f.height_max_m, 0.0, 100.0);
  f.thickness_ratio_min = s.number("thickness_ratio_min", f.thickness_ratio_min, 0.0, 1.0);
  f.tall_height_m = s.number("tall_height_m", f.tall_height_m, 0.0, 100.0);
  f.tall_normal_std_min = s.number("tall_normal_std_min", f.tall_normal_std_min, 0.0, 1.0);
  s.finish();
}

void parse_merge(Section s, MergeOptions& m, ProposalOptions& p) {
  m.enabled = s.flag("enabled", m.enabled);
  m.fov_wide_deg = s.number("fov_wide_deg", m.fov_wide_deg, 0.1, 180.0);
  m.fov_tele_deg = s.number("fov_tele_deg", m.fov_tele_deg, 0.1, 180.0);
  if (m.fov_tele_deg > m.fov_wide_deg) s.fail("fov_tele_deg", "must be <= fov_wide_deg");
  m.aspect = s.number("aspect", m.aspect, 0.1, 10.0);
  m.fill_fraction = s.number("fill_fraction", m.fill_fraction, 0.01, 1.0);
  m.max_distance_m = s.number("max_distance_m", m.max_distance_m, 0.0, 100.0);
  p.unique_radius_m = s.number("unique_radius_m", p.unique_radius_m, 0.0, 100.0);
  p.max_remembered = count(s, "max_remembered", p.max_remembered, 1, 10'000'000);
  s.finish();
}

}  // namespace

PerceptionOptions parse_perception_config(Section s) {
  PerceptionOptions o;
  parse_accumulation(s.child("accumulation"), o.accumulation, o.poses);
  parse_projection(s.child("projection"), o.projection);
  parse_images(s.child("images"), o.fill, o.smooth, o.normals);
  parse_ground(s.child("ground"), o.ground);
  parse_labeling(s.child("labeling"), o.label);
  parse_filters(s.child("filters"), o.filter);
  parse_merge(s.child("proposals"), o.merge, o.proposals);
  s.finish();
  return o;
}

}  // namespace sightline::config
