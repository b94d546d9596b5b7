#include "sightline/perception/proposals.hpp"

#include <algorithm>

namespace sightline::perception {

ClusterMerger::ClusterMerger(const ProjectionOptions& projection, const LabelOptions& label,
                             const MergeOptions& options)
    : options_(options),
      cols_(projection.cols),
      row_deg_((projection.elevation_max_deg - projection.elevation_min_deg) / projection.rows),
      col_deg_(360.0 / projection.cols),
      order_(label.max_clusters),
      group_fov_deg_(label.max_clusters) {}

std::uint32_t ClusterMerger::merge(const std::vector<Cluster>& clusters, std::uint32_t count,
                                   const Eigen::Isometry3f& world_from_lidar,
                                   std::vector<Cluster>& groups) {
  std::uint32_t n = 0;
  for (std::uint32_t i = 0; i < count; ++i) {
    if (clusters[i].passed) order_[n++] = i;
  }
  std::sort(order_.begin(), order_.begin() + n, [&](std::uint32_t a, std::uint32_t b) {
    return clusters[a].range_m < clusters[b].range_m ||
           (clusters[a].range_m == clusters[b].range_m && a < b);
  });
  std::uint32_t group_count = 0;
  for (std::uint32_t k = 0; k < n; ++k) {
    const Cluster& c = clusters[order_[k]];
    bool joined = false;
    for (std::uint32_t g = 0; options_.enabled && g < group_count && !joined; ++g) {
      const Eigen::Vector3d gap =
          groups[g].moments.sum / groups[g].moments.points - c.moments.sum / c.moments.points;
      if (gap.norm() > options_.max_distance_m) continue;
      ClusterMoments united = groups[g].moments;
      united.add(c.moments, cols_);
      const double fov = group_fov_deg_[g];
      if (width_deg(united) <= fov && height_deg(united) <= fov / options_.aspect) {
        groups[g].moments = united;
        joined = true;
      }
    }
    if (joined) continue;
    Cluster& group = groups[group_count];
    group = c;
    const double size = std::max(width_deg(c.moments), height_deg(c.moments) * options_.aspect);
    group_fov_deg_[group_count] = static_cast<float>(
        std::clamp(size / options_.fill_fraction, options_.fov_tele_deg, options_.fov_wide_deg));
    ++group_count;
  }
  for (std::uint32_t g = 0; g < group_count; ++g) finish_statistics(world_from_lidar, groups[g]);
  return group_count;
}

ProposalMemory::ProposalMemory(const ProposalOptions& options)
    : radius2_(static_cast<float>(options.unique_radius_m * options.unique_radius_m)),
      centres_(options.max_remembered) {}

bool ProposalMemory::admit(const Eigen::Vector3f& center_world) {
  for (std::uint32_t i = 0; i < size_; ++i) {
    if ((centres_[i] - center_world).squaredNorm() < radius2_) return false;
  }
  if (size_ < centres_.size()) {
    centres_[size_++] = center_world;
  } else {
    ++forgotten_;
  }
  return true;
}

}  // namespace sightline::perception
