#include "sightline/planner/observed_voxel_map.hpp"

#include <algorithm>
#include <cmath>

namespace sightline::planner {
namespace {

std::size_t next_pow2(std::size_t n) {
  std::size_t p = 1;
  while (p < n) p <<= 1;
  return p;
}

std::size_t hash_key(const VoxelKey& k) {
  // Large primes (Teschner et al. 2003 spatial hashing), mixed once more for low bits.
  std::uint64_t h = static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.x)) * 73856093ULL ^
                    static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.y)) * 19349663ULL ^
                    static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.z)) * 83492791ULL;
  h ^= h >> 29;
  h *= 0xBF58476D1CE4E5B9ULL;
  h ^= h >> 32;
  return static_cast<std::size_t>(h);
}

}  // namespace

ObservedVoxelMap::ObservedVoxelMap(const ObservedVoxelMapConfig& config) : config_(config) {
  config_.capacity = std::max<std::size_t>(config_.capacity, 8);
  config_.evict_fraction = std::clamp(config_.evict_fraction, 0.01, 1.0);
  inv_voxel_ = 1.0 / config_.voxel_size_m;
  // Load factor at most 0.5 keeps linear probing short.
  const std::size_t slots = next_pow2(config_.capacity * 2);
  mask_ = slots - 1;
  slots_.assign(slots, Slot{});
  spare_.assign(slots, Slot{});
  times_.assign(config_.capacity, 0.0);
}

VoxelKey ObservedVoxelMap::key_of(const Eigen::Vector3d& p) const {
  return {static_cast<std::int32_t>(std::floor(p.x() * inv_voxel_)),
          static_cast<std::int32_t>(std::floor(p.y() * inv_voxel_)),
          static_cast<std::int32_t>(std::floor(p.z() * inv_voxel_))};
}

Eigen::Vector3d ObservedVoxelMap::center_of(const VoxelKey& k) const {
  return {(k.x + 0.5) * config_.voxel_size_m, (k.y + 0.5) * config_.voxel_size_m,
          (k.z + 0.5) * config_.voxel_size_m};
}

std::size_t ObservedVoxelMap::slot_of(const VoxelKey& key) const {
  std::size_t i = hash_key(key) & mask_;
  while (slots_[i].used && !(slots_[i].key == key)) i = (i + 1) & mask_;
  return i;
}

void ObservedVoxelMap::mark(const VoxelKey& key, double t_s, double wide_range_m) {
  ++counters_.marks;
  const float wide = static_cast<float>(std::max(wide_range_m, 0.0));
  std::size_t i = slot_of(key);
  if (slots_[i].used) {
    slots_[i].t_s = std::max(slots_[i].t_s, t_s);
    slots_[i].wide_range_m = std::min(slots_[i].wide_range_m, wide);
    return;
  }
  if (size_ >= config_.capacity) {
    evict_oldest();
    i = slot_of(key);
  }
  slots_[i] = {key, wide, t_s, true};
  ++size_;
  ++counters_.inserts;
}

bool ObservedVoxelMap::observed(const VoxelKey& key) const {
  return slots_[slot_of(key)].used;
}

bool ObservedVoxelMap::observed_within(const VoxelKey& key, double max_wide_range_m) const {
  const Slot& s = slots_[slot_of(key)];
  return s.used && s.wide_range_m <= max_wide_range_m;
}

bool ObservedVoxelMap::last_observed_s(const VoxelKey& key, double& t_s) const {
  const Slot& s = slots_[slot_of(key)];
  if (!s.used) return false;
  t_s = s.t_s;
  return true;
}

void ObservedVoxelMap::evict_oldest() {
  // The age below which the oldest `evict_fraction` of voxels lie (nth_element: no allocation).
  std::size_t n = 0;
  for (const Slot& s : slots_) {
    if (s.used) times_[n++] = s.t_s;
  }
  const std::size_t evict = std::max<std::size_t>(
      1, static_cast<std::size_t>(static_cast<double>(n) * config_.evict_fraction));
  std::nth_element(times_.begin(), times_.begin() + static_cast<std::ptrdiff_t>(evict - 1),
                   times_.begin() + static_cast<std::ptrdiff_t>(n));
  const double threshold = times_[evict - 1];
  std::size_t older = 0;
  for (std::size_t i = 0; i < n; ++i) older += times_[i] < threshold ? 1 : 0;
  std::size_t ties = evict - older;  // voxels exactly at the threshold that go too
  // Rebuild into the spare table: deleting in place from a linear-probing table would need
  // tombstones or back-shifting; a rebuild is simpler and amortised over `evict` inserts.
  std::fill(spare_.begin(), spare_.end(), Slot{});
  std::swap(slots_, spare_);
  size_ = 0;
  for (const Slot& s : spare_) {
    if (!s.used) continue;
    if (s.t_s < threshold || (s.t_s == threshold && ties > 0)) {
      if (s.t_s == threshold) --ties;
      ++counters_.evictions;
      continue;
    }
    slots_[slot_of(s.key)] = s;
    ++size_;
  }
  ++counters_.eviction_passes;
}

