// The real-time loop's cycles allocate nothing once warmed up: every global allocation in this
// binary is counted while real VLP-16 packets (the capture cycled with its timestamps moved on)
// flow through the packet queue, the loop, and the output queue.
#include <gtest/gtest.h>

#include <cstring>

#include "sightline/daemon/perception_stage.hpp"
#include "sightline/daemon/realtime_loop.hpp"
#include "sightline/velodyne/packet_layout.hpp"
#include "support/allocation_counter.hpp"
#include "support/real_capture.hpp"

namespace sightline::daemon {
namespace {

constexpr std::uint32_t kCapturePackets = 84;
// The capture's span on the sensor clock [us]: 84 packets at the 1327 us packet period. Each pass
// over it is moved on by this plus 1 us, so that passes follow one another without overlap.
constexpr std::uint32_t kSpanUs = kCapturePackets * 1327;
constexpr double kSpanS = (kSpanUs + 1) * 1e-6;

// Packet `index` of the capture as seen in pass `pass`: its sensor timestamp and host time moved
// on by `pass` spans.
template <class Packet>
void load_pass(PacketSlot& slot, const Packet& packet, int pass, std::uint32_t index) {
  const auto& payload = packet.payload;
  std::memcpy(slot.bytes.data(), payload.data(), payload.size());
  std::uint8_t* stamp = slot.bytes.data() + velodyne_layout::kTimestampOffset;
  velodyne_layout::store_u32le(
      stamp, velodyne_layout::load_u32le(stamp) + static_cast<std::uint32_t>(pass) * (kSpanUs + 1));
  slot.size = static_cast<std::uint16_t>(payload.size());
  slot.dst_port = 2368;
  slot.index = static_cast<std::uint32_t>(pass) * kCapturePackets + index;
  slot.time_s = packet.host_time_s + pass * kSpanS;
}

TEST(RealTimeLoopAllocations, SteadyStateCyclesAllocateNothing) {
  const auto packets =
      test::data_packets(test::read_ethernet_udp(test::real_capture_path("velodyne_vlp16.pcap")));
  ASSERT_EQ(packets.size(), 84U);
  auto packet_q = std::make_unique<DropOldestQueue<PacketSlot>>(256);
  auto pose_q = std::make_unique<DropOldestQueue<PoseSample>>(64);
  auto out_q = std::make_unique<DropOldestQueue<OutputRecord>>(64);
  auto shared = std::make_unique<LoopShared>();
  LoopOptions options;
  auto loop = std::make_unique<RealTimeLoop>(options, LoopQueues{*packet_q, *pose_q, *out_q},
                                             nullptr, *shared);
  auto slot = std::make_unique<PacketSlot>();
  std::size_t scans = 0;
  const auto feed = [&](int pass) {
    for (std::uint32_t i = 0; i < packets.size(); ++i) {
      load_pass(*slot, packets[i], pass, i);
      packet_q->push(*slot);
      if (i % 8 == 7) {  // a cycle every 8 packets, as at a ~10 ms period
        loop->cycle();
        while (out_q->consume_one([&](const OutputRecord& r) {
          if (r.kind == OutputKind::kScan) ++scans;
        })) {
        }
      }
    }
  };
  feed(0);
  feed(1);
  const std::size_t before = test::allocation_count();
  for (int pass = 2; pass <= 30; ++pass) feed(pass);
  const std::size_t after = test::allocation_count();
  EXPECT_EQ(after - before, 0U) << "allocations in steady-state real-time loop cycles";
  EXPECT_GE(scans, 25U);
  EXPECT_EQ(packet_q->counters().drops(), 0U);
  EXPECT_TRUE(shared->first_packet.load());
}

// The same with the perception FramePipeline wired in: poses arrive through the pose queue,
// scans enter the window, and 2 Hz frames (sensor time) run inside loop cycles. Half-way, a
// SIGHUP's new tunables (every component made speckle) reach the loop through the seqlock and
// are applied between frames, without an allocation either.
TEST(RealTimeLoopAllocations, CyclesWithThePerceptionStageAllocateNothing) {
  const auto packets =
      test::data_packets(test::read_ethernet_udp(test::real_capture_path("velodyne_vlp16.pcap")));
  auto packet_q = std::make_unique<DropOldestQueue<PacketSlot>>(256);
  auto pose_q = std::make_unique<DropOldestQueue<PoseSample>>(256);
  auto out_q = std::make_unique<DropOldestQueue<OutputRecord>>(256);
  auto shared = std::make_unique<LoopShared>();
  auto tunables = std::make_unique<PerceptionTunables>();
  auto stage = std::make_unique<PerceptionStage>(perception::PerceptionOptions{}, tunables.get());
  auto loop = std::make_unique<RealTimeLoop>(LoopOptions{}, LoopQueues{*packet_q, *pose_q, *out_q},
                                             stage.get(), *shared);
  auto slot = std::make_unique<PacketSlot>();
  // Scan times are the sensor's clock, not the capture's: poses start once the first scan
  // showed where that clock is.
  double t0 = 0.0;
  bool have_t0 = false;
  double next_pose_t = 0.0;
  std::size_t frames = 0;
  std::uint64_t clusters_before_reload = 0;
  std::uint64_t clusters_after_reload = 0;
  std::size_t frames_after_reload = 0;
  const auto feed = [&](int pass) {
    // Poses (a slow walk along x) up to the end of this pass plus a margin.
    while (have_t0 && next_pose_t < t0 + (pass + 1) * kSpanS + 0.2) {
      PoseSample p;
      p.t_s = next_pose_t;
      p.x_m = 0.5 * (next_pose_t - t0);
      pose_q->push(p);
      next_pose_t += 0.01;
    }
    for (std::uint32_t i = 0; i < packets.size(); ++i) {
      load_pass(*slot, packets[i], pass, i);
      packet_q->push(*slot);
      if (i % 8 == 7) {
        loop->cycle();
        while (out_q->consume_one([&](const OutputRecord& r) {
          if (r.kind == OutputKind::kFrame) {
            ++frames;
            const bool reloaded = tunables->applied_version.load() > 0 &&
                                  r.frame.frame >= tunables->applied_at_frame.load();
            (reloaded ? clusters_after_reload : clusters_before_reload) += r.frame.clusters;
            frames_after_reload += reloaded;
          }
          if (r.kind == OutputKind::kScan && !have_t0) {
            // Pass 0's scan starts about where the capture does.
            t0 = r.scan.start_time_s;
            next_pose_t = t0 - 0.5;
            have_t0 = true;
          }
        })) {
        }
      }
    }
  };
  for (int pass = 0; pass < 12; ++pass) feed(pass);  // warm up: the first frames run here
  ASSERT_GT(frames, 0U) << "scans " << shared->stream.load().value_or(StreamCounters{}).scans
                        << " no-pose " << stage->rejected_scans() << " poses "
                        << pose_q->counters().pushed;
  const std::size_t frames_before = frames;
  const std::size_t before = test::allocation_count();
  for (int pass = 12; pass < 26; ++pass) feed(pass);
  perception::PerceptionOptions speckle_only;
  speckle_only.label.min_cluster_points = 100'000;
  tunables->next.store(speckle_only);  // the main thread's side of a SIGHUP
  for (int pass = 26; pass < 40; ++pass) feed(pass);
  const std::size_t after = test::allocation_count();
  EXPECT_EQ(after - before, 0U) << "allocations in real-time loop cycles with perception";
  EXPECT_GE(frames - frames_before, 4U);
  EXPECT_EQ(tunables->applied_version.load(), 1U);
  EXPECT_GE(frames_after_reload, 2U);
  EXPECT_GT(clusters_before_reload, 0U);
  EXPECT_EQ(clusters_after_reload, 0U);
  EXPECT_EQ(stage->rejected_poses(), 0U);
}

}  // namespace
}  // namespace sightline::daemon
