#include "sightline/perception/pose.hpp"

#include <algorithm>
#include <cmath>

namespace sightline::perception {

TimedPose interpolate(const TimedPose& a, const TimedPose& b, double time_s) {
  const double span = b.time_s - a.time_s;
  const double u = span > 0.0 ? std::clamp((time_s - a.time_s) / span, 0.0, 1.0) : 0.0;
  TimedPose out;
  out.time_s = time_s;
  out.position = a.position + u * (b.position - a.position);
  out.rotation = a.rotation.slerp(u, b.rotation);
  return out;
}

double translation_between_m(const TimedPose& a, const TimedPose& b) {
  return (b.position - a.position).norm();
}

double rotation_between_deg(const TimedPose& a, const TimedPose& b) {
  return a.rotation.angularDistance(b.rotation) * 180.0 / 3.14159265358979323846;
}

}  // namespace sightline::perception
