#include "sightline/config/memory_estimate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>

#include "sightline/perception/frame_pipeline.hpp"
#include "sightline/planner/waypoint_queue.hpp"

namespace sightline::config {
namespace {

using namespace sightline::perception;

// Private sizes of the stages, as their constructors use them (a test compares the sum with
// FramePipeline::memory_bytes() and the allocations for several configurations).
constexpr std::size_t kProjectorKeyPadding = 16;      // projection.cpp kKeyPrefetch
constexpr std::size_t kProjectorStagedPoints = 1024;  // Projector::kStagedPixels
constexpr std::size_t kSmootherMaxRadius = 4;         // MaskedGaussianSmoother::kMaxRadius
constexpr std::size_t kVoxelSlotBytes = 32;           // ObservedVoxelMap::Slot

constexpr double kMiB = 1024.0 * 1024.0;

std::size_t pixels_of(const ProjectionOptions& p) {
  return static_cast<std::size_t>(p.rows) * static_cast<std::size_t>(p.cols);
}

// Range image, projector keys, normals, labels, the labeler's components and the frame's list
// of labelled pixels: every per-pixel buffer but the ground's.
std::size_t image_bytes(const PerceptionOptions& o) {
  const std::size_t pixels = pixels_of(o.projection);
  const std::size_t range_image =
      pixels * (2 * sizeof(float) + sizeof(Eigen::Vector3f) + sizeof(std::int32_t) + 1);
  const std::size_t projector = (pixels + kProjectorKeyPadding) * sizeof(std::uint64_t) +
                                pixels * sizeof(std::int32_t) +  // occupied pixels
                                kProjectorStagedPoints * (sizeof(CloudPoint) + 3 * sizeof(float));
  const std::size_t normals_labels = pixels * (sizeof(Eigen::Vector3f) + sizeof(std::int32_t));
  const std::size_t labeler_analyzer = 2 * pixels * sizeof(std::int32_t);
  return range_image + projector + normals_labels + labeler_analyzer;
}

std::size_t ground_bytes(const PerceptionOptions& o) {
  const std::size_t pixels = pixels_of(o.projection);
  const std::size_t cols = static_cast<std::size_t>(o.projection.cols);
  const std::size_t strip = GroundRemover::kStripColumns;
  const std::size_t stride = (cols + strip - 1) / strip * strip;
  const std::size_t ring_rows =
      static_cast<std::size_t>(
          std::clamp(o.ground.max_baseline_rows, 1, GroundRemover::kMaxBaselineRows)) +
      1;
  const std::size_t floats = 2 * pixels + 3 * stride + 3 * ring_rows * stride;
  const std::size_t ints = 2 * pixels + 2 * stride + 3 * cols;
  return floats * sizeof(float) + ints * sizeof(std::int32_t);
}

std::size_t smoother_bytes(const PerceptionOptions& o) {
  const std::size_t cols = static_cast<std::size_t>(o.projection.cols);
  const std::size_t radius =
      o.smooth.enabled
          ? std::min<std::size_t>(static_cast<std::size_t>(std::max(o.smooth.kernel_size / 2, 0)),
                                  kSmootherMaxRadius)
          : 0;
  const std::size_t ring = (2 * radius + 1) * cols;
  return sizeof(float) * 3 * (ring + cols + cols + 2 * radius);
}

std::size_t cluster_bytes(const PerceptionOptions& o) {
  const std::size_t clusters = o.label.max_clusters;
  const std::size_t analyzer_axes =
      clusters * (sizeof(Eigen::Matrix3f) + 2 * sizeof(Eigen::Vector3f));
  return analyzer_axes + clusters * (2 * sizeof(Cluster) + sizeof(Proposal) + 64);
}

// A DropOldestQueue of `capacity` keeps a ring of 2 * capacity slots (boost's spsc_queue
// allocates one more than its size).
std::size_t queue_bytes(std::uint32_t capacity, std::size_t slot_bytes) {
  const std::size_t c = std::max<std::size_t>(capacity, 1);
  return (2 * c + 1) * slot_bytes;
}

std::size_t voxel_map_bytes(const planner::ObservedVoxelMapConfig& m) {
  const std::size_t capacity = std::max<std::size_t>(m.capacity, 8);
  const std::size_t slots = std::bit_ceil(capacity * 2);
  return 2 * slots * kVoxelSlotBytes + capacity * sizeof(double);  // table, rebuild, ages
}

}  // namespace

std::size_t MemoryEstimate::total_bytes() const {
  std::size_t total = 0;
  for (const MemoryItem& i : items) total += i.bytes;
  return total;
}

std::size_t MemoryEstimate::bytes_of(const std::string& component_prefix) const {
  std::size_t total = 0;
  for (const MemoryItem& i : items) {
    if (i.component.compare(0, component_prefix.size(), component_prefix) == 0) total += i.bytes;
  }
  return total;
}

MemoryEstimate estimate_memory(const SightlineConfig& c) {
  const PerceptionOptions& p = c.perception;
  const ThreadsConfig& t = c.daemon.threads;
  const ScanAssemblerOptions& scan = c.sensor.stream.assembler;
  MemoryEstimate e;
  const std::string image = "perception.projection.rows, perception.projection.cols";
  const std::size_t scan_bytes = scan.max_points_per_scan * sizeof(LidarPoint) +
                                 scan.max_firings_per_scan * sizeof(ScanFiring);
  e.items = {
      {"perception.window",
       "perception.accumulation.window_scans, perception.accumulation.max_points_per_scan",
       static_cast<std::size_t>(p.accumulation.window_scans) * p.accumulation.max_points_per_scan *
           sizeof(CloudPoint)},
      {"perception.deskew_grid", "(fixed size)", DeskewGrid::memory_bytes()},
      {"perception.images", image, image_bytes(p)},
      {"perception.ground", image + ", perception.ground.max_baseline_rows", ground_bytes(p)},
      {"perception.smoothing", "perception.projection.cols, perception.images.smooth_kernel_size",
       smoother_bytes(p)},
      {"perception.clusters", "perception.labeling.max_clusters", cluster_bytes(p)},
      {"perception.proposal_memory", "perception.proposals.max_remembered",
       static_cast<std::size_t>(p.proposals.max_remembered) * sizeof(Eigen::Vector3f)},
      {"poses", "perception.accumulation.pose_capacity",
       static_cast<std::size_t>(std::max<std::uint32_t>(p.poses.capacity, 1)) * sizeof(TimedPose)},
      {"sensor.scan", "sensor.max_points_per_scan, sensor.max_firings_per_scan", scan_bytes},
      {"scan_pool", "threads.scan_buffers, sensor.max_points_per_scan, sensor.max_firings_per_scan",
       static_cast<std::size_t>(t.scan_buffers) * scan_bytes},
      {"depth_panoramas", image, 6 * pixels_of(p.projection) * sizeof(float)},
      {"queue.packets", "threads.packet_queue",
       queue_bytes(t.packet_queue, QueueSlotBytes::kPacket)},
      {"queue.poses", "threads.pose_queue", 2 * queue_bytes(t.pose_queue, QueueSlotBytes::kPose)},
      {"queue.records", "threads.output_queue",
       4 * queue_bytes(t.output_queue, QueueSlotBytes::kRecord)},
      {"queue.proposals", "threads.proposal_queue",
       queue_bytes(t.proposal_queue, QueueSlotBytes::kProposal)},
      {"planner.map", "planner.map.capacity", voxel_map_bytes(c.planner.map)},
      {"planner.queue", "planner.queue.capacity",
       std::max<std::size_t>(c.planner.queue.capacity, 1) * sizeof(planner::Waypoint)},
  };
  return e;
}

std::string describe_costliest(const MemoryEstimate& estimate, std::size_t count) {
  std::vector<MemoryItem> sorted = estimate.items;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const MemoryItem& a, const MemoryItem& b) { return a.bytes > b.bytes; });
  std::string out;
  for (std::size_t i = 0; i < std::min(count, sorted.size()); ++i) {
    out += fmt::format("{}{:.1f} MiB ({})", i ? ", " : "", sorted[i].bytes / kMiB, sorted[i].keys);
  }
  return out;
}

std::string render_memory(const MemoryEstimate& estimate, std::uint32_t budget_mib) {
  std::string out = "# preallocated memory (estimate; limits.memory_budget_mib refuses more):\n";
  for (const MemoryItem& i : estimate.items) {
    out += fmt::format("#   {:<27}{:>10.1f} MiB  {}\n", i.component, i.bytes / kMiB, i.keys);
  }
  out += fmt::format("#   {:<27}{:>10.1f} MiB  of a budget of {} MiB\n", "total",
                     estimate.total_bytes() / kMiB, budget_mib);
  return out;
}

}  // namespace sightline::config
