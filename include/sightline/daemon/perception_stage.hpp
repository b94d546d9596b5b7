#pragma once
// The perception FramePipeline behind the loop's FrameStage seam: poses from the odometry queue
// go into a fixed-capacity PoseBuffer, scans into the accumulation window, and at f Hz (sensor
// time) a frame runs with every stage timed; its summary and the new unique proposals go to the
// output queue. Runs on the real-time thread: all buffers are sized at construction.

#include <array>
#include <cstdint>
#include <memory>

#include "sightline/daemon/frame_stage.hpp"
#include "sightline/perception/frame_pipeline.hpp"
#include "sightline/perception/pose_buffer.hpp"

namespace sightline::daemon {

class PerceptionStage : public FrameStage {
 public:
  explicit PerceptionStage(const perception::PerceptionOptions& options);

  std::string_view name() const override { return "perception"; }
  void add_pose(const PoseSample& pose) override;
  void add_scan(const Scan& scan, OutputSink& out) override;
  bool run_frame_if_due(OutputSink& out) override;
  std::uint64_t frames() const override { return frames_; }
  std::uint64_t proposals() const override { return proposals_; }
  std::uint64_t rejected_scans() const override { return rejected_scans_; }
  void latency(StageLatency& out) const override;

  std::uint64_t rejected_poses() const { return rejected_poses_; }
  std::size_t memory_bytes() const { return pipeline_->memory_bytes(); }

 private:
  static constexpr int kWindow = 64;  // frames the latency percentiles cover
  struct Ring {
    std::array<float, kWindow> ms{};
    int size = 0;
    int next = 0;
    void add(float v) {
      ms[static_cast<std::size_t>(next)] = v;
      next = (next + 1) % kWindow;
      if (size < kWindow) ++size;
    }
  };
  static void percentiles(const Ring& ring, float& p50, float& p99);

  std::unique_ptr<perception::FramePipeline> pipeline_;
  perception::PoseBuffer poses_;
  std::array<Ring, perception::kStageCount> stage_ms_{};
  Ring total_ms_;
  OutputRecord record_;
  std::uint64_t frames_ = 0;
  std::uint64_t proposals_ = 0;
  std::uint64_t rejected_scans_ = 0;
  std::uint64_t rejected_poses_ = 0;
};

}  // namespace sightline::daemon
