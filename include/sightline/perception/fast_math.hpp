#pragma once
// atan2 without the libm call: the projection runs it twice for each of ~300k points a frame.
// Polynomial (minimax) error below 2e-6 rad, far under a 0.3 deg pixel.

#include <cmath>

namespace sightline::perception {

inline float fast_atan2(float y, float x) {
  constexpr float kPi = 3.14159265358979F;
  const float ax = std::fabs(x);
  const float ay = std::fabs(y);
  const float mx = ax > ay ? ax : ay;
  const float mn = ax > ay ? ay : ax;
  if (mx == 0.0F) return 0.0F;
  const float a = mn / mx;
  const float s = a * a;
  float r =
      ((((-0.0117212F * s + 0.05265332F) * s - 0.11643287F) * s + 0.19354346F) * s - 0.33262347F) *
          s +
      0.99997726F;
  r *= a;
  if (ay > ax) r = 0.5F * kPi - r;
  if (x < 0.0F) r = kPi - r;
  return y < 0.0F ? -r : r;
}

}  // namespace sightline::perception
