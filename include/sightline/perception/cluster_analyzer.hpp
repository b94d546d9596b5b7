#pragma once
// Per-cluster statistics from the label image, and the cluster filters of the paper:
// volume of the PCA-oriented box of the cluster's points (or the LiDAR-frame axis-aligned box,
// by config) in [V_min, V_max], point count in [n_min, n_max], and the standard deviation of
// the unit surface normals, sqrt(1 - |mean normal|^2), above sigma (a flat wall is near 0).
// Optional additions, off with the paper's values: a point minimum that falls with range
// squared, a maximum normal spread (no normals), a minimum mean intensity and a maximum height.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <span>
#include <vector>

#include "sightline/perception/perception_options.hpp"
#include "sightline/perception/range_image.hpp"

namespace sightline::perception {

enum class RejectedBy : std::uint8_t { kNone, kVolume, kPoints, kNormals };
const char* to_string(RejectedBy reason);  // "null", "volume", "points", "normals"

// Sums from which every statistic is derived, so that merged clusters add exactly.
struct ClusterMoments {
  std::uint32_t points = 0;
  std::uint32_t normals = 0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();  // sum of p p^T
  double intensity_sum = 0.0;
  Eigen::Vector3d normal_sum = Eigen::Vector3d::Zero();
  Eigen::Vector3f lidar_min{1e30F, 1e30F, 1e30F};
  Eigen::Vector3f lidar_max{-1e30F, -1e30F, -1e30F};
  Eigen::Vector3f world_min{1e30F, 1e30F, 1e30F};
  Eigen::Vector3f world_max{-1e30F, -1e30F, -1e30F};
  // Angular box relative to the seed column (so a cluster across 0/360 deg stays contiguous).
  int row_min = 1 << 30;
  int row_max = -(1 << 30);
  int col_min = 1 << 30;  // relative to seed_col, may be negative
  int col_max = -(1 << 30);
  int seed_col = 0;

  void add(const ClusterMoments& other, int cols);
};

struct Cluster {
  ClusterMoments moments;
  Eigen::Vector3f center_lidar = Eigen::Vector3f::Zero();
  Eigen::Vector3f center_world = Eigen::Vector3f::Zero();
  Eigen::Vector3f extent_world = Eigen::Vector3f::Zero();  // axis-aligned, world frame
  Eigen::Vector3f obb_extent = Eigen::Vector3f::Zero();    // along the PCA axes
  float volume_m3 = 0.0F;  // of the box named by FilterOptions::volume_box
  float mean_intensity = 0.0F;
  float normal_std = 0.0F;
  float range_m = 0.0F;
  // sqrt(smallest / middle PCA eigenvalue): 0 for a plane, near 1 when the cluster is as thick
  // as it is wide (reported for analysis; no filter uses it).
  float thickness_ratio = 0.0F;
  bool passed = false;
  RejectedBy rejected_by = RejectedBy::kNone;
};

// Derives centre, extents, intensity, normal spread and range from the moments.
void finish_statistics(const Eigen::Isometry3f& world_from_lidar, Cluster& cluster);

// The point minimum at `range_m`: points_min, scaled by (points_full_range_m / range)^2 beyond
// points_full_range_m, never below points_min_far.
std::uint32_t points_min_at(const FilterOptions& options, double range_m);

// The volume minimum at `range_m`: volume_min_m3, scaled by (volume_full_range_m / range)^2
// beyond volume_full_range_m, never below volume_min_far_m3.
double volume_min_at(const FilterOptions& options, double range_m);

// Which filter rejects a cluster with these statistics (kNone: it passes). Checked in order:
// points; volume (the box tests: volume, then height); normals (the surface tests: normal
// spread in [normal_std_min, normal_std_max], then mean intensity). The names stay the three
// of the replay interface.
RejectedBy apply_filters(const FilterOptions& options, const Cluster& cluster);

class ClusterAnalyzer {
 public:
  ClusterAnalyzer(const LabelOptions& label, const FilterOptions& options);
  // New filter bounds and mode; label.max_clusters must be the constructor's.
  void retune(const LabelOptions& label, const FilterOptions& options) {
    options_ = options;
    mode_ = label.mode;
  }

  // Fills clusters[0 .. cluster_count) from the labels (ids 1..cluster_count) and applies the
  // filters (only in SegmentationMode::kFull; else every cluster passes). `labelled` lists the
  // pixels with a label above 0 in image order (list_indices_above); only their normals are
  // read.
  void analyze(const RangeImage& image, const std::vector<std::int32_t>& labels,
               std::span<const std::int32_t> labelled, const std::vector<Eigen::Vector3f>& normals,
               const std::vector<std::int32_t>& seeds, std::uint32_t cluster_count,
               const Eigen::Isometry3f& world_from_lidar, std::vector<Cluster>& clusters);
  std::size_t memory_bytes() const {
    return axes_.size() * (sizeof(Eigen::Matrix3f) + 2 * sizeof(Eigen::Vector3f));
  }

 private:
  FilterOptions options_;
  SegmentationMode mode_;
  std::vector<Eigen::Matrix3f> axes_;  // PCA axes per cluster (columns)
  std::vector<Eigen::Vector3f> obb_min_;
  std::vector<Eigen::Vector3f> obb_max_;
};

}  // namespace sightline::perception
