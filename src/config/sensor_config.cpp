#include "sightline/config/sensor_config.hpp"

namespace sightline::config {

SensorConfig parse_sensor_config(Section s) {
  SensorConfig c;
  const std::string model_text = s.choice("model", "vlp16", {"vlp16", "puck-hires", "hdl32e"});
  const SensorModel model = *parse_model_name(model_text);
  c.stream.calibration = default_calibration(model);
  const int lasers = c.stream.calibration.laser_count;

  Section cal = s.child("calibration");
  if (cal.has("elevation_deg")) {
    const auto elevation = cal.numbers("elevation_deg", {}, -90.0, 90.0, lasers);
    for (int i = 0; i < lasers; ++i) c.stream.calibration.lasers[i].elevation_deg = elevation[i];
  }
  if (cal.has("vertical_offset_mm")) {
    const auto offset = cal.numbers("vertical_offset_mm", {}, -100.0, 100.0, lasers);
    for (int i = 0; i < lasers; ++i) {
      c.stream.calibration.lasers[i].vertical_offset_m = offset[i] * 1e-3;
    }
  }
  cal.finish();

  c.stream.range.min_range_m = s.number("min_range_m", 0.4, 0.0, 10.0);
  c.stream.range.max_range_m = s.number("max_range_m", 130.0, 1.0, 250.0);
  if (c.stream.range.max_range_m <= c.stream.range.min_range_m) {
    s.fail("max_range_m", "must be greater than sensor.min_range_m");
  }
  c.stream.assembler.cut_azimuth_deg = s.number("cut_azimuth_deg", 0.0, 0.0, 359.99);
  c.stream.assembler.max_points_per_scan =
      static_cast<std::uint32_t>(s.integer("max_points_per_scan", 120'000, 1'000, 2'000'000));
  c.stream.assembler.max_firings_per_scan =
      static_cast<std::uint32_t>(s.integer("max_firings_per_scan", 8'000, 100, 100'000));
  c.data_port = static_cast<std::uint16_t>(s.integer("data_port", 2368, 1, 65535));
  c.position_port = static_cast<std::uint16_t>(s.integer("position_port", 8308, 1, 65535));
  c.bind_address = s.text("bind_address", "0.0.0.0");
  c.allowed_source = s.text("allowed_source", "");
  c.receive_buffer_bytes =
      static_cast<int>(s.integer("receive_buffer_bytes", 4 << 20, 65536, 256 << 20));
  s.finish();
  return c;
}

}  // namespace sightline::config
