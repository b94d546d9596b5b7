#include "sightline/perception/frame_pipeline.hpp"

#include "sightline/perception/index_list.hpp"

namespace sightline::perception {

const char* to_string(Stage stage) {
  switch (stage) {
    case Stage::kTransform:
      return "transform";
    case Stage::kProjection:
      return "projection";
    case Stage::kFill:
      return "fill";
    case Stage::kSmooth:
      return "smooth";
    case Stage::kNormals:
      return "normals";
    case Stage::kGround:
      return "ground";
    case Stage::kLabel:
      return "label";
    case Stage::kFilter:
      return "filter";
    case Stage::kMerge:
      return "merge";
    case Stage::kPropose:
      return "propose";
  }
  return "unknown";
}

const char* to_string(SegmentationMode mode) {
  switch (mode) {
    case SegmentationMode::kDepth:
      return "depth";
    case SegmentationMode::kDepthIntensity:
      return "depth+intensity";
    case SegmentationMode::kFull:
      return "full";
  }
  return "full";
}

FramePipeline::FramePipeline(const PerceptionOptions& options)
    : options_(options),
      window_(options.accumulation),
      projector_(options.projection),
      image_(options.projection),
      filler_(options.projection, options.fill),
      smoother_(options.projection, options.smooth),
      normal_estimator_(options.projection, options.normals),
      normals_(image_.pixels(), Eigen::Vector3f::Zero()),
      ground_(options.projection, options.ground),
      labels_(image_.pixels(), label::kEmpty),
      labeler_(options.projection, options.label),
      labelled_(image_.pixels()),
      analyzer_(options.label, options.filter),
      clusters_(options.label.max_clusters),
      merger_(options.projection, options.label, options.merge),
      groups_(options.label.max_clusters),
      memory_(options.proposals),
      proposals_(options.label.max_clusters) {}

Admission FramePipeline::add_scan(const Scan& scan, const PoseBuffer& poses) {
  TimedPose pose;
  const Admission admission = window_.offer(scan, poses, pose);
  if (admission == Admission::kAdmitted || admission == Admission::kNotMoved) {
    frame_pose_ = pose;
    if (!have_frame_pose_ && admission == Admission::kAdmitted) {
      last_frame_time_s_ = pose.time_s;  // the first frame comes 1/f after the first scan
    }
    have_frame_pose_ = true;
  }
  return admission;
}

void FramePipeline::reset_track() {
  window_.clear();
  memory_.clear();
  have_frame_pose_ = false;
}

bool FramePipeline::frame_due() const {
  if (!have_frame_pose_ || window_.scans() == 0) return false;
  const double period = 1.0 / options_.accumulation.frame_rate_hz;
  return frame_pose_.time_s - last_frame_time_s_ >= period - 1e-6;
}

// Normals are needed only where the cluster statistics read them. The previous frame's are
// cleared first, so that normals() holds this frame's and zeros.
void FramePipeline::estimate_cluster_normals() {
  for (std::size_t k = 0; k < labelled_count_; ++k) normals_[labelled_[k]].setZero();
  labelled_count_ = list_indices_above(labels_.data(), image_.pixels(), 0, 0, labelled_.data());
  normal_estimator_.estimate_at(image_, labelled(), normals_);
}

void FramePipeline::run_filter() {
  analyzer_.analyze(image_, labels_, labelled(), normals_, labeler_.seed_cols(),
                    result_.labels.clusters, world_from_lidar_, clusters_);
}

void FramePipeline::run_propose() {
  proposal_count_ = 0;
  for (std::uint32_t g = 0; g < result_.groups; ++g) {
    if (gate_ != nullptr && !gate_->admits(groups_[g])) {
      ++result_.groups_not_admitted;
      continue;
    }
    if (!memory_.admit(groups_[g].center_world)) continue;
    Proposal& p = proposals_[proposal_count_++];
    p.id = next_proposal_id_++;
    p.time_s = result_.time_s;
    p.cluster = groups_[g];
  }
}

std::size_t FramePipeline::memory_bytes() const {
  const std::size_t clusters = options_.label.max_clusters;
  const std::size_t pixels = image_.pixels();
  return window_.memory_bytes() + image_.memory_bytes() + projector_.memory_bytes() +
         pixels * (sizeof(Eigen::Vector3f) + sizeof(std::int32_t)) +  // normals, labels
         ground_.memory_bytes() + smoother_.memory_bytes() +
         2 * pixels * sizeof(std::int32_t) +  // labeler component, labelled pixels
         analyzer_.memory_bytes() + clusters * (2 * sizeof(Cluster) + sizeof(Proposal) + 64) +
         options_.proposals.max_remembered * sizeof(Eigen::Vector3f);
}

}  // namespace sightline::perception
