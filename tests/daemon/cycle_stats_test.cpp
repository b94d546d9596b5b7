#include "sightline/daemon/cycle_stats.hpp"

#include <gtest/gtest.h>

namespace sightline::daemon {
namespace {

TEST(CycleStats, CountsOverrunsAndReportsPercentiles) {
  CycleStats stats(10'000'000);  // 10 ms period
  // 98 cycles of 1 ms work, 2 cycles of 12 ms (overruns); lateness 20 us, one 500 us.
  for (int i = 0; i < 98; ++i) stats.record(1'000'000, 20'000);
  stats.record(12'000'000, 500'000);
  stats.record(12'000'000, 20'000);
  const CycleSummary s = stats.take_window();
  EXPECT_EQ(s.cycles, 100U);
  EXPECT_EQ(s.overruns, 2U);
  EXPECT_EQ(stats.total_overruns(), 2U);
  EXPECT_NEAR(s.work_p50_us, 1000.0, CycleStats::kBinUs);
  EXPECT_NEAR(s.work_p99_us, 12000.0, CycleStats::kBinUs);
  EXPECT_DOUBLE_EQ(s.work_max_us, 12000.0);
  EXPECT_NEAR(s.jitter_p50_us, 20.0, CycleStats::kBinUs);
  EXPECT_DOUBLE_EQ(s.jitter_max_us, 500.0);
}

TEST(CycleStats, WindowsStartAfreshButTotalsAccumulate) {
  CycleStats stats(1'000'000);
  stats.record(2'000'000, 0);
  (void)stats.take_window();
  const CycleSummary empty = stats.take_window();
  EXPECT_EQ(empty.cycles, 0U);
  EXPECT_EQ(empty.overruns, 0U);
  EXPECT_EQ(empty.work_p99_us, 0.0);
  EXPECT_EQ(stats.total_overruns(), 1U);
}

TEST(CycleStats, ExtremeValuesStayInRange) {
  CycleStats stats(1'000'000);
  stats.record(-5, -5);             // clock oddities count as 0
  stats.record(10'000'000'000, 0);  // 10 s lands in the last bin, max is exact
  const CycleSummary s = stats.take_window();
  EXPECT_EQ(s.work_max_us, 10'000'000.0);
  EXPECT_LE(s.work_p50_us, static_cast<double>(CycleStats::kBins * CycleStats::kBinUs));
}

}  // namespace
}  // namespace sightline::daemon
