#include "sightline/daemon/seqlock.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

namespace sightline::daemon {
namespace {

TEST(SeqLock, EmptyUntilTheFirstStore) {
  LatestPose latest;
  EXPECT_FALSE(latest.load().has_value());
  PoseSample p;
  p.t_s = 12.5;
  p.x_m = 1.0;
  latest.store(p);
  auto got = latest.load();
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->t_s, 12.5);
  EXPECT_EQ(got->x_m, 1.0);
  EXPECT_EQ(latest.version(), 1U);
}

// The writer stores poses whose fields all equal the same counter; a torn read would mix two
// poses and show fields that differ.
TEST(SeqLock, ReaderNeverSeesATornPose) {
  LatestPose latest;
  std::atomic<bool> done{false};
  std::atomic<std::uint64_t> reads{0};
  double last_written = 0.0;
  std::thread writer([&] {
    // Write until the reader has overlapped many writes, however the threads are scheduled.
    for (int i = 1; i <= 100'000 || reads.load(std::memory_order_relaxed) < 20'000; ++i) {
      const double v = i;
      PoseSample p{v, v, v, v, v, v, v, v, v};
      latest.store(p);
      last_written = v;
    }
    done.store(true);
  });
  std::uint64_t torn = 0;
  double last = 0.0;
  bool monotonic = true;
  while (!done.load()) {
    const auto p = latest.load();
    if (!p) continue;
    reads.fetch_add(1, std::memory_order_relaxed);
    if (p->x_m != p->t_s || p->qw != p->t_s || p->received_s != p->t_s) ++torn;
    if (p->t_s < last) monotonic = false;
    last = p->t_s;
  }
  writer.join();
  EXPECT_GE(reads.load(), 20'000U);
  EXPECT_EQ(torn, 0U);
  EXPECT_TRUE(monotonic);
  EXPECT_EQ(latest.load()->t_s, last_written);
}

}  // namespace
}  // namespace sightline::daemon
