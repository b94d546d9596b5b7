#pragma once
// The images keep xyz interleaved (Eigen::Vector3f per pixel); the row passes that vectorise
// want x, y and z as separate arrays. Shared by the stages that split rows this way.

namespace sightline::perception {

// x[i], y[i], z[i] = xyz[3 i], xyz[3 i + 1], xyz[3 i + 2] for i < n (vectorised).
void deinterleave_xyz(const float* __restrict xyz, int n, float* __restrict x, float* __restrict y,
                      float* __restrict z);

// The same, but x[i] is NaN where range[i] is not positive (no measurement): one plane less for
// a stage that needs to know which pixels are valid.
void deinterleave_xyz_masked(const float* __restrict xyz, const float* __restrict range, int n,
                             float* __restrict x, float* __restrict y, float* __restrict z);

}  // namespace sightline::perception
