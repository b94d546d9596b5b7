#pragma once
// What Sightline knows about one pan-tilt-zoom head: limits, protocol units, speeds, the
// zoom -> field-of-view table and where the head sits on the robot. Filled from
// config/heads/*.yaml; pure data plus conversions, no I/O.
//
// Angles of the PTZ frame (REP 103 like the LiDAR: x along the optical axis at pan = tilt = 0,
// y left, z up): pan_deg is positive to the LEFT (counter-clockwise seen from above), tilt_deg
// positive UP. Protocol units may run the other way (Sony: + pans right), see pan_units_right.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>

namespace sightline::ptz {

enum class HeadProtocol : std::uint8_t { kVisca, kPelcoD };
const char* head_protocol_name(HeadProtocol protocol);

struct ZoomFovPoint {
  double zoom = 0.0;      // protocol zoom position
  double hfov_deg = 0.0;  // horizontal field of view there
};
inline constexpr std::size_t kMaxZoomTablePoints = 32;

struct HeadModel {
  HeadProtocol protocol = HeadProtocol::kVisca;
  std::uint8_t address = 1;  // VISCA camera 1..7, Pelco-D 1..255

  // VISCA AbsolutePosition layout.
  int visca_pan_nibbles = 4;
  int visca_tilt_nibbles = 4;
  bool visca_single_speed = false;

  double pan_min_deg = -170.0;
  double pan_max_deg = 170.0;
  double tilt_min_deg = -30.0;
  double tilt_max_deg = 90.0;
  double pan_units_per_deg = 1.0 / 0.075;  // Sony EVI-D70: 0.075 deg per unit
  double tilt_units_per_deg = 1.0 / 0.075;
  bool pan_units_right = true;  // true: positive protocol units pan right

  // Speeds: the commanded code and the deg/s table ends (linear between them).
  int pan_speed_code = 0x18;
  int tilt_speed_code = 0x14;
  int speed_code_max = 0x18;
  double pan_speed_min_deg_s = 2.0;
  double pan_speed_max_deg_s = 300.0;
  double tilt_speed_min_deg_s = 2.0;
  double tilt_speed_max_deg_s = 125.0;
  double zoom_units_per_s = 0x4000 / 2.0;  // full optical range in about 2 s

  double zoom_min = 0.0;
  double zoom_max = 0x4000;
  std::array<ZoomFovPoint, kMaxZoomTablePoints> zoom_table{};
  std::size_t zoom_table_size = 0;
  double image_aspect = 16.0 / 9.0;  // width / height, for the vertical field of view

  double settle_time_s = 0.2;
  double move_timeout_s = 5.0;
  double pan_tolerance_deg = 0.5;
  double tilt_tolerance_deg = 0.5;
  double zoom_tolerance = 16.0;  // protocol zoom units

  Eigen::Isometry3d T_lidar_ptz = Eigen::Isometry3d::Identity();  // p_lidar = T * p_ptz
};

// Problems a config must not have; nullptr when the model is usable.
const char* head_model_problem(const HeadModel& model);

// Horizontal field of view at a zoom position, interpolated linearly in the table and clamped
// to its ends.
double hfov_deg_at_zoom(const HeadModel& model, double zoom);
// The zoom position giving `hfov_deg`, clamped to [zoom_min, zoom_max] (table is monotonic).
double zoom_for_hfov_deg(const HeadModel& model, double hfov_deg);
double vfov_deg_for_hfov(double hfov_deg, double aspect);

std::int32_t pan_deg_to_units(const HeadModel& model, double pan_deg);
double pan_units_to_deg(const HeadModel& model, std::int32_t units);
std::int32_t tilt_deg_to_units(const HeadModel& model, double tilt_deg);
double tilt_units_to_deg(const HeadModel& model, std::int32_t units);

// Slew rate at a protocol speed code, linear between the table ends.
double pan_speed_deg_s(const HeadModel& model, int code);
double tilt_speed_deg_s(const HeadModel& model, int code);

}  // namespace sightline::ptz
