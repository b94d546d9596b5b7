#pragma once
// One line of a TUM trajectory: "t x y z qx qy qz qw", '#' starts a comment. Pure: the caller
// reads the file (or a UDP datagram) and names the source in its messages.

#include <string_view>

#include "sightline/perception/pose.hpp"

namespace sightline::perception {

enum class TumLineStatus {
  kPose,       // `pose` holds the parsed pose
  kEmpty,      // blank or comment-only line
  kMalformed,  // not eight numbers
  kNonUnitQuaternion,
  kNonFinite,
};

struct TumLineResult {
  TumLineStatus status = TumLineStatus::kEmpty;
  TimedPose pose;
  // For errors: what is wrong and what the line should look like (static text, no allocation).
  const char* problem = "";
};

TumLineResult parse_tum_line(std::string_view line, double unit_tolerance = 1e-3);

}  // namespace sightline::perception
