#pragma once
// The whole perception frame: accumulation window -> LiDAR-frame cloud -> range image -> fill
// -> smoothing -> normals -> ground -> labels -> cluster filters -> merging -> unique
// proposals. Owns every buffer, all sized at construction from PerceptionOptions; a frame
// allocates nothing. Core code has no clock: process_frame() hands each stage to a caller's
// runner (e.g. a timer) as run(Stage, fn).

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "sightline/perception/accumulation_window.hpp"
#include "sightline/perception/cloud.hpp"
#include "sightline/perception/cluster_analyzer.hpp"
#include "sightline/perception/ground_remover.hpp"
#include "sightline/perception/image_filters.hpp"
#include "sightline/perception/image_labeler.hpp"
#include "sightline/perception/perception_options.hpp"
#include "sightline/perception/pose_buffer.hpp"
#include "sightline/perception/projection.hpp"
#include "sightline/perception/proposals.hpp"

namespace sightline::perception {

enum class Stage : std::uint8_t {
  kTransform,
  kProjection,
  kFill,
  kSmooth,
  kNormals,
  kGround,
  kLabel,
  kFilter,
  kMerge,
  kPropose,
};
inline constexpr int kStageCount = 10;
const char* to_string(Stage stage);

// Decides whether a merged group is worth proposing now (e.g. the camera head can point at it).
// One that is not is neither proposed nor remembered, so it is proposed once it comes in reach.
class ProposalGate {
 public:
  virtual ~ProposalGate() = default;
  virtual bool admits(const Cluster& group) const = 0;
};

struct Proposal {
  std::uint64_t id = 0;
  double time_s = 0.0;
  Cluster cluster;  // merged group
};

struct FrameResult {
  std::uint64_t frame = 0;  // 0-based
  double time_s = 0.0;      // time of the LiDAR frame the window was transformed into
  TimedPose pose;
  std::size_t window_points = 0;
  ProjectionCounters projection;
  std::uint32_t filled_pixels = 0;
  std::uint32_t ground_pixels = 0;
  LabelCounters labels;
  std::uint32_t groups = 0;
  std::uint32_t groups_not_admitted = 0;  // turned away by the proposal gate
  std::span<const Cluster> clusters;      // every cluster of the frame, passed or not
  std::span<const Proposal> proposals;    // the unique proposals new in this frame
};

class FramePipeline {
 public:
  explicit FramePipeline(const PerceptionOptions& options);

  // Offers a scan to the window (the pose buffer must cover it). Remembers the pose of the
  // newest scan with odometry: the next frame is expressed in that LiDAR frame.
  Admission add_scan(const Scan& scan, const PoseBuffer& poses);
  // A frame is due once 1/f has passed since the previous one (or the first admitted scan).
  bool frame_due() const;
  // Between frames: takes the tunable part of `options` (perception/tunables.hpp) and keeps
  // everything that sized a buffer. Allocation-free; the window and proposal memory are kept.
  void retune(const PerceptionOptions& options);
  // Odometry relocalised (pose_gate.hpp): the window's scans and the remembered proposals are in
  // the old world frame. Empties both and starts frame timing afresh; proposal ids go on.
  void reset_track();
  // Groups the gate does not admit are not proposed (null: every unique group is).
  void set_proposal_gate(const ProposalGate* gate) { gate_ = gate; }

  template <class Runner>
  const FrameResult& process_frame(Runner&& run);
  const FrameResult& process_frame() {
    return process_frame([](Stage, auto&& stage) { stage(); });
  }

  const PerceptionOptions& options() const { return options_; }
  const AccumulationWindow& window() const { return window_; }
  const RangeImage& image() const { return image_; }
  // The normals of the last frame's cluster pixels (labels above 0); zero elsewhere. The whole
  // image's normals: NormalEstimator::estimate.
  const std::vector<Eigen::Vector3f>& normals() const { return normals_; }
  const std::vector<std::int32_t>& labels() const { return labels_; }
  const Projector& projector() const { return projector_; }
  const GroundRemover& ground() const { return ground_; }
  // Bytes of every buffer the pipeline preallocated (printed at start-up).
  std::size_t memory_bytes() const;

 private:
  void estimate_cluster_normals();
  std::span<const std::int32_t> labelled() const { return {labelled_.data(), labelled_count_}; }
  void run_filter();
  void run_propose();

  PerceptionOptions options_;
  AccumulationWindow window_;
  Projector projector_;
  RangeImage image_;
  RowFiller filler_;
  MaskedGaussianSmoother smoother_;
  NormalEstimator normal_estimator_;
  std::vector<Eigen::Vector3f> normals_;
  GroundRemover ground_;
  std::vector<std::int32_t> labels_;
  ImageLabeler labeler_;
  std::vector<std::int32_t>
      labelled_;  // the cluster pixels in image order, labelled_count_ of them
  std::size_t labelled_count_ = 0;
  ClusterAnalyzer analyzer_;
  std::vector<Cluster> clusters_;
  ClusterMerger merger_;
  std::vector<Cluster> groups_;
  ProposalMemory memory_;
  std::vector<Proposal> proposals_;
  std::uint32_t proposal_count_ = 0;
  const ProposalGate* gate_ = nullptr;
  std::uint64_t next_proposal_id_ = 0;

  bool have_frame_pose_ = false;
  TimedPose frame_pose_;
  double last_frame_time_s_ = 0.0;
  bool have_last_frame_ = false;
  std::uint64_t frames_ = 0;
  FrameResult result_;
  Eigen::Isometry3f world_from_lidar_ = Eigen::Isometry3f::Identity();
};

template <class Runner>
const FrameResult& FramePipeline::process_frame(Runner&& run) {
  result_ = FrameResult{};
  result_.frame = frames_++;
  result_.time_s = frame_pose_.time_s;
  result_.pose = frame_pose_;
  last_frame_time_s_ = frame_pose_.time_s;
  have_last_frame_ = true;
  world_from_lidar_ = frame_pose_.isometry().cast<float>();
  const Eigen::Vector3f up =
      (frame_pose_.rotation.conjugate() * Eigen::Vector3d::UnitZ()).cast<float>();

  // The window's transform into the LiDAR frame is fused into the projection (each point is
  // transformed and binned in one pass, no intermediate cloud); the transform stage only counts.
  run(Stage::kTransform, [&] { result_.window_points = window_.points(); });
  run(Stage::kProjection,
      [&] { result_.projection = projector_.project(window_, frame_pose_, image_); });
  run(Stage::kFill, [&] { result_.filled_pixels = filler_.fill(image_); });
  run(Stage::kSmooth, [&] { smoother_.smooth(image_); });
  run(Stage::kGround, [&] { result_.ground_pixels = ground_.remove(image_, up, labels_); });
  run(Stage::kLabel, [&] { result_.labels = labeler_.label(image_, labels_); });
  run(Stage::kNormals, [&] { estimate_cluster_normals(); });
  run(Stage::kFilter, [&] { run_filter(); });
  run(Stage::kMerge, [&] {
    result_.groups = merger_.merge(clusters_, result_.labels.clusters, world_from_lidar_, groups_);
  });
  run(Stage::kPropose, [&] { run_propose(); });
  result_.clusters = std::span<const Cluster>(clusters_.data(), result_.labels.clusters);
  result_.proposals = std::span<const Proposal>(proposals_.data(), proposal_count_);
  return result_;
}

}  // namespace sightline::perception
