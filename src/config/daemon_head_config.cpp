#include "sightline/config/daemon_head_config.hpp"

#include <filesystem>

namespace sightline::config {

namespace {
// The rates libserial can set (drivers/serial_port.cpp); 0 keeps the profile's.
bool known_baud(std::int64_t baud) {
  for (std::int64_t b : {0, 1200, 2400, 4800, 9600, 19200, 38400, 57600, 115200}) {
    if (b == baud) return true;
  }
  return false;
}
}  // namespace

DaemonHeadConfig parse_daemon_head_config(Section s) {
  const DaemonHeadConfig d;
  DaemonHeadConfig c;
  c.enabled = s.flag("enabled", d.enabled);
  c.profile_given = s.has("profile");
  c.profile = s.text("profile", d.profile);
  if (c.profile.empty()) s.fail("profile", "must name a head profile file (config/heads/*.yaml)");
  c.device = s.text("device", d.device);
  c.baud = static_cast<int>(s.integer("baud", d.baud, 0, 115200));
  if (!known_baud(c.baud)) {
    s.fail("baud",
           "unsupported rate; allowed: 0 (profile), 1200, 2400, 4800, 9600, 19200, "
           "38400, 57600, 115200");
  }
  s.finish();
  return c;
}

std::string resolve_head_profile(const std::string& profile, const std::string& config_file) {
  const std::filesystem::path p(profile);
  if (p.is_absolute() || config_file.empty()) return profile;
  return (std::filesystem::path(config_file).parent_path() / p).lexically_normal().string();
}

}  // namespace sightline::config
