#pragma once
// The sensor settings a tool works with: the config file's `sensor:` section, with --model
// overriding the model (and so the calibration table) when given.

#include <CLI/CLI.hpp>
#include <string>

#include "sightline/config/sightline_config.hpp"

namespace sightline::tools {

struct SensorSelection {
  std::string config_file;
  std::string model;  // empty: as configured
};

void add_sensor_options(CLI::App& command, SensorSelection& selection);
config::SensorConfig resolve_sensor(const SensorSelection& selection);

}  // namespace sightline::tools
