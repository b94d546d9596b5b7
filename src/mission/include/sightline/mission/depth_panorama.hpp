#pragma once
// What the LiDAR saw at the last frame, as ranges on the frame's range-image grid, with the
// frame's pose: the depth a camera view is marked observed up to, and the range an artifact
// report takes along a detection's bearing. The perception stage publishes one per frame; the
// head and detector stages read the newest. Handed over through a triple buffer: one writer and
// one reader, neither ever waits, no allocation after construction.

#include <Eigen/Geometry>
#include <atomic>
#include <cstdint>
#include <vector>

#include "sightline/perception/perception_options.hpp"
#include "sightline/perception/pose.hpp"
#include "sightline/perception/range_image.hpp"

namespace sightline::mission {

struct DepthPanorama {
  explicit DepthPanorama(const perception::ProjectionOptions& projection);

  // Copies the ranges of `image` (a frame's, in the LiDAR frame at `pose`).
  void assign(const perception::RangeImage& image, const perception::TimedPose& pose,
              std::uint64_t frame);
  // Distance from `eye_world` to the LiDAR surface along the world unit direction `dir_world`:
  // the pixel the direction falls in, seen from the LiDAR origin (the cameras sit centimetres
  // from it), and the distance from the eye to that pixel's point. Infinity where the LiDAR saw
  // nothing or before the first frame.
  double depth_along(const Eigen::Vector3d& eye_world, const Eigen::Vector3d& dir_world) const;
  // Distance from `eye_world` along the world unit direction `dir_world` to the first surface
  // the LiDAR saw from its own origin: the ray is marched outward (steps of 0.5 % of the
  // distance, from 0.3 m to `max_range_m`) until a point lies at or behind the range of the
  // panorama pixel it falls in. Unlike depth_along it holds when the eye is metres from where
  // the LiDAR was (the robot walks on between the frame and the capture). Infinity where
  // nothing was hit.
  double hit_along(const Eigen::Vector3d& eye_world, const Eigen::Vector3d& dir_world,
                   double max_range_m) const;

  // The range-image pixel of a LiDAR-frame direction (elevation, azimuth clockwise from x, as
  // the Velodyne counts; both rad), or kOutside above or below the image.
  static constexpr std::size_t kOutside = ~std::size_t{0};
  std::size_t pixel_of(double elevation, double azimuth) const;

  perception::ProjectionOptions projection;
  perception::TimedPose pose;
  std::uint64_t frame = 0;
  bool valid = false;
  std::vector<float> range;  // rows x cols, 0 = no return
};

// One writer (the perception stage) publishes, one reader takes the newest. Three panoramas:
// the writer fills its back buffer and swaps it with the middle one; the reader swaps its front
// buffer with the middle one when a newer one is there.
class DepthExchange {
 public:
  explicit DepthExchange(const perception::ProjectionOptions& projection);

  // Writer: the buffer to fill, then publish() it.
  DepthPanorama& back() { return buffers_[back_]; }
  void publish();
  // Reader: the newest published panorama (it stays valid until the reader's next call).
  const DepthPanorama& newest();

 private:
  static constexpr std::uint32_t kFresh = 4;  // bit set in middle_ when unread
  std::vector<DepthPanorama> buffers_;
  std::uint32_t back_ = 0;   // writer-owned
  std::uint32_t front_ = 2;  // reader-owned
  std::atomic<std::uint32_t> middle_{1};
};

}  // namespace sightline::mission
