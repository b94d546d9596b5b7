#pragma once
// The stateful half of decoding: validates each data packet, checks that the stream really comes
// from the configured model (by its timing and azimuth step, since product bytes lie), finds
// lost, duplicated and reordered packets, and feeds decoded packets to the scan assembler.
// Pure: no I/O, no clock (the caller passes each packet's host receive time), and no allocation
// after construction.

#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include "sightline/velodyne/packet_decoder.hpp"
#include "sightline/velodyne/packet_layout.hpp"
#include "sightline/velodyne/scan_assembler.hpp"

namespace sightline {

struct SensorStreamOptions {
  SensorCalibration calibration = default_calibration(SensorModel::kVlp16);
  RangeGate range;
  ScanAssemblerOptions assembler;
  // After verification, this many packets in a row that do not fit the model mean the sensor
  // (or the capture) is another model: decoding stops until the timing fits again.
  int mismatch_tolerance = 8;
};

struct StreamCounters {
  std::uint64_t data_packets = 0;  // every payload offered on the data port
  std::uint64_t decoded_packets = 0;
  std::uint64_t malformed_packets = 0;  // sum of the per-reason counts below
  std::uint64_t wrong_size = 0;
  std::uint64_t bad_block_flag = 0;
  std::uint64_t unknown_return_mode = 0;
  std::uint64_t bad_azimuth = 0;
  std::uint64_t model_mismatch_packets = 0;  // valid packets whose timing is another model's
  std::uint64_t duplicate_packets = 0;
  std::uint64_t reordered_packets = 0;  // arrived older than one already decoded: skipped
  std::uint64_t lost_packets = 0;       // inferred from timestamp gaps
  std::uint64_t gap_events = 0;
  std::uint64_t points = 0;
  std::uint64_t scans = 0;
};

// Things a caller reports once (never per packet).
struct StreamWarnings {
  bool product_mismatch = false;  // product byte names another model than configured
  std::uint8_t product_id_seen = 0;
  bool model_mismatch = false;  // timing and azimuth step do not fit the configured model
  std::optional<SensorModel> timing_suggests;
  bool return_mode_changed = false;
};

class SensorStream {
 public:
  explicit SensorStream(const SensorStreamOptions& options);

  // Offers one UDP payload from the data port, received at host_time_s (the pcap record or
  // kernel timestamp, absolute seconds). Calls on_scan(const Scan&) for each completed scan.
  template <class OnScan>
  void push(std::span<const std::uint8_t> payload, double host_time_s, std::uint32_t packet_index,
            OnScan&& on_scan);
  // End of stream: decodes a packet still waiting for verification if its product byte names
  // the configured model, then emits the scan in progress as partial.
  template <class OnScan>
  void finish(OnScan&& on_scan);

  const StreamCounters& counters() const { return counters_; }
  const StreamWarnings& warnings() const { return warnings_; }
  bool model_verified() const { return verified_; }
  std::optional<ReturnMode> return_mode() const { return return_mode_; }
  // Mean rotation rate over the decoded stream [revolutions per minute], 0 before two packets.
  double rpm_estimate() const;
  const PacketDecoder& decoder() const { return decoder_; }

 private:
  enum class Fit { kUnknown, kFits, kOther };
  struct Held {
    std::array<std::uint8_t, velodyne_layout::kDataPacketSize> bytes{};
    PacketHeader header;
    double host_time_s = 0.0;
    std::uint32_t packet_index = 0;
    bool valid = false;
  };

  // Classifies the packet before anything is decoded; returns false if it is to be skipped.
  bool admit(std::span<const std::uint8_t> payload, PacketHeader& header);
  Fit timing_fit(const PacketHeader& previous, const PacketHeader& current,
                 SensorModel model) const;
  std::optional<SensorModel> model_fitting(const PacketHeader& previous,
                                           const PacketHeader& current) const;
  void hold(std::span<const std::uint8_t> payload, const PacketHeader& header, double host_time_s,
            std::uint32_t index);
  template <class OnScan>
  void decode_and_assemble(std::span<const std::uint8_t> payload, const PacketHeader& header,
                           double host_time_s, std::uint32_t packet_index, OnScan&& on_scan);
  std::uint32_t count_lost(const PacketHeader& header);
  // Time from a to b going forward on the hour-long timestamp clock [us], in [0, 1 h).
  static std::int64_t forward_us(const PacketHeader& a, const PacketHeader& b) {
    const std::int64_t hour = velodyne_layout::kMicrosecondsPerHour;
    const std::int64_t dt =
        static_cast<std::int64_t>(b.timestamp_us) - static_cast<std::int64_t>(a.timestamp_us);
    return ((dt % hour) + hour) % hour;
  }

