#pragma once
// Head models for tests: EVI-D70-like units and limits, with fast slew so moves take tens of
// milliseconds, and no settle time.

#include "sightline/ptz/head_model.hpp"

namespace sightline::test {

inline ptz::HeadModel fast_visca_head() {
  ptz::HeadModel m;
  m.protocol = ptz::HeadProtocol::kVisca;
  m.zoom_table[0] = {0.0, 48.0};
  m.zoom_table[1] = {0x2000, 12.0};
  m.zoom_table[2] = {0x4000, 2.7};
  m.zoom_table_size = 3;
  m.pan_speed_min_deg_s = 50.0;
  m.pan_speed_max_deg_s = 600.0;
  m.tilt_speed_min_deg_s = 50.0;
  m.tilt_speed_max_deg_s = 600.0;
  m.pan_speed_code = 0x18;
  m.tilt_speed_code = 0x14;
  m.zoom_units_per_s = 0x4000 / 0.05;
  m.settle_time_s = 0.0;
  m.move_timeout_s = 0.5;
  return m;
}

inline ptz::HeadModel fast_pelco_head() {
  ptz::HeadModel m = fast_visca_head();
  m.protocol = ptz::HeadProtocol::kPelcoD;
  m.pan_min_deg = -180.0;
  m.pan_max_deg = 180.0;
  m.tilt_min_deg = -15.0;
  m.tilt_max_deg = 90.0;
  m.pan_units_per_deg = 100.0;
  m.tilt_units_per_deg = 100.0;
  m.zoom_max = 0x4000;
  return m;
}

}  // namespace sightline::test
