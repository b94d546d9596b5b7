#include "sightline/config/planner_config.hpp"

namespace sightline::config {
namespace {

void parse_map(Section s, planner::ObservedVoxelMapConfig& m) {
  m.voxel_size_m = s.number("voxel_size_m", m.voxel_size_m, 0.01, 10.0);
  m.capacity = static_cast<std::size_t>(
      s.integer("capacity", static_cast<std::int64_t>(m.capacity), 64, 1LL << 26));
  m.evict_fraction = s.number("evict_fraction", m.evict_fraction, 0.01, 1.0);
  s.finish();
}

void parse_queue(Section s, planner::WaypointQueueConfig& q) {
  q.capacity = static_cast<std::size_t>(
      s.integer("capacity", static_cast<std::int64_t>(q.capacity), 1, 1 << 16));
  q.stale_after_s = s.number("stale_after_s", q.stale_after_s, 0.1, 3600.0);
  const std::string order = s.choice(
      "order", q.order == planner::QueueOrder::kNearestFirst ? "nearest_first" : "oldest_first",
      {"nearest_first", "oldest_first"});
  q.order = order == "nearest_first" ? planner::QueueOrder::kNearestFirst
                                     : planner::QueueOrder::kOldestFirst;
  q.merge_margin_deg = s.number("merge_margin_deg", q.merge_margin_deg, 0.0, 45.0);
  s.finish();
}

}  // namespace

planner::PlannerConfig parse_planner_config(Section s) {
  planner::PlannerConfig c;
  parse_map(s.child("map"), c.map);
  parse_queue(s.child("queue"), c.queue);
  c.image_fraction = s.number("image_fraction", c.image_fraction, 0.01, 1.0);
  c.min_unobserved_voxels =
      static_cast<int>(s.integer("min_unobserved_voxels", c.min_unobserved_voxels, 1, 100000));
  c.max_range_m = s.number("max_range_m", c.max_range_m, 0.1, 1000.0);
  c.frustum_rays_h = static_cast<int>(s.integer("frustum_rays_h", c.frustum_rays_h, 1, 1024));
  c.frustum_rays_v = static_cast<int>(s.integer("frustum_rays_v", c.frustum_rays_v, 1, 1024));
  c.frustum_max_range_m = s.number("frustum_max_range_m", c.frustum_max_range_m, 0.1, 1000.0);
  c.observed_fov_fraction = s.number("observed_fov_fraction", c.observed_fov_fraction, 0.01, 1.0);
  c.mark_band_m = s.number("mark_band_m", c.mark_band_m, 0.0, 100.0);
  c.resolved_range_wide_m = s.number("resolved_range_wide_m", c.resolved_range_wide_m, 0.1, 1000.0);
  c.resolved_object_size_m =
      s.number("resolved_object_size_m", c.resolved_object_size_m, 0.01, 100.0);
  s.finish();
  return c;
}

}  // namespace sightline::config
