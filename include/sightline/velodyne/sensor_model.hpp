#pragma once
// The Velodyne models Sightline decodes and the geometry and timing each one fires with.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace sightline {

enum class SensorModel : std::uint8_t { kVlp16, kPuckHiRes, kHdl32e };

enum class ReturnMode : std::uint8_t { kStrongest = 0x37, kLast = 0x38, kDual = 0x39 };

inline constexpr int kMaxLasers = 32;

struct LaserCalibration {
  double elevation_deg = 0.0;
  double vertical_offset_m = 0.0;  // added to z after projection
};

// Per-laser geometry of one sensor. Defaults come from the manuals (see sensor_model.cpp);
// the config may override the table for a unit with its own calibration sheet.
struct SensorCalibration {
  SensorModel model = SensorModel::kVlp16;
  int laser_count = 16;
  double distance_resolution_m = 0.002;
  std::array<LaserCalibration, kMaxLasers> lasers{};
};

// Firing timing, from the manuals' timing tables.
struct FiringTiming {
  int lasers_per_sequence = 16;  // lasers that fire in one sequence
  int sequences_per_block = 2;   // firing sequences packed into one 32-channel data block
  double laser_spacing_us = 2.304;
  double sequence_period_us = 55.296;
};

FiringTiming firing_timing(SensorModel model);
SensorCalibration default_calibration(SensorModel model);

// Duration of one data block (the azimuth step between consecutive firings) [us].
double block_duration_us(SensorModel model);
// Time between consecutive data packets in the given return mode [us].
double packet_period_us(SensorModel model, ReturnMode mode);

// The product-id byte (factory byte 2) that the manual assigns to the model.
std::uint8_t product_id(SensorModel model);
// The model a product-id byte names, if any.
std::optional<SensorModel> model_from_product_id(std::uint8_t id);

std::string_view model_name(SensorModel model);  // "vlp16", "puck-hires", "hdl32e"
std::optional<SensorModel> parse_model_name(std::string_view name);
std::string_view return_mode_name(ReturnMode mode);
std::optional<ReturnMode> return_mode_from_byte(std::uint8_t byte);

}  // namespace sightline
