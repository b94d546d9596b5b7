#pragma once
// The message a config text is rejected with, for tests of the YAML sections' errors.

#include <string>

#include "sightline/config/sightline_config.hpp"

namespace sightline::config::testing {

// Parses `yaml` as a whole config file named test.yaml; returns the ConfigError's message, or
// an empty string when the text is accepted.
inline std::string error_of(const std::string& yaml) {
  try {
    parse_config(Section::load_string(yaml, "test.yaml"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace sightline::config::testing
