#include "sightline/perception/xyz_planes.hpp"

#include <limits>

#include "sightline/perception/fast_math.hpp"

namespace sightline::perception {
namespace {

template <bool kMasked>
[[gnu::always_inline]] inline void split(const float* __restrict xyz, const float* __restrict range,
                                         int n, float* __restrict x, float* __restrict y,
                                         float* __restrict z) {
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  for (int i = 0; i < n; ++i) {
    const float xi = xyz[3 * i];  // (loaded unconditionally: a load under the select does not
                                  // vectorise)
    x[i] = kMasked && !(range[i] > 0.0F) ? kNaN : xi;
    y[i] = xyz[3 * i + 1];
    z[i] = xyz[3 * i + 2];
  }
}

}  // namespace

SIGHTLINE_VECTOR_CLONES void deinterleave_xyz(const float* __restrict xyz, int n,
                                              float* __restrict x, float* __restrict y,
                                              float* __restrict z) {
  split<false>(xyz, nullptr, n, x, y, z);
}

SIGHTLINE_VECTOR_CLONES void deinterleave_xyz_masked(const float* __restrict xyz,
                                                     const float* __restrict range, int n,
                                                     float* __restrict x, float* __restrict y,
                                                     float* __restrict z) {
  split<true>(xyz, range, n, x, y, z);
}

}  // namespace sightline::perception
