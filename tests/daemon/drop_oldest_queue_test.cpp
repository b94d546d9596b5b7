#include "sightline/daemon/drop_oldest_queue.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace sightline::daemon {
namespace {

// Resident anonymous memory of this process [KiB], from /proc/self/status.
long rss_anon_kib() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("RssAnon:", 0) == 0) return std::stol(line.substr(8));
  }
  return -1;
}

// The ring's storage is written at construction, not page by page as the indices first go
// round mid-mission: its memory is resident before any item is pushed, and stays so.
TEST(DropOldestQueue, ItsRingIsResidentFromConstruction) {
  struct Big {
    char bytes[4096];
  };
  const long before = rss_anon_kib();
  ASSERT_GT(before, 0);
  DropOldestQueue<Big> queue(8192);  // a ring of 2 x 8192 slots of 4 KiB: 64 MiB
  const long after = rss_anon_kib();
  EXPECT_GT(after - before, 60 * 1024) << "KiB made resident by construction";
  EXPECT_EQ(queue.counters().pushed, 0U) << "the warm-up is not counted";
  EXPECT_EQ(queue.counters().depth, 0U);
  Big item{};
  item.bytes[0] = 7;
  ASSERT_TRUE(queue.push(item));
  Big out{};
  ASSERT_TRUE(queue.pop(out));
  EXPECT_EQ(out.bytes[0], 7);
}

TEST(DropOldestQueue, KeepsTheNewestItemsAndCountsTheOldestAsDropped) {
  DropOldestQueue<int> q(4);
  for (int i = 0; i < 7; ++i) EXPECT_TRUE(q.push(i));
  EXPECT_EQ(q.counters().depth, 4U);
  std::vector<int> got;
  int v = 0;
  while (q.pop(v)) got.push_back(v);
  EXPECT_EQ(got, (std::vector<int>{3, 4, 5, 6}));
  const QueueCounters c = q.counters();
  EXPECT_EQ(c.pushed, 7U);
  EXPECT_EQ(c.popped, 4U);
  EXPECT_EQ(c.dropped_oldest, 3U);
  EXPECT_EQ(c.rejected, 0U);
  EXPECT_EQ(c.depth, 0U);
}

TEST(DropOldestQueue, NoDropsWhileTheConsumerKeepsUp) {
  DropOldestQueue<int> q(3);
  for (int round = 0; round < 100; ++round) {
    ASSERT_TRUE(q.push(round));
    ASSERT_TRUE(q.push(round + 1000));
    int a = -1, b = -1;
    ASSERT_TRUE(q.pop(a));
    ASSERT_TRUE(q.pop(b));
    EXPECT_EQ(a, round);
    EXPECT_EQ(b, round + 1000);
  }
  EXPECT_EQ(q.counters().drops(), 0U);
  int v;
  EXPECT_FALSE(q.pop(v));
}

TEST(DropOldestQueue, AStalledConsumerMakesTheProducerRejectWithoutBlocking) {
  DropOldestQueue<int> q(2);
  // Physical room is 2 * capacity; beyond that the newest is refused, never waited for.
  int accepted = 0;
  for (int i = 0; i < 100; ++i) accepted += q.push(i) ? 1 : 0;
  const QueueCounters c = q.counters();
  EXPECT_EQ(accepted, 4);
  EXPECT_EQ(c.rejected, 96U);
  int v = -1;
  std::vector<int> got;
  while (q.pop(v)) got.push_back(v);
  EXPECT_EQ(got, (std::vector<int>{2, 3}));  // the newest two of those accepted
  EXPECT_EQ(q.counters().dropped_oldest, 2U);
}

TEST(DropOldestQueue, ConsumesInPlace) {
  struct Big {
    std::uint8_t bytes[1206];
    int id;
  };
  DropOldestQueue<Big> q(8);
  Big b{};
  b.id = 7;
  b.bytes[1205] = 0xAB;
  q.push(b);
  int seen = 0;
  EXPECT_TRUE(q.consume_one([&](const Big& item) {
    EXPECT_EQ(item.id, 7);
    EXPECT_EQ(item.bytes[1205], 0xAB);
    ++seen;
  }));
  EXPECT_EQ(seen, 1);
}

// Two real threads: order is preserved, nothing is duplicated, and every item is accounted for
// as popped or dropped, whatever the interleaving.
TEST(DropOldestQueue, ConcurrentProducerAndSlowConsumerAccountForEveryItem) {
  constexpr std::uint64_t kItems = 200'000;
  DropOldestQueue<std::uint64_t> q(64);
  std::atomic<bool> done{false};
  std::uint64_t popped = 0;
  bool ordered = true;
  std::thread consumer([&] {
    std::uint64_t last = 0;
    bool first = true;
    std::uint64_t v = 0;
    for (;;) {
      const bool finished = done.load(std::memory_order_acquire);
      bool any = false;
      while (q.pop(v)) {
        any = true;
        if (!first && v <= last) ordered = false;
        first = false;
        last = v;
        ++popped;
        if (popped % 64 == 0) std::this_thread::yield();  // fall behind now and then
      }
      if (finished && !any) break;
    }
  });
  std::uint64_t rejected = 0;
  for (std::uint64_t i = 0; i < kItems; ++i) rejected += q.push(i) ? 0 : 1;
  done.store(true, std::memory_order_release);
  consumer.join();
  const QueueCounters c = q.counters();
  EXPECT_TRUE(ordered);
  EXPECT_EQ(c.popped, popped);
  EXPECT_EQ(c.rejected, rejected);
  EXPECT_EQ(c.popped + c.dropped_oldest + c.rejected, kItems);
}

}  // namespace
}  // namespace sightline::daemon
