#pragma once
// One TUM trajectory line, `t x y z qx qy qz qw`, as it arrives in an odometry UDP datagram (or
// a line of a TUM file replayed by the daemon). Blank lines and '#' comments are skipped. The
// quaternion must be unit length within 1e-3 (it is then renormalised); anything else is
// malformed, and the reason says why.
// TODO(lead): the perception issue owns the TUM file parser; once it lands, share its line rule.

#include <string_view>

#include "sightline/daemon/seqlock.hpp"

namespace sightline::daemon {

enum class TumLine { kPose, kSkip, kMalformed };

// On kMalformed, *reason (if given) points at a static description.
TumLine parse_tum_line(std::string_view line, PoseSample& pose, const char** reason = nullptr);

}  // namespace sightline::daemon
