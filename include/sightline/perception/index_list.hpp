#pragma once
// Lists the positions where an int32 array exceeds a threshold or equals a value, without a
// branch per element.
// Several stages walk only the pixels or columns that pass a test whose outcome is irregular
// along a row; a branch per element there mispredicted.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sightline::perception {

// Writes first + i for every i < n with values[i] > threshold to out, in increasing order, and
// returns how many. `out` must hold n entries: past the returned count they are scratch.
std::size_t list_indices_above(const std::int32_t* __restrict values, std::size_t n,
                               std::int32_t threshold, std::int32_t first,
                               std::int32_t* __restrict out);

// The same for values[i] == value.
std::size_t list_indices_equal(const std::int32_t* __restrict values, std::size_t n,
                               std::int32_t value, std::int32_t first,
                               std::int32_t* __restrict out);

// The implementations this CPU can run (portable first, then each instruction set's), so that
// tests hold every one to the same result; the functions above use the widest.
struct IndexListKernel {
  using Lister = std::size_t (*)(const std::int32_t* __restrict, std::size_t, std::int32_t,
                                 std::int32_t, std::int32_t* __restrict);
  const char* name;
  Lister above;
  Lister equal;
};
std::vector<IndexListKernel> index_list_kernels();

}  // namespace sightline::perception
