#include "sightline/config/perception_fields.hpp"

#include <array>
#include <cstdio>
#include <type_traits>

namespace sightline::config {
namespace {

using perception::PerceptionOptions;

template <class T>
double number(T v) {
  if constexpr (std::is_enum_v<T>) {
    return static_cast<double>(static_cast<int>(v));
  } else {
    return static_cast<double>(v);
  }
}

// One line per key of perception_config.cpp's parser; the member it sets.
#define SIGHTLINE_FIELD(key, member)                                 \
  PerceptionField {                                                  \
    key, [](const PerceptionOptions& o) { return number(o.member); } \
  }

const std::array kFields = {
    SIGHTLINE_FIELD("perception.accumulation.window_scans", accumulation.window_scans),
    SIGHTLINE_FIELD("perception.accumulation.max_points_per_scan",
                    accumulation.max_points_per_scan),
    SIGHTLINE_FIELD("perception.accumulation.min_translation_m", accumulation.min_translation_m),
    SIGHTLINE_FIELD("perception.accumulation.min_rotation_deg", accumulation.min_rotation_deg),
    SIGHTLINE_FIELD("perception.accumulation.frame_rate_hz", accumulation.frame_rate_hz),
    SIGHTLINE_FIELD("perception.accumulation.deskew", accumulation.deskew),
    SIGHTLINE_FIELD("perception.accumulation.pose_capacity", poses.capacity),
    SIGHTLINE_FIELD("perception.accumulation.max_pose_gap_s", poses.max_gap_s),
    SIGHTLINE_FIELD("perception.projection.rows", projection.rows),
    SIGHTLINE_FIELD("perception.projection.cols", projection.cols),
    SIGHTLINE_FIELD("perception.projection.elevation_min_deg", projection.elevation_min_deg),
    SIGHTLINE_FIELD("perception.projection.elevation_max_deg", projection.elevation_max_deg),
    SIGHTLINE_FIELD("perception.projection.min_range_m", projection.min_range_m),
    SIGHTLINE_FIELD("perception.projection.max_range_m", projection.max_range_m),
    SIGHTLINE_FIELD("perception.images.fill", fill.enabled),
    SIGHTLINE_FIELD("perception.images.fill_max_gap_rows", fill.max_gap_rows),
    SIGHTLINE_FIELD("perception.images.fill_max_range_jump", fill.max_range_ratio_jump),
    SIGHTLINE_FIELD("perception.images.smooth", smooth.enabled),
    SIGHTLINE_FIELD("perception.images.smooth_kernel_size", smooth.kernel_size),
    SIGHTLINE_FIELD("perception.images.smooth_sigma_px", smooth.sigma_px),
    SIGHTLINE_FIELD("perception.images.normal_max_range_jump", normals.max_range_ratio_jump),
    SIGHTLINE_FIELD("perception.ground.enabled", ground.enabled),
    SIGHTLINE_FIELD("perception.ground.min_baseline_m", ground.min_baseline_m),
    SIGHTLINE_FIELD("perception.ground.max_baseline_rows", ground.max_baseline_rows),
    SIGHTLINE_FIELD("perception.ground.savitzky_golay_window", ground.savitzky_golay_window),
    SIGHTLINE_FIELD("perception.ground.start_angle_deg", ground.start_angle_deg),
    SIGHTLINE_FIELD("perception.ground.max_angle_deg", ground.max_angle_deg),
    SIGHTLINE_FIELD("perception.ground.max_angle_step_deg", ground.max_angle_step_deg),
    SIGHTLINE_FIELD("perception.ground.max_bend_deg", ground.max_bend_deg),
    SIGHTLINE_FIELD("perception.ground.max_height_step_m", ground.max_height_step_m),
    SIGHTLINE_FIELD("perception.ground.seed_rows", ground.seed_rows),
    SIGHTLINE_FIELD("perception.labeling.segmentation", label.mode),
    SIGHTLINE_FIELD("perception.labeling.beta_min_deg", label.beta_min_deg),
    SIGHTLINE_FIELD("perception.labeling.intensity_min", label.intensity_min),
    SIGHTLINE_FIELD("perception.labeling.intensity_jump", label.intensity_jump),
    SIGHTLINE_FIELD("perception.labeling.min_cluster_points", label.min_cluster_points),
    SIGHTLINE_FIELD("perception.labeling.max_clusters", label.max_clusters),
    SIGHTLINE_FIELD("perception.filters.volume_box", filter.volume_box),
    SIGHTLINE_FIELD("perception.filters.volume_min_m3", filter.volume_min_m3),
    SIGHTLINE_FIELD("perception.filters.volume_max_m3", filter.volume_max_m3),
    SIGHTLINE_FIELD("perception.filters.points_min", filter.points_min),
    SIGHTLINE_FIELD("perception.filters.points_max", filter.points_max),
    SIGHTLINE_FIELD("perception.filters.normal_std_min", filter.normal_std_min),
    SIGHTLINE_FIELD("perception.filters.points_full_range_m", filter.points_full_range_m),
    SIGHTLINE_FIELD("perception.filters.points_min_far", filter.points_min_far),
    SIGHTLINE_FIELD("perception.filters.volume_full_range_m", filter.volume_full_range_m),
    SIGHTLINE_FIELD("perception.filters.volume_min_far_m3", filter.volume_min_far_m3),
    SIGHTLINE_FIELD("perception.filters.normal_std_max", filter.normal_std_max),
    SIGHTLINE_FIELD("perception.filters.intensity_mean_min", filter.intensity_mean_min),
    SIGHTLINE_FIELD("perception.filters.height_max_m", filter.height_max_m),
    SIGHTLINE_FIELD("perception.filters.thickness_ratio_min", filter.thickness_ratio_min),
    SIGHTLINE_FIELD("perception.filters.tall_height_m", filter.tall_height_m),
    SIGHTLINE_FIELD("perception.filters.tall_normal_std_min", filter.tall_normal_std_min),
    SIGHTLINE_FIELD("perception.proposals.enabled", merge.enabled),
    SIGHTLINE_FIELD("perception.proposals.fov_wide_deg", merge.fov_wide_deg),
    SIGHTLINE_FIELD("perception.proposals.fov_tele_deg", merge.fov_tele_deg),
    SIGHTLINE_FIELD("perception.proposals.aspect", merge.aspect),
    SIGHTLINE_FIELD("perception.proposals.fill_fraction", merge.fill_fraction),
    SIGHTLINE_FIELD("perception.proposals.max_distance_m", merge.max_distance_m),
    SIGHTLINE_FIELD("perception.proposals.unique_radius_m", proposals.unique_radius_m),
    SIGHTLINE_FIELD("perception.proposals.max_remembered", proposals.max_remembered),
};

#undef SIGHTLINE_FIELD

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

}  // namespace

std::span<const PerceptionField> perception_fields() {
  return kFields;
}

std::vector<PerceptionChange> perception_changes(const perception::PerceptionOptions& running,
                                                 const perception::PerceptionOptions& fresh,
                                                 const perception::PerceptionOptions& merged) {
  std::vector<PerceptionChange> out;
  for (const PerceptionField& f : kFields) {
    const double from = f.value(running);
    const double to = f.value(fresh);
    if (from == to) continue;
    out.push_back({f.key, from, to, f.value(merged) == to});
  }
  return out;
}

std::string describe_changes(const std::vector<PerceptionChange>& changes, bool applied) {
  std::string s;
  for (const PerceptionChange& c : changes) {
    if (c.applied != applied) continue;
    if (!s.empty()) s += ", ";
    s += c.key + " " + format_number(c.from) + " -> " + format_number(c.to);
  }
  return s;
}

}  // namespace sightline::config
