#include "sensor_options.hpp"

#include <stdexcept>

namespace sightline::tools {

void add_sensor_options(CLI::App& command, SensorSelection& selection) {
  command.add_option("--config", selection.config_file, "Configuration file (YAML)")
      ->check(CLI::ExistingFile);
  command.add_option("--model", selection.model, "Sensor model, overriding the configuration")
      ->check(CLI::IsMember({"vlp16", "puck-hires", "hdl32e"}));
}

config::SensorConfig resolve_sensor(const SensorSelection& selection) {
  config::SensorConfig sensor;
  if (!selection.config_file.empty()) {
    sensor = config::load_config(selection.config_file).sensor;
  } else {
    sensor = config::parse_sensor_config(config::Section(YAML::Node(), "sensor", "<defaults>"));
  }
  if (!selection.model.empty()) {
    const auto model = parse_model_name(selection.model);
    if (!model) throw std::runtime_error("unknown model '" + selection.model + "'");
    sensor.stream.calibration = default_calibration(*model);
  }
  return sensor;
}

}  // namespace sightline::tools
