#include "sightline/daemon/perception_stage.hpp"

#include <algorithm>
#include <cstring>

#include "sightline/daemon/monotonic_clock.hpp"

namespace sightline::daemon {

namespace {

std::array<double, 3> to_array(const Eigen::Vector3f& v) {
  return {v.x(), v.y(), v.z()};
}

}  // namespace

PerceptionStage::PerceptionStage(const perception::PerceptionOptions& options,
                                 PerceptionTunables* tunables)
    : pipeline_(std::make_unique<perception::FramePipeline>(options)),
      tunables_(tunables),
      poses_(options.poses) {}

void PerceptionStage::apply_new_tunables() {
  if (tunables_ == nullptr) return;
  const std::uint32_t version = tunables_->next.version();
  if (version == applied_version_) return;
  const std::optional<perception::PerceptionOptions> next = tunables_->next.load();
  if (!next) return;  // overlapped a store: next cycle
  pipeline_->retune(*next);
  applied_version_ = version;
  tunables_->applied_at_frame.store(frames_, std::memory_order_relaxed);
  tunables_->applied_version.store(version, std::memory_order_release);
}

void PerceptionStage::add_pose(const PoseSample& p) {
  perception::TimedPose pose;
  pose.time_s = p.t_s;
  pose.position = Eigen::Vector3d(p.x_m, p.y_m, p.z_m);
  pose.rotation = Eigen::Quaterniond(p.qw, p.qx, p.qy, p.qz);
  if (poses_.push(pose) != perception::PosePushStatus::kOk) ++rejected_poses_;
}

void PerceptionStage::add_scan(const Scan& scan, OutputSink&) {
  const perception::Admission a = pipeline_->add_scan(scan, poses_);
  if (a == perception::Admission::kNoPose) ++rejected_scans_;
}

bool PerceptionStage::run_frame_if_due(OutputSink& out) {
  apply_new_tunables();  // between frames: the previous one is done, the next not started
  if (!pipeline_->frame_due()) return false;
  const std::int64_t start = monotonic_ns();
  const perception::FrameResult& r = pipeline_->process_frame([this](perception::Stage stage,
                                                                     auto&& run) {
    const std::int64_t t0 = monotonic_ns();
    run();
    stage_ms_[static_cast<std::size_t>(stage)].add(static_cast<float>(monotonic_ns() - t0) * 1e-6F);
  });
  const float total = static_cast<float>(monotonic_ns() - start) * 1e-6F;
  total_ms_.add(total);
  ++frames_;

  record_.kind = OutputKind::kFrame;
  record_.frame.frame = r.frame;
  record_.frame.time_s = r.time_s;
  record_.frame.window_points = static_cast<std::uint32_t>(r.window_points);
  record_.frame.clusters = static_cast<std::uint32_t>(r.clusters.size());
  record_.frame.proposals = static_cast<std::uint32_t>(r.proposals.size());
  record_.frame.total_ms = total;
  out.emit(record_);
  for (const perception::Proposal& p : r.proposals) {
    record_.kind = OutputKind::kProposal;
    ProposalRecord& q = record_.proposal;
    q.id = p.id;
    q.time_s = p.time_s;
    q.center_world = to_array(p.cluster.center_world);
    q.center_lidar = to_array(p.cluster.center_lidar);
    q.extent = to_array(p.cluster.extent_world);
    q.points = p.cluster.moments.points;
    q.mean_intensity = p.cluster.mean_intensity;
    q.normal_std = p.cluster.normal_std;
    q.range_m = p.cluster.range_m;
    out.emit(record_);
    ++proposals_;
  }
  return true;
}

void PerceptionStage::percentiles(const Ring& ring, float& p50, float& p99) {
  if (ring.size == 0) {
    p50 = p99 = 0.0F;
    return;
  }
  std::array<float, kWindow> v{};
  std::copy_n(ring.ms.begin(), ring.size, v.begin());
  const auto n = static_cast<std::size_t>(ring.size);
  auto at = [&](double q) {
    const auto k = static_cast<std::size_t>(q * static_cast<double>(n - 1) + 0.5);
    std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.begin() + static_cast<long>(n));
    return v[k];
  };
  p50 = at(0.50);
  p99 = at(0.99);
}

void PerceptionStage::latency(StageLatency& out) const {
  out.count = std::min(perception::kStageCount, kMaxStages);
  for (int i = 0; i < out.count; ++i) {
    const char* n = perception::to_string(static_cast<perception::Stage>(i));
    std::strncpy(out.names[static_cast<std::size_t>(i)].data(), n, 15);
    out.names[static_cast<std::size_t>(i)][15] = '\0';
    percentiles(stage_ms_[static_cast<std::size_t>(i)], out.p50_ms[static_cast<std::size_t>(i)],
                out.p99_ms[static_cast<std::size_t>(i)]);
  }
  percentiles(total_ms_, out.total_p50_ms, out.total_p99_ms);
}

}  // namespace sightline::daemon