  SensorStreamOptions options_;
  PacketDecoder decoder_;
  ScanAssembler assembler_;
  DecodedPacket packet_;
  Held held_;
  StreamCounters counters_;
  StreamWarnings warnings_;
  bool verified_ = false;
  int mismatch_streak_ = 0;
  bool have_previous_ = false;
  PacketHeader previous_;  // last valid packet seen (decoded or not)
  bool have_decoded_ = false;
  PacketHeader last_decoded_;
  std::optional<ReturnMode> return_mode_;
  // For the RPM estimate: unwrapped azimuth and time span of the decoded packets.
  double rotation_cdeg_ = 0.0;
  double rotation_time_us_ = 0.0;
};

template <class OnScan>
void SensorStream::push(std::span<const std::uint8_t> payload, double host_time_s,
                        std::uint32_t packet_index, OnScan&& on_scan) {
  ++counters_.data_packets;
  PacketHeader header;
  if (!admit(payload, header)) return;
  if (have_previous_) {
    const std::int64_t forward = forward_us(previous_, header);
    if (forward == 0 && header.first_azimuth_cdeg == previous_.first_azimuth_cdeg) {
      ++counters_.duplicate_packets;
      return;
    }
    if (forward > velodyne_layout::kMicrosecondsPerHour / 2) {
      ++counters_.reordered_packets;
      return;
    }
  }

  const Fit fit =
      have_previous_ ? timing_fit(previous_, header, options_.calibration.model) : Fit::kUnknown;
  if (fit == Fit::kOther && !warnings_.timing_suggests) {
    warnings_.timing_suggests = model_fitting(previous_, header);
  }
  previous_ = header;
  have_previous_ = true;
  if (!verified_) {
    if (fit != Fit::kFits) {
      if (held_.valid) ++counters_.model_mismatch_packets;  // it never found a partner
      if (fit == Fit::kOther && ++mismatch_streak_ >= 2 && !warnings_.model_mismatch) {
        warnings_.model_mismatch = true;
      }
      hold(payload, header, host_time_s, packet_index);
      return;
    }
    verified_ = true;
    mismatch_streak_ = 0;
    if (held_.valid) {
      held_.valid = false;
      decode_and_assemble(held_.bytes, held_.header, held_.host_time_s, held_.packet_index,
                          on_scan);
    }
  } else if (fit == Fit::kOther) {
    if (++mismatch_streak_ >= options_.mismatch_tolerance) {
      verified_ = false;
      warnings_.model_mismatch = true;
      ++counters_.model_mismatch_packets;
      hold(payload, header, host_time_s, packet_index);
      return;
    }
  } else {
    mismatch_streak_ = 0;
  }
  decode_and_assemble(payload, header, host_time_s, packet_index, on_scan);
}

template <class OnScan>
void SensorStream::decode_and_assemble(std::span<const std::uint8_t> payload,
                                       const PacketHeader& header, double host_time_s,
                                       std::uint32_t packet_index, OnScan&& on_scan) {
  const std::uint32_t lost = count_lost(header);
  const double hour_start = nearest_hour_start_s(header.timestamp_us, host_time_s);
  decoder_.decode_checked(payload, header, hour_start, packet_);
  ++counters_.decoded_packets;
  counters_.points += static_cast<std::uint64_t>(packet_.point_count);
  assembler_.add(packet_, packet_index, lost, [&](const Scan& scan) {
    ++counters_.scans;
    on_scan(scan);
  });
  last_decoded_ = header;
  have_decoded_ = true;
}

template <class OnScan>
void SensorStream::finish(OnScan&& on_scan) {
  if (held_.valid) {
    held_.valid = false;
    const bool named =
        held_.bytes[velodyne_layout::kProductIdOffset] == product_id(options_.calibration.model);
    if (named && !warnings_.model_mismatch) {
      decode_and_assemble(held_.bytes, held_.header, held_.host_time_s, held_.packet_index,
                          on_scan);
    } else {
      ++counters_.model_mismatch_packets;
    }
  }
  assembler_.flush([&](const Scan& scan) {
    ++counters_.scans;
    on_scan(scan);
  });
}

}  // namespace sightline
