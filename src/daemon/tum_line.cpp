#include "sightline/daemon/tum_line.hpp"

#include <array>
#include <charconv>
#include <cmath>

namespace sightline::daemon {

TumLine parse_tum_line(std::string_view line, PoseSample& pose, const char** reason) {
  auto fail = [&](const char* why) {
    if (reason != nullptr) *reason = why;
    return TumLine::kMalformed;
  };
  auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  std::size_t i = 0;
  while (i < line.size() && is_space(line[i])) ++i;
  if (i == line.size() || line[i] == '#') return TumLine::kSkip;

  std::array<double, 8> v{};
  for (std::size_t k = 0; k < v.size(); ++k) {
    while (i < line.size() && is_space(line[i])) ++i;
    if (i == line.size()) return fail("fewer than 8 numbers (want: t x y z qx qy qz qw)");
    const char* begin = line.data() + i;
    const char* end = line.data() + line.size();
    auto [ptr, ec] = std::from_chars(begin, end, v[k]);
    if (ec != std::errc() || (ptr != end && !is_space(*ptr)))
      return fail("a field is not a number");
    if (!std::isfinite(v[k])) return fail("a field is not finite");
    i = static_cast<std::size_t>(ptr - line.data());
  }
  while (i < line.size() && is_space(line[i])) ++i;
  if (i != line.size() && line[i] != '#') return fail("more than 8 numbers");

  const double norm = std::sqrt(v[4] * v[4] + v[5] * v[5] + v[6] * v[6] + v[7] * v[7]);
  if (std::abs(norm - 1.0) > 1e-3) return fail("quaternion is not unit length (|q| - 1 > 1e-3)");
  pose.t_s = v[0];
  pose.x_m = v[1];
  pose.y_m = v[2];
  pose.z_m = v[3];
  pose.qx = v[4] / norm;
  pose.qy = v[5] / norm;
  pose.qz = v[6] / norm;
  pose.qw = v[7] / norm;
  return TumLine::kPose;
}

}  // namespace sightline::daemon