void ObservedVoxelMap::mark_ray(const Eigen::Vector3d& origin, const Eigen::Vector3d& unit_dir,
                                double length_m, double t_s, double from_m, double magnification) {
  const double step = config_.voxel_size_m * 0.5;
  const double end = std::max(length_m, 0.0) + step;  // include the voxel the surface is in
  const double start = std::clamp(from_m, 0.0, end);
  // Integer steps with the end point itself last: accumulating `s += step` can overshoot
  // and miss the very voxel the surface lies in.
  const int steps = static_cast<int>(std::ceil((end - start) / step));
  VoxelKey last{INT32_MIN, INT32_MIN, INT32_MIN};
  for (int i = 0; i <= steps; ++i) {
    const double s = std::min(start + i * step, end);
    const VoxelKey k = key_of(origin + s * unit_dir);
    if (k == last) continue;
    mark(k, t_s, magnification > 0.0 ? s / magnification : 0.0);
    last = k;
  }
}

BoxCoverage ObservedVoxelMap::coverage(const Eigen::Vector3d& center,
                                       const Eigen::Vector3d& extent_m) const {
  constexpr int kMaxPerAxis = 32;
  BoxCoverage c;
  const Eigen::Vector3d lo = center - extent_m.cwiseAbs() * 0.5;
  const VoxelKey a = key_of(lo);
  const VoxelKey b = key_of(center + extent_m.cwiseAbs() * 0.5);
  const auto stride = [](std::int32_t from, std::int32_t to) {
    return std::max<std::int32_t>(1, (to - from + kMaxPerAxis) / kMaxPerAxis);
  };
  const std::int32_t sx = stride(a.x, b.x);
  const std::int32_t sy = stride(a.y, b.y);
  const std::int32_t sz = stride(a.z, b.z);
  for (std::int32_t x = a.x; x <= b.x; x += sx) {
    for (std::int32_t y = a.y; y <= b.y; y += sy) {
      for (std::int32_t z = a.z; z <= b.z; z += sz) {
        ++c.voxels;
        if (!observed({x, y, z})) ++c.unobserved;
      }
    }
  }
  return c;
}

BoxCoverage ObservedVoxelMap::visible_coverage(const Eigen::Vector3d& eye,
                                               const Eigen::Vector3d& center,
                                               const Eigen::Vector3d& extent_m,
                                               double max_wide_range_m) const {
  constexpr int kPerAxis = 6;  // 216 lines of sight at most
  constexpr int kMaxKeys = kPerAxis * kPerAxis * kPerAxis;
  VoxelKey keys[kMaxKeys];
  int count = 0;
  BoxCoverage c;
  const Eigen::Vector3d half = extent_m.cwiseAbs() * 0.5;
  const Eigen::Vector3d lo = center - half;
  const Eigen::Vector3d hi = center + half;
  // Sample half a voxel inside the box: a voxel that holds only a sliver of the object's edge
  // may be missed by every camera ray, and would then look unseen forever.
  const Eigen::Vector3d inset =
      half.cwiseMin(Eigen::Vector3d::Constant(config_.voxel_size_m)) * 0.5;
  const Eigen::Vector3d s_lo = lo + inset;
  const Eigen::Vector3d s_hi = hi - inset;
  for (int i = 0; i < kPerAxis; ++i) {
    for (int j = 0; j < kPerAxis; ++j) {
      for (int k = 0; k < kPerAxis; ++k) {
        const Eigen::Vector3d f(i / (kPerAxis - 1.0), j / (kPerAxis - 1.0), k / (kPerAxis - 1.0));
        const Eigen::Vector3d target = s_lo + (s_hi - s_lo).cwiseProduct(f);
        const Eigen::Vector3d d = (target - eye).normalized();
        // Entry of the line of sight into the box (slab method); the eye may be inside.
        double t0 = 0.0;
        for (int a = 0; a < 3; ++a) {
          if (std::abs(d[a]) < 1e-12) continue;
          const double ta = (lo[a] - eye[a]) / d[a];
          const double tb = (hi[a] - eye[a]) / d[a];
          t0 = std::max(t0, std::min(ta, tb));
        }
        const VoxelKey key = key_of(eye + (t0 + 0.25 * config_.voxel_size_m) * d);
        bool seen_before = false;
        for (int n = 0; n < count && !seen_before; ++n) seen_before = keys[n] == key;
        if (seen_before) continue;
        keys[count++] = key;
        ++c.voxels;
        if (!observed_within(key, max_wide_range_m)) ++c.unobserved;
      }
    }
  }
  return c;
}

void ObservedVoxelMap::clear() {
  std::fill(slots_.begin(), slots_.end(), Slot{});
  size_ = 0;
}

}  // namespace sightline::planner
