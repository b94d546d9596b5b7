#include "sightline/perception/cluster_analyzer.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace sightline::perception {

const char* to_string(RejectedBy reason) {
  switch (reason) {
    case RejectedBy::kNone:
      return "null";
    case RejectedBy::kVolume:
      return "volume";
    case RejectedBy::kPoints:
      return "points";
    case RejectedBy::kNormals:
      return "normals";
  }
  return "null";
}

void ClusterMoments::add(const ClusterMoments& other, int cols) {
  points += other.points;
  normals += other.normals;
  sum += other.sum;
  outer += other.outer;
  intensity_sum += other.intensity_sum;
  normal_sum += other.normal_sum;
  lidar_min = lidar_min.cwiseMin(other.lidar_min);
  lidar_max = lidar_max.cwiseMax(other.lidar_max);
  world_min = world_min.cwiseMin(other.world_min);
  world_max = world_max.cwiseMax(other.world_max);
  row_min = std::min(row_min, other.row_min);
  row_max = std::max(row_max, other.row_max);
  // Shift the other's columns into this seed's reference, the short way round.
  int shift = other.seed_col - seed_col;
  if (shift > cols / 2) shift -= cols;
  if (shift < -cols / 2) shift += cols;
  col_min = std::min(col_min, other.col_min + shift);
  col_max = std::max(col_max, other.col_max + shift);
}

void finish_statistics(const Eigen::Isometry3f& world_from_lidar, Cluster& c) {
  const ClusterMoments& m = c.moments;
  const double n = std::max<std::uint32_t>(m.points, 1);
  const Eigen::Vector3d mean = m.sum / n;
  c.center_lidar = mean.cast<float>();
  c.center_world = world_from_lidar * c.center_lidar;
  c.extent_world = (m.world_max - m.world_min).cwiseMax(0.0F);
  c.mean_intensity = static_cast<float>(m.intensity_sum / n);
  const double nn = std::max<std::uint32_t>(m.normals, 1);
  const double mean_norm = (m.normal_sum / nn).norm();
  c.normal_std = static_cast<float>(std::sqrt(std::max(0.0, 1.0 - mean_norm * mean_norm)));
  c.range_m = c.center_lidar.norm();
}

namespace {

// (full_range / range)^2 beyond full_range_m, else 1 (and always 1 when full_range_m is 0): how
// a far object's pixel count and visible volume shrink.
double far_falloff(double full_range_m, double range_m) {
  if (!(full_range_m > 0.0) || !(range_m > full_range_m)) return 1.0;
  const double scale = full_range_m / range_m;
  return scale * scale;
}

}  // namespace

std::uint32_t points_min_at(const FilterOptions& o, double range_m) {
  const double falloff = far_falloff(o.points_full_range_m, range_m);
  if (falloff >= 1.0) return o.points_min;
  const double scaled = std::ceil(o.points_min * falloff);
  return std::max(o.points_min_far, std::min(o.points_min, static_cast<std::uint32_t>(scaled)));
}

double volume_min_at(const FilterOptions& o, double range_m) {
  const double falloff = far_falloff(o.volume_full_range_m, range_m);
  if (falloff >= 1.0) return o.volume_min_m3;
  return std::max(o.volume_min_far_m3, o.volume_min_m3 * falloff);
}

RejectedBy apply_filters(const FilterOptions& o, const Cluster& c) {
  const std::uint32_t points = c.moments.points;
  if (points < points_min_at(o, c.range_m) || points > o.points_max) return RejectedBy::kPoints;
  if (c.volume_m3 < volume_min_at(o, c.range_m) || c.volume_m3 > o.volume_max_m3) {
    return RejectedBy::kVolume;
  }
  if (o.height_max_m > 0.0 && c.extent_world.z() > o.height_max_m) return RejectedBy::kVolume;
  if (c.thickness_ratio < o.thickness_ratio_min) return RejectedBy::kVolume;  // a flat patch
  if (!(c.normal_std > o.normal_std_min) || c.normal_std > o.normal_std_max) {
    return RejectedBy::kNormals;
  }
  if (c.mean_intensity < o.intensity_mean_min) return RejectedBy::kNormals;
  if (o.tall_height_m > 0.0 && c.extent_world.z() > o.tall_height_m &&
      c.normal_std < o.tall_normal_std_min) {
    return RejectedBy::kNormals;  // a smooth structure: door leaf, wall edge
  }
  return RejectedBy::kNone;
}

