#pragma once
// Counts every global allocation in a test binary that links allocation_counter.cpp (it
// replaces all replaceable forms of operator new and delete), so a test can prove that a hot
// path allocates nothing after warm-up.

#include <cstddef>

namespace sightline::test {

// Allocations since the program started.
std::size_t allocation_count();
// Bytes requested by those allocations (frees are not subtracted).
std::size_t allocated_bytes();

}  // namespace sightline::test
