#include "sightline/daemon/cycle_stats.hpp"

#include <algorithm>

namespace sightline::daemon {

void CycleStats::Histogram::add(std::int64_t ns) {
  if (ns < 0) ns = 0;
  const std::int64_t bin = std::min<std::int64_t>(ns / (kBinUs * 1000), kBins - 1);
  ++bins[static_cast<std::size_t>(bin)];
  ++count;
  max_ns = std::max(max_ns, ns);
}

// Upper edge of the bin holding the p-quantile: never understates a latency.
double CycleStats::Histogram::percentile_us(double p) const {
  if (count == 0) return 0.0;
  const auto rank = static_cast<std::uint64_t>(p * static_cast<double>(count - 1)) + 1;
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < bins.size(); ++i) {
    seen += bins[i];
    if (seen >= rank) {
      const double edge = static_cast<double>((i + 1) * kBinUs);
      return std::min(edge, static_cast<double>(max_ns) / 1000.0);
    }
  }
  return static_cast<double>(max_ns) / 1000.0;
}

void CycleStats::Histogram::clear() {
  bins.fill(0);
  count = 0;
  max_ns = 0;
}

void CycleStats::record(std::int64_t work_ns, std::int64_t lateness_ns) {
  work_.add(work_ns);
  jitter_.add(lateness_ns);
  if (work_ns > period_ns_) {
    ++overruns_;
    ++total_overruns_;
  }
}

CycleSummary CycleStats::take_window() {
  CycleSummary s;
  s.cycles = work_.count;
  s.overruns = overruns_;
  s.work_p50_us = work_.percentile_us(0.50);
  s.work_p99_us = work_.percentile_us(0.99);
  s.work_max_us = static_cast<double>(work_.max_ns) / 1000.0;
  s.jitter_p50_us = jitter_.percentile_us(0.50);
  s.jitter_p99_us = jitter_.percentile_us(0.99);
  s.jitter_max_us = static_cast<double>(jitter_.max_ns) / 1000.0;
  work_.clear();
  jitter_.clear();
  overruns_ = 0;
  return s;
}

}  // namespace sightline::daemon
