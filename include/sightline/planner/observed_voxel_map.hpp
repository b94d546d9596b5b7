#pragma once
// Which parts of the world the camera has already looked at: a fixed-capacity hash of world
// voxels, each holding the time it was last observed (presence = observed) and how finely the
// best view of it resolved it (see `wide_range_m`). The paper used
// Voxblox; a flat open-addressing table is enough here, allocates only at construction and
// evicts the oldest entries by age when full, counting what it evicts.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace sightline::planner {

struct VoxelKey {
  std::int32_t x = 0;
  std::int32_t y = 0;
  std::int32_t z = 0;
  bool operator==(const VoxelKey&) const = default;
};

struct ObservedVoxelMapConfig {
  double voxel_size_m = 0.2;
  std::size_t capacity = 1 << 18;  // voxels held before age eviction
  double evict_fraction = 0.125;   // share of the oldest voxels dropped per eviction pass
};

struct VoxelMapCounters {
  std::uint64_t marks = 0;      // mark() calls
  std::uint64_t inserts = 0;    // new voxels
  std::uint64_t evictions = 0;  // voxels dropped by age
  std::uint64_t eviction_passes = 0;
};

struct BoxCoverage {
  int voxels = 0;  // voxels sampled in the box
  int unobserved = 0;
};

class ObservedVoxelMap {
 public:
  explicit ObservedVoxelMap(const ObservedVoxelMapConfig& config);

  VoxelKey key_of(const Eigen::Vector3d& p_world) const;
  Eigen::Vector3d center_of(const VoxelKey& key) const;

  // Marks a voxel observed at `t_s` (keeps the latest time) by a view that resolved it like a
  // widest-zoom view from `wide_range_m` would (range / magnification: the same pixels on
  // target; keeps the finest, i.e. smallest). Evicts by age when full.
  void mark(const VoxelKey& key, double t_s, double wide_range_m = 0.0);
  bool observed(const VoxelKey& key) const;
  // Observed by a view at least as fine as a widest-zoom view from `max_wide_range_m`.
  bool observed_within(const VoxelKey& key, double max_wide_range_m) const;
  // False if never observed (or evicted).
  bool last_observed_s(const VoxelKey& key, double& t_s) const;

  // Marks the voxels along a ray from `origin` between `from_m` and `length_m` (the surface
  // voxel at `length_m` included). A voxel at distance s is resolved as from s / magnification.
  void mark_ray(const Eigen::Vector3d& origin, const Eigen::Vector3d& unit_dir, double length_m,
                double t_s, double from_m = 0.0, double magnification = 0.0);

  // Voxels of the axis-aligned box (centre, full extent), at most 32 samples per axis.
  BoxCoverage coverage(const Eigen::Vector3d& center, const Eigen::Vector3d& extent_m) const;
  // The box's voxels a camera at `eye` can see: for a lattice of points in the box, the first
  // voxel inside the box along the line of sight (distinct voxels counted once). The camera
  // marks surfaces, never the inside of an object, so this is what "seen" can mean. A voxel
  // counts as seen only if a view resolved it at least as finely as `max_wide_range_m` says
  // (observed_within): a small object needs a finer view than a large one.
  BoxCoverage visible_coverage(const Eigen::Vector3d& eye, const Eigen::Vector3d& center,
                               const Eigen::Vector3d& extent_m,
                               double max_wide_range_m = kAnyResolution) const;
  static constexpr double kAnyResolution = 1e300;

  std::size_t size() const { return size_; }
  std::size_t capacity() const { return config_.capacity; }
  double voxel_size_m() const { return config_.voxel_size_m; }
  const VoxelMapCounters& counters() const { return counters_; }
  void clear();

 private:
  struct Slot {
    VoxelKey key;
    float wide_range_m = 0.0F;  // finest view so far (fits the padding after the key)
    double t_s = 0.0;
    bool used = false;
  };
  std::size_t slot_of(const VoxelKey& key) const;  // index of key or of the empty slot to use
  void evict_oldest();

  ObservedVoxelMapConfig config_;
  double inv_voxel_ = 5.0;
  std::size_t mask_ = 0;
  std::size_t size_ = 0;
  std::vector<Slot> slots_;
  std::vector<Slot> spare_;    // rebuild target of an eviction pass
  std::vector<double> times_;  // scratch for the age threshold
  VoxelMapCounters counters_;
};

}  // namespace sightline::planner
