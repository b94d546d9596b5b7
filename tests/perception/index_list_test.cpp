#include "sightline/perception/index_list.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

namespace sightline::perception {
namespace {

// With `equal`, the positions where values[i] == threshold.
std::vector<std::int32_t> reference(const std::vector<std::int32_t>& values, std::int32_t threshold,
                                    std::int32_t first, bool equal = false) {
  std::vector<std::int32_t> out;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (equal ? values[i] == threshold : values[i] > threshold) {
      out.push_back(first + static_cast<std::int32_t>(i));
    }
  }
  return out;
}

std::vector<std::int32_t> listed(const std::vector<std::int32_t>& values, std::int32_t threshold,
                                 std::int32_t first, bool equal = false) {
  std::vector<std::int32_t> out(values.size(), -7);
  const std::size_t n =
      equal ? list_indices_equal(values.data(), values.size(), threshold, first, out.data())
            : list_indices_above(values.data(), values.size(), threshold, first, out.data());
  out.resize(n);
  return out;
}

TEST(IndexList, HandMadeRowListsThePassingPositionsFromFirst) {
  const std::vector<std::int32_t> values = {-1, 0, 3, -5, 2, 2, -1, 9, 0, 1};
  EXPECT_EQ(listed(values, -1, 100),
            (std::vector<std::int32_t>{101, 102, 104, 105, 107, 108, 109}));
  EXPECT_EQ(listed(values, 0, 0), (std::vector<std::int32_t>{2, 4, 5, 7, 9}));
  EXPECT_TRUE(listed(values, 9, 0).empty());
  EXPECT_TRUE(listed({}, 0, 0).empty());
  EXPECT_EQ(listed(values, 2, 0, true), (std::vector<std::int32_t>{4, 5}));
  EXPECT_EQ(listed(values, 0, 3, true), (std::vector<std::int32_t>{4, 11}));
}

// n values, `percent` % of them positive (1..5), the rest -4..0.
std::vector<std::int32_t> random_values(std::mt19937& rng, std::size_t n, int percent) {
  std::vector<std::int32_t> values(n);
  for (auto& v : values) {
    v = static_cast<int>(rng() % 100) < percent ? static_cast<std::int32_t>(rng() % 5 + 1)
                                                : -static_cast<std::int32_t>(rng() % 5);
  }
  return values;
}

// Every length from 0 to 70 (whole 16-element steps, and tails of every size after them), at
// densities from none to all, against the obvious loop.
TEST(IndexList, EveryLengthAndDensityMatchesTheObviousLoop) {
  std::mt19937 rng(5);
  for (std::size_t n = 0; n <= 70; ++n) {
    for (const int percent : {0, 3, 50, 97, 100}) {
      const std::vector<std::int32_t> values = random_values(rng, n, percent);
      EXPECT_EQ(listed(values, 0, 17), reference(values, 0, 17))
          << "n " << n << ", " << percent << " % passing";
      EXPECT_EQ(listed(values, 0, 17, true), reference(values, 0, 17, true))
          << "n " << n << ", " << percent << " % not passing, == 0";
    }
  }
}

// The same for each kernel this CPU runs: the one the functions pick is only the widest.
TEST(IndexList, EveryKernelThisCpuRunsMatchesTheObviousLoop) {
  std::mt19937 rng(9);
  const std::vector<IndexListKernel> kernels = index_list_kernels();
  ASSERT_FALSE(kernels.empty());
  for (const IndexListKernel& kernel : kernels) {
    for (std::size_t n = 0; n <= 70; ++n) {
      for (const int percent : {0, 3, 50, 97, 100}) {
        const std::vector<std::int32_t> values = random_values(rng, n, percent);
        std::vector<std::int32_t> out(n, -7);
        out.resize(kernel.above(values.data(), n, 0, 17, out.data()));
        EXPECT_EQ(out, reference(values, 0, 17)) << kernel.name << ", n " << n << ", " << percent;
        out.assign(n, -7);
        out.resize(kernel.equal(values.data(), n, 0, 17, out.data()));
        EXPECT_EQ(out, reference(values, 0, 17, true))
            << kernel.name << ", n " << n << ", " << percent << " %, == 0";
      }
    }
  }
}

}  // namespace
}  // namespace sightline::perception
