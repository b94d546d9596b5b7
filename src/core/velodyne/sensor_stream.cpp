#include "sightline/velodyne/sensor_stream.hpp"

#include <algorithm>
#include <cmath>

namespace sightline {

namespace {
// Slowest and fastest motor settings of any supported model, with margin [RPM].
constexpr double kMinRpm = 200.0;
constexpr double kMaxRpm = 1400.0;
// Beyond this the azimuth may have wrapped unseen: timing says nothing about the model.
constexpr std::int64_t kMaxComparableGapUs = 100'000;
}  // namespace

SensorStream::SensorStream(const SensorStreamOptions& options)
    : options_(options), decoder_(options.calibration, options.range), assembler_([&] {
        ScanAssemblerOptions a = options.assembler;
        a.ring_count = options.calibration.laser_count;
        return a;
      }()) {}

bool SensorStream::admit(std::span<const std::uint8_t> payload, PacketHeader& header) {
  switch (read_packet_header(payload, header)) {
    case PacketError::kNone:
      break;
    case PacketError::kWrongSize:
      ++counters_.wrong_size;
      ++counters_.malformed_packets;
      return false;
    case PacketError::kBadBlockFlag:
      ++counters_.bad_block_flag;
      ++counters_.malformed_packets;
      return false;
    case PacketError::kUnknownReturnMode:
      ++counters_.unknown_return_mode;
      ++counters_.malformed_packets;
      return false;
    case PacketError::kAzimuthOutOfRange:
    case PacketError::kAzimuthJump:
      ++counters_.bad_azimuth;
      ++counters_.malformed_packets;
      return false;
  }
  if (header.product_id != product_id(options_.calibration.model) && !warnings_.product_mismatch) {
    warnings_.product_mismatch = true;
    warnings_.product_id_seen = header.product_id;
  }
  if (return_mode_ && *return_mode_ != header.return_mode) warnings_.return_mode_changed = true;
  return_mode_ = header.return_mode;
  return true;
}

SensorStream::Fit SensorStream::timing_fit(const PacketHeader& previous,
                                           const PacketHeader& current, SensorModel model) const {
  if (previous.return_mode != current.return_mode) return Fit::kUnknown;
  const std::int64_t dt_us = forward_us(previous, current);
  if (dt_us <= 0 || dt_us > kMaxComparableGapUs) return Fit::kUnknown;
  const double period = packet_period_us(model, current.return_mode);
  // Consecutive packets are a whole number of packet periods apart (more than one if some
  // were lost).
  const double periods = static_cast<double>(dt_us) / period;
  const double whole = std::round(periods);
  const bool spacing_fits = whole >= 1.0 && std::abs(periods - whole) < 0.1;
  // The rotation between packets, spread over the model's block duration, must equal the
  // azimuth step seen inside the packet.
  int turn = current.first_azimuth_cdeg - previous.first_azimuth_cdeg;
  if (turn < 0) turn += velodyne_layout::kAzimuthUnitsPerTurn;
  const double rate_cdeg_per_us = turn / static_cast<double>(dt_us);
  const double predicted_step = rate_cdeg_per_us * block_duration_us(model);
  const double tolerance = std::max(2.0, 0.15 * predicted_step);
  const bool step_fits = std::abs(predicted_step - current.block_step_cdeg) <= tolerance;
  const double rpm = rate_cdeg_per_us * 1e6 / 36000.0 * 60.0;
  const bool rpm_fits = rpm >= kMinRpm && rpm <= kMaxRpm;
  return spacing_fits && step_fits && rpm_fits ? Fit::kFits : Fit::kOther;
}

void SensorStream::hold(std::span<const std::uint8_t> payload, const PacketHeader& header,
                        double host_time_s, std::uint32_t index) {
  std::copy(payload.begin(), payload.end(), held_.bytes.begin());
  held_.header = header;
  held_.host_time_s = host_time_s;
  held_.packet_index = index;
  held_.valid = true;
}

std::optional<SensorModel> SensorStream::model_fitting(const PacketHeader& previous,
                                                       const PacketHeader& current) const {
  // The Puck Hi-Res fires like a VLP-16, so timing tells only these two families apart.
  for (SensorModel m : {SensorModel::kVlp16, SensorModel::kHdl32e}) {
    if (timing_fit(previous, current, m) == Fit::kFits) return m;
  }
  return std::nullopt;
}

std::uint32_t SensorStream::count_lost(const PacketHeader& header) {
  if (!have_decoded_) return 0;
  const std::int64_t dt_us = forward_us(last_decoded_, header);
  const double period = packet_period_us(options_.calibration.model, header.return_mode);
  int turn = header.first_azimuth_cdeg - last_decoded_.first_azimuth_cdeg;
  if (turn < 0) turn += velodyne_layout::kAzimuthUnitsPerTurn;
  if (dt_us > 0 && dt_us <= kMaxComparableGapUs) {
    rotation_cdeg_ += turn;
    rotation_time_us_ += static_cast<double>(dt_us);
  }
  const double periods = static_cast<double>(dt_us) / period;
  if (periods < 1.5) return 0;
  const auto lost = static_cast<std::uint32_t>(std::lround(periods) - 1);
  counters_.lost_packets += lost;
  ++counters_.gap_events;
  return lost;
}

double SensorStream::rpm_estimate() const {
  if (rotation_time_us_ <= 0.0) return 0.0;
  return rotation_cdeg_ / rotation_time_us_ * 1e6 / 36000.0 * 60.0;
}

}  // namespace sightline
