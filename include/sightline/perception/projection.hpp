#pragma once
// Spherical projection of a cloud (LiDAR frame) into a range image, keeping per pixel the
// NEAREST return (the reference implementation keeps the farthest by mistake).

#include <cstdint>
#include <span>
#include <vector>

#include "sightline/perception/accumulation_window.hpp"
#include "sightline/perception/cloud.hpp"
#include "sightline/perception/range_image.hpp"

namespace sightline::perception {

struct ProjectionCounters {
  std::uint32_t projected = 0;  // points that landed in a pixel
  std::uint32_t outside_elevation = 0;
  std::uint32_t outside_range = 0;
  std::uint32_t occupied_pixels = 0;
};

class Projector {
 public:
  explicit Projector(const ProjectionOptions& options);

  // The image is one this projector filled before (or a fresh one): empty pixels are cleared
  // only where that image had a range.
  // A cloud already in the LiDAR frame; `index` is the point's position in `cloud`.
  ProjectionCounters project(std::span<const CloudPoint> cloud, RangeImage& image);
  // The window transformed into the LiDAR frame of `frame_pose` and projected in one pass (no
  // intermediate cloud is written); `index` is the point's storage index in the window.
  ProjectionCounters project(const AccumulationWindow& window, const TimedPose& frame_pose,
                             RangeImage& image);

  // Pixel centre angles, for tests and the labeler's step angles.
  double row_step_rad() const { return row_step_rad_; }
  double col_step_rad() const { return col_step_rad_; }
  double elevation_of_row_rad(int row) const;
  double azimuth_of_col_rad(int col) const;  // clockwise from x
  std::size_t memory_bytes() const {
    return keys_.size() * sizeof(std::uint64_t) + occupied_.size() * sizeof(std::int32_t) +
           staged_.size() * sizeof(CloudPoint) + staged_xyz_.size() * sizeof(float);
  }

 private:
  struct Chunk;
  void begin(ProjectionCounters& counters);
  void scatter(const Chunk& chunk, int n, std::uint32_t first_index, ProjectionCounters& counters);
  template <bool kTransform>
  void gather(RangeImage& image, ProjectionCounters& counters, const CloudPoint* points,
              const WorldToLidar& transform);
  // The gather's staging block: 16 KiB of points and 12 KiB of their x, y, z, which stay in the
  // L1 cache between its passes.
  static constexpr std::size_t kStagedPixels = 1024;

  ProjectionOptions options_;
  double row_step_rad_ = 0.0;
  double col_step_rad_ = 0.0;
  float cols_per_rad_ = 0.0F;
  float rows_per_rad_ = 0.0F;
  float elevation_min_rad_ = 0.0F;
  std::size_t pixels_ = 0;
  // Per pixel: (range bits << 32 | point index), min wins; all ~0 (no point) between calls.
  // After the pixels, a little padding that only the scatter's prefetch addresses.
  std::vector<std::uint64_t> keys_;
  std::vector<std::int32_t> occupied_;  // the gather's list of occupied pixels
  std::vector<CloudPoint> staged_;      // the gather's block of winning points
  std::vector<float> staged_xyz_;       // ... and their x, y, z arrays in the LiDAR frame
};

}  // namespace sightline::perception
