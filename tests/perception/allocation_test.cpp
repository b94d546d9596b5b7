// After warm-up the perception loop (scan admission with deskew, and whole frames) allocates
// nothing: every global allocation in this binary is counted.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "sightline/perception/frame_pipeline.hpp"
#include "sightline/perception/synthetic_tunnel.hpp"

namespace {
std::atomic<std::size_t> g_allocations{0};
}

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace sightline::perception {
namespace {

TEST(PerceptionAllocations, ScansAndFramesAllocateNothingAfterWarmUp) {
  SyntheticTunnelOptions tunnel;
  tunnel.scans = 30;
  const SyntheticCapture capture = generate_synthetic_tunnel(tunnel);
  PerceptionOptions options;
  PoseBuffer poses(options.poses);
  for (const TimedPose& p : capture.poses) ASSERT_EQ(poses.push(p), PosePushStatus::kOk);
  FramePipeline pipeline(options);
  for (int s = 0; s < 10; ++s) pipeline.add_scan(capture.scans[s], poses);
  pipeline.process_frame();  // warm-up

  const std::size_t before = g_allocations.load();
  std::size_t admitted = 0;
  std::size_t proposals = 0;
  for (int s = 10; s < 30; ++s) {
    admitted += pipeline.add_scan(capture.scans[s], poses) == Admission::kAdmitted;
    proposals += pipeline.process_frame().proposals.size();
  }
  const std::size_t during = g_allocations.load() - before;
  EXPECT_EQ(admitted, 20U);
  EXPECT_GT(proposals, 0U);  // the frames did real work
  EXPECT_EQ(during, 0U);
}

}  // namespace
}  // namespace sightline::perception
