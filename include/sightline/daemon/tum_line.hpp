#pragma once
// One TUM trajectory line, `t x y z qx qy qz qw`, as it arrives in an odometry UDP datagram (or
// a line of a TUM file replayed by the daemon). Blank lines and '#' comments are skipped. The
// quaternion must be unit length within 1e-3 (it is then renormalised); anything else is
// malformed, and the reason says why.
// Known duplicate: perception's tum_parser applies the same line rule to TUM files; the two are
// to be merged into one (noted in the session's closing note).

#include <string_view>

#include "sightline/daemon/seqlock.hpp"

namespace sightline::daemon {

enum class TumLine { kPose, kSkip, kMalformed };

// On kMalformed, *reason (if given) points at a static description.
TumLine parse_tum_line(std::string_view line, PoseSample& pose, const char** reason = nullptr);

}  // namespace sightline::daemon
