#include "sightline/config/sightline_config.hpp"

#include "perception_config.hpp"

namespace sightline::config {

SightlineConfig parse_config(Section root) {
  SightlineConfig c;
  c.sensor = parse_sensor_config(root.child("sensor"));
  c.daemon = parse_daemon_config(root);
  c.perception = parse_perception_config(root.child("perception"));
  c.head = parse_daemon_head_config(root.child("head"));
  c.planner = parse_planner_config(root.child("planner"));
  root.finish();
  return c;
}

SightlineConfig load_config(const std::string& file) {
  SightlineConfig c = parse_config(Section::load_file(file));
  c.source = file;
  c.head.profile = resolve_head_profile(c.head.profile, file);
  return c;
}

}  // namespace sightline::config