ClusterAnalyzer::ClusterAnalyzer(const LabelOptions& label, const FilterOptions& options)
    : options_(options),
      mode_(label.mode),
      axes_(label.max_clusters),
      obb_min_(label.max_clusters),
      obb_max_(label.max_clusters) {}

void ClusterAnalyzer::analyze(const RangeImage& image, const std::vector<std::int32_t>& labels,
                              std::span<const std::int32_t> labelled,
                              const std::vector<Eigen::Vector3f>& normals,
                              const std::vector<std::int32_t>& seeds, std::uint32_t count,
                              const Eigen::Isometry3f& world_from_lidar,
                              std::vector<Cluster>& clusters) {
  const int cols = image.cols;
  for (std::uint32_t i = 0; i < count; ++i) {
    clusters[i] = Cluster{};
    clusters[i].moments.seed_col = seeds[i];
  }
  // Over the listed pixels, not the image: labelled and unlabelled pixels alternate
  // irregularly, and a branch on it mispredicted in both passes.
  const std::int32_t* listed = labelled.data();
  const std::size_t count_labelled = labelled.size();
  // Pass 1: moments.
  for (std::size_t k = 0; k < count_labelled; ++k) {
    const int p = listed[k];
    const std::int32_t id = labels[p];
    ClusterMoments& m = clusters[id - 1].moments;
    const Eigen::Vector3f& x = image.xyz[p];
    const Eigen::Vector3d xd = x.cast<double>();
    ++m.points;
    m.sum += xd;
    m.outer.noalias() += xd * xd.transpose();
    m.intensity_sum += image.intensity[p];
    if (normals[p].squaredNorm() > 0.0F) {
      ++m.normals;
      m.normal_sum += normals[p].cast<double>();
    }
    m.lidar_min = m.lidar_min.cwiseMin(x);
    m.lidar_max = m.lidar_max.cwiseMax(x);
    const Eigen::Vector3f w = world_from_lidar * x;
    m.world_min = m.world_min.cwiseMin(w);
    m.world_max = m.world_max.cwiseMax(w);
    const int row = p / cols;
    int col = p - row * cols - m.seed_col;
    if (col > cols / 2) col -= cols;
    if (col < -cols / 2) col += cols;
    m.row_min = std::min(m.row_min, row);
    m.row_max = std::max(m.row_max, row);
    m.col_min = std::min(m.col_min, col);
    m.col_max = std::max(m.col_max, col);
  }
  // PCA axes from the covariance (fixed-size solver: no allocation).
  for (std::uint32_t i = 0; i < count; ++i) {
    Cluster& c = clusters[i];
    finish_statistics(world_from_lidar, c);
    const double n = c.moments.points;
    const Eigen::Vector3d mean = c.moments.sum / n;
    const Eigen::Matrix3d cov = c.moments.outer / n - mean * mean.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
    solver.computeDirect(cov);
    axes_[i] = solver.eigenvectors().cast<float>();
    const Eigen::Vector3d eigen = solver.eigenvalues().cwiseMax(0.0);  // ascending
    c.thickness_ratio = eigen(1) > 0.0 ? static_cast<float>(std::sqrt(eigen(0) / eigen(1))) : 0.0F;
    obb_min_[i] = Eigen::Vector3f(1e30F, 1e30F, 1e30F);
    obb_max_[i] = -obb_min_[i];
  }
  // Pass 2: extents of the points along their cluster's PCA axes.
  for (std::size_t k = 0; k < count_labelled; ++k) {
    const int p = listed[k];
    const std::int32_t id = labels[p];
    const Eigen::Vector3f local = axes_[id - 1].transpose() * image.xyz[p];
    obb_min_[id - 1] = obb_min_[id - 1].cwiseMin(local);
    obb_max_[id - 1] = obb_max_[id - 1].cwiseMax(local);
  }
  for (std::uint32_t i = 0; i < count; ++i) {
    Cluster& c = clusters[i];
    c.obb_extent = (obb_max_[i] - obb_min_[i]).cwiseMax(0.0F);
    const Eigen::Vector3f aabb = (c.moments.lidar_max - c.moments.lidar_min).cwiseMax(0.0F);
    c.volume_m3 = options_.volume_box == VolumeBox::kOriented ? c.obb_extent.prod() : aabb.prod();
    c.rejected_by =
        mode_ == SegmentationMode::kFull ? apply_filters(options_, c) : RejectedBy::kNone;
    c.passed = c.rejected_by == RejectedBy::kNone;
  }
}

}  // namespace sightline::perception
