#pragma once
// One LiDAR return in the sensor frame.
//
// Frame (REP 103, as the ROS velodyne driver): x toward azimuth 0, y to the left, z up along the
// spin axis. Velodyne azimuth grows clockwise seen from above, so for elevation w and azimuth a:
//   x = r cos(w) cos(a),  y = -r cos(w) sin(a),  z = r sin(w) + vertical_offset.

#include <cstdint>

namespace sightline {

// Bitfield as in the sensor manual's dual-return pairing: a return that is both the strongest
// and the last is reported once as kBoth.
enum class ReturnType : std::uint8_t { kStrongest = 1, kLast = 2, kBoth = 3 };

struct LidarPoint {
  double time_s = 0.0;  // absolute time of this laser's firing [s]
  float x = 0.0F;       // [m]
  float y = 0.0F;       // [m]
  float z = 0.0F;       // [m]
  float range_m = 0.0F;
  float azimuth_deg = 0.0F;    // [0, 360), per point (interpolated within the block)
  std::uint8_t intensity = 0;  // calibrated reflectivity byte
  std::uint8_t ring = 0;       // 0 = lowest elevation
  ReturnType return_type = ReturnType::kStrongest;
  std::uint8_t firing = 0;  // firing sequence within its packet
};

static_assert(sizeof(LidarPoint) == 32, "LidarPoint is laid out to fill half a cache line");

}  // namespace sightline
