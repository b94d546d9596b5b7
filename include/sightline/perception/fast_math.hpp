#pragma once
// atan2 without the libm call: the projection runs it for each of ~300k points a frame.
// Polynomial (minimax) error below 2e-6 rad, far under a 0.3 deg pixel. Written with selects
// only (no branches), so that loops calling it vectorise.

#include <cmath>

#include "sightline/velodyne/vector_clones.hpp"

namespace sightline::perception {

// atan(a) for a in [0, 1] (a polynomial, error < 2e-6 rad).
inline float fast_atan_unit(float a) {
  const float s = a * a;
  const float r =
      ((((-0.0117212F * s + 0.05265332F) * s - 0.11643287F) * s + 0.19354346F) * s - 0.33262347F) *
          s +
      0.99997726F;
  return r * a;
}

inline float fast_atan2(float y, float x) {
  constexpr float kPi = 3.14159265358979F;
  const float ax = std::fabs(x);
  const float ay = std::fabs(y);
  const float mx = ax > ay ? ax : ay;
  const float mn = ax > ay ? ay : ax;
  float r = fast_atan_unit(mn / (mx == 0.0F ? 1.0F : mx));
  r = ay > ax ? 0.5F * kPi - r : r;
  r = x < 0.0F ? kPi - r : r;
  r = y < 0.0F ? -r : r;
  return mx == 0.0F ? 0.0F : r;
}

}  // namespace sightline::perception
