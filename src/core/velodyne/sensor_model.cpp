#include "sightline/velodyne/sensor_model.hpp"

namespace sightline {
namespace {

// VLP-16 User Manual 63-9243 Rev D, Table 9-1: elevation [deg] and vertical correction [mm]
// by laser id (firing order).
constexpr std::array<double, 16> kVlp16ElevationDeg = {-15, 1, -13, 3,  -11, 5,  -9, 7,
                                                       -7,  9, -5,  11, -3,  13, -1, 15};
constexpr std::array<double, 16> kVlp16OffsetMm = {11.2, -0.7, 9.7, -2.2, 8.1, -3.7, 6.6, -5.1,
                                                   5.1,  -6.6, 3.7, -8.1, 2.2, -9.7, 0.7, -11.2};
// Puck Hi-Res (VLP-16 Hi-Res) manual, same table layout: +-10 deg in 1.33 deg steps.
constexpr std::array<double, 16> kHiResElevationDeg = {-10.00, 0.67, -8.67, 2.00, -7.33, 3.33,
                                                       -6.00,  4.67, -4.67, 6.00, -3.33, 7.33,
                                                       -2.00,  8.67, -0.67, 10.00};
constexpr std::array<double, 16> kHiResOffsetMm = {7.4, -0.9, 6.5, -1.8, 5.5, -2.7, 4.6, -3.7,
                                                   3.7, -4.6, 2.7, -5.5, 1.8, -6.5, 0.9, -7.4};
// HDL-32E User Manual, laser elevation table (laser id order); no vertical corrections.
constexpr std::array<double, 32> kHdl32ElevationDeg = {
    -30.67, -9.33,  -29.33, -8.00,  -28.00, -6.67,  -26.67, -5.33,  -25.33, -4.00,  -24.00,
    -2.67,  -22.67, -1.33,  -21.33, 0.00,   -20.00, 1.33,   -18.67, 2.67,   -17.33, 4.00,
    -16.00, 5.33,   -14.67, 6.67,   -13.33, 8.00,   -12.00, 9.33,   -10.67, 10.67};

template <std::size_t N>
SensorCalibration make_calibration(SensorModel model, const std::array<double, N>& elevation_deg,
                                   const std::array<double, N>* offset_mm) {
  SensorCalibration cal;
  cal.model = model;
  cal.laser_count = static_cast<int>(N);
  cal.distance_resolution_m = 0.002;
  for (std::size_t i = 0; i < N; ++i) {
    cal.lasers[i].elevation_deg = elevation_deg[i];
    cal.lasers[i].vertical_offset_m = offset_mm != nullptr ? (*offset_mm)[i] * 1e-3 : 0.0;
  }
  return cal;
}

}  // namespace

FiringTiming firing_timing(SensorModel model) {
  switch (model) {
    case SensorModel::kHdl32e:
      // HDL-32E manual: 32 lasers 1.152 us apart, one firing per block every 46.08 us.
      return FiringTiming{32, 1, 1.152, 46.08};
    case SensorModel::kVlp16:
    case SensorModel::kPuckHiRes:
      break;
  }
  // VLP-16 manual section 8.1: 16 firings of 2.304 us, then an 18.432 us recharge.
  return FiringTiming{16, 2, 2.304, 55.296};
}

SensorCalibration default_calibration(SensorModel model) {
  switch (model) {
    case SensorModel::kPuckHiRes:
      return make_calibration(model, kHiResElevationDeg, &kHiResOffsetMm);
    case SensorModel::kHdl32e:
      return make_calibration<32>(model, kHdl32ElevationDeg, nullptr);
    case SensorModel::kVlp16:
      break;
  }
  return make_calibration(SensorModel::kVlp16, kVlp16ElevationDeg, &kVlp16OffsetMm);
}

double block_duration_us(SensorModel model) {
  const FiringTiming t = firing_timing(model);
  return t.sequence_period_us * t.sequences_per_block;
}

double packet_period_us(SensorModel model, ReturnMode mode) {
  // 12 blocks a packet; in dual-return mode two blocks carry the same firing.
  const double blocks = mode == ReturnMode::kDual ? 6.0 : 12.0;
  return blocks * block_duration_us(model);
}

std::uint8_t product_id(SensorModel model) {
  switch (model) {
    case SensorModel::kHdl32e:
      return 0x21;
    case SensorModel::kPuckHiRes:
      return 0x24;
    case SensorModel::kVlp16:
      break;
  }
  return 0x22;
}

std::optional<SensorModel> model_from_product_id(std::uint8_t id) {
  switch (id) {
    case 0x21:
      return SensorModel::kHdl32e;
    case 0x22:
      return SensorModel::kVlp16;
    case 0x24:
      return SensorModel::kPuckHiRes;
    default:
      return std::nullopt;
  }
}

std::string_view model_name(SensorModel model) {
  switch (model) {
    case SensorModel::kPuckHiRes:
      return "puck-hires";
    case SensorModel::kHdl32e:
      return "hdl32e";
    case SensorModel::kVlp16:
      break;
  }
  return "vlp16";
}

std::optional<SensorModel> parse_model_name(std::string_view name) {
  if (name == "vlp16" || name == "puck-lite") return SensorModel::kVlp16;
  if (name == "puck-hires" || name == "vlp16-hires") return SensorModel::kPuckHiRes;
  if (name == "hdl32e") return SensorModel::kHdl32e;
  return std::nullopt;
}

std::string_view return_mode_name(ReturnMode mode) {
  switch (mode) {
    case ReturnMode::kLast:
      return "last";
    case ReturnMode::kDual:
      return "dual";
    case ReturnMode::kStrongest:
      break;
  }
  return "strongest";
}

std::optional<ReturnMode> return_mode_from_byte(std::uint8_t byte) {
  switch (byte) {
    case 0x37:
      return ReturnMode::kStrongest;
    case 0x38:
      return ReturnMode::kLast;
    case 0x39:
      return ReturnMode::kDual;
    default:
      return std::nullopt;
  }
}

}  // namespace sightline
