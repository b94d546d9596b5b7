// The real-time loop's cycles allocate nothing once warmed up: every global allocation in this
// binary is counted while real VLP-16 packets (the capture cycled with its timestamps moved on)
// flow through the packet queue, the loop, and the output queue.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <new>

#include "sightline/daemon/realtime_loop.hpp"
#include "support/real_capture.hpp"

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

namespace sightline::daemon {
namespace {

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
  const std::uint32_t span_us = 84 * 1327;
  const auto feed = [&](int pass) {
    for (std::uint32_t i = 0; i < packets.size(); ++i) {
      const auto& p = packets[i].payload;
      std::memcpy(slot->bytes.data(), p.data(), p.size());
      std::uint32_t ts = static_cast<std::uint32_t>(slot->bytes[1200] | slot->bytes[1201] << 8 |
                                                    slot->bytes[1202] << 16) |
                         static_cast<std::uint32_t>(slot->bytes[1203]) << 24;
      ts += static_cast<std::uint32_t>(pass) * (span_us + 1);
      for (int b = 0; b < 4; ++b) slot->bytes[1200 + b] = static_cast<std::uint8_t>(ts >> (8 * b));
      slot->size = static_cast<std::uint16_t>(p.size());
      slot->dst_port = 2368;
      slot->index = static_cast<std::uint32_t>(pass) * 84 + i;
      slot->time_s = packets[i].host_time_s + pass * span_us * 1e-6;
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
  const std::size_t before = g_allocations.load();
  for (int pass = 2; pass <= 30; ++pass) feed(pass);
  const std::size_t after = g_allocations.load();
  EXPECT_EQ(after - before, 0U) << "allocations in steady-state real-time loop cycles";
  EXPECT_GE(scans, 25U);
  EXPECT_EQ(packet_q->counters().drops(), 0U);
  EXPECT_TRUE(shared->first_packet.load());
}

}  // namespace
}  // namespace sightline::daemon
