#include "sightline/mission/depth_panorama.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace sightline::mission {

namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;
}

DepthPanorama::DepthPanorama(const perception::ProjectionOptions& p)
    : projection(p), range(static_cast<std::size_t>(p.rows) * static_cast<std::size_t>(p.cols)) {}

void DepthPanorama::assign(const perception::RangeImage& image, const perception::TimedPose& p,
                           std::uint64_t f) {
  std::copy_n(image.range.begin(), std::min(range.size(), image.range.size()), range.begin());
  pose = p;
  frame = f;
  valid = true;
}

std::size_t DepthPanorama::pixel_of(double elevation, double azimuth) const {
  const double e0 = projection.elevation_min_deg * kDegToRad;
  const double span = (projection.elevation_max_deg - projection.elevation_min_deg) * kDegToRad;
  const double row_f = (elevation - e0) / span * projection.rows;
  if (!(row_f >= 0.0) || row_f >= projection.rows) return kOutside;
  if (azimuth < 0.0) azimuth += 2.0 * std::numbers::pi;
  int col = static_cast<int>(azimuth / (2.0 * std::numbers::pi) * projection.cols);
  if (col >= projection.cols) col -= projection.cols;
  return static_cast<std::size_t>(static_cast<int>(row_f) * projection.cols + col);
}

double DepthPanorama::depth_along(const Eigen::Vector3d& eye_world,
                                  const Eigen::Vector3d& dir_world) const {
  constexpr double kNone = std::numeric_limits<double>::infinity();
  if (!valid) return kNone;
  const Eigen::Matrix3d R_lidar_world = pose.rotation.toRotationMatrix().transpose();
  const Eigen::Vector3d dir = R_lidar_world * dir_world;
  const std::size_t pixel =
      pixel_of(std::asin(std::clamp(dir.z(), -1.0, 1.0)), std::atan2(-dir.y(), dir.x()));
  if (pixel == kOutside) return kNone;
  const float r = range[pixel];
  if (!(r > 0.0F)) return kNone;
  // The pixel's point, back in the world, and its distance from the eye.
  const Eigen::Vector3d point_world = pose.position + dir_world * static_cast<double>(r);
  return (point_world - eye_world).norm();
}

double DepthPanorama::hit_along(const Eigen::Vector3d& eye_world, const Eigen::Vector3d& dir_world,
                                double max_range_m) const {
  constexpr double kNone = std::numeric_limits<double>::infinity();
  constexpr double kFirst = 0.3;  // m: nearer, the range image holds nothing
  constexpr double kGrowth = 0.005;
  if (!valid) return kNone;
  const Eigen::Matrix3d R_lidar_world = pose.rotation.toRotationMatrix().transpose();
  const Eigen::Vector3d eye = R_lidar_world * (eye_world - pose.position);
  const Eigen::Vector3d dir = R_lidar_world * dir_world;
  for (double s = kFirst; s <= max_range_m; s += std::max(0.01, kGrowth * s)) {
    const Eigen::Vector3d q = eye + dir * s;  // in the LiDAR frame
    const std::size_t pixel =
        pixel_of(std::atan2(q.z(), std::hypot(q.x(), q.y())), std::atan2(-q.y(), q.x()));
    if (pixel == kOutside) continue;
    const float r = range[pixel];
    const double d = q.norm();
    if (!(r > 0.0F) || d < r) continue;
    // Back to where the ray met that range: |q| grows by (q . dir) / |q| per metre along it.
    const double rate = q.dot(dir) / d;
    const double back = rate > 1e-3 ? (d - r) / rate : 0.0;
    return std::max(kFirst, s - std::min(back, std::max(0.01, kGrowth * s)));
  }
  return kNone;
}

DepthExchange::DepthExchange(const perception::ProjectionOptions& projection)
    : buffers_(3, DepthPanorama(projection)) {}

void DepthExchange::publish() {
  const std::uint32_t old = middle_.exchange(back_ | kFresh, std::memory_order_acq_rel);
  back_ = old & ~kFresh;
}

const DepthPanorama& DepthExchange::newest() {
  if ((middle_.load(std::memory_order_acquire) & kFresh) != 0) {
    const std::uint32_t old = middle_.exchange(front_, std::memory_order_acq_rel);
    front_ = old & ~kFresh;
  }
  return buffers_[front_];
}

}  // namespace sightline::mission
