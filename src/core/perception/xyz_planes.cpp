#include "sightline/perception/xyz_planes.hpp"

#include "sightline/perception/fast_math.hpp"

namespace sightline::perception {

SIGHTLINE_VECTOR_CLONES void deinterleave_xyz(const float* __restrict xyz, int n,
                                              float* __restrict x, float* __restrict y,
                                              float* __restrict z) {
  for (int i = 0; i < n; ++i) {
    x[i] = xyz[3 * i];
    y[i] = xyz[3 * i + 1];
    z[i] = xyz[3 * i + 2];
  }
}

}  // namespace sightline::perception
