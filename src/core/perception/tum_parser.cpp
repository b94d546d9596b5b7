#include "sightline/perception/tum_parser.hpp"

#include <array>
#include <charconv>
#include <cmath>

namespace sightline::perception {
namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

}  // namespace

TumLineResult parse_tum_line(std::string_view line, double unit_tolerance) {
  TumLineResult result;
  const std::size_t hash = line.find('#');
  if (hash != std::string_view::npos) line = line.substr(0, hash);

  std::array<double, 8> values{};
  std::size_t count = 0;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    if (i >= line.size()) break;
    std::size_t end = i;
    while (end < line.size() && !is_space(line[end])) ++end;
    if (count == values.size()) {
      result.status = TumLineStatus::kMalformed;
      result.problem = "more than 8 fields; expected 't x y z qx qy qz qw'";
      return result;
    }
    const char* first = line.data() + i;
    const char* last = line.data() + end;
    if (*first == '+') ++first;  // from_chars rejects a leading '+'
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(first, last, value);
    if (ec != std::errc() || ptr != last) {
      result.status = TumLineStatus::kMalformed;
      result.problem = "a field is not a number; expected 't x y z qx qy qz qw'";
      return result;
    }
    values[count++] = value;
    i = end;
  }
  if (count == 0) return result;  // kEmpty
  if (count != values.size()) {
    result.status = TumLineStatus::kMalformed;
    result.problem = "fewer than 8 fields; expected 't x y z qx qy qz qw'";
    return result;
  }
  for (const double v : values) {
    if (!std::isfinite(v)) {
      result.status = TumLineStatus::kNonFinite;
      result.problem = "a field is NaN or infinite";
      return result;
    }
  }
  const Eigen::Quaterniond q(values[7], values[4], values[5], values[6]);
  if (std::abs(q.norm() - 1.0) > unit_tolerance) {
    result.status = TumLineStatus::kNonUnitQuaternion;
    result.problem = "quaternion (qx qy qz qw) is not of unit length";
    return result;
  }
  result.status = TumLineStatus::kPose;
  result.pose.time_s = values[0];
  result.pose.position = Eigen::Vector3d(values[1], values[2], values[3]);
  result.pose.rotation = q.normalized();
  return result;
}

}  // namespace sightline::perception
