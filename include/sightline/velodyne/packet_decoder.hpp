#pragma once
// Velodyne data packet -> points. A pure function of the bytes, the calibration and the hour the
// packet belongs to: no I/O, no clock, no allocation after construction.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "sightline/velodyne/lidar_point.hpp"
#include "sightline/velodyne/packet_layout.hpp"
#include "sightline/velodyne/sensor_model.hpp"

namespace sightline {

inline constexpr int kMaxPointsPerPacket = 384;
inline constexpr int kMaxFiringsPerPacket = 24;

enum class PacketError : std::uint8_t {
  kNone,
  kWrongSize,          // not the 1206-byte data payload
  kBadBlockFlag,       // a block does not start with FF EE
  kUnknownReturnMode,  // factory byte 1 is not 0x37, 0x38 or 0x39
  kAzimuthOutOfRange,  // a block azimuth >= 36000
  kAzimuthJump,        // consecutive blocks more than 2 deg apart: corrupt
};
const char* packet_error_name(PacketError error);

// The fields a stream needs before it decides to decode a packet.
struct PacketHeader {
  std::uint32_t timestamp_us = 0;  // microseconds past the hour of the first firing
  std::uint16_t first_azimuth_cdeg = 0;
  // Mean azimuth advance between consecutive firings' blocks (pairs in dual mode) [0.01 deg].
  double block_step_cdeg = 0.0;
  ReturnMode return_mode = ReturnMode::kStrongest;
  std::uint8_t product_id = 0;
};

// Validates the structure of a data packet and reads its header. Never reads past `bytes`.
PacketError read_packet_header(std::span<const std::uint8_t> bytes, PacketHeader& header);

// One firing sequence (one column of the organised scan).
struct FiringInfo {
  double time_s = 0.0;       // time of the sequence's first laser
  float azimuth_deg = 0.0F;  // azimuth at the sequence's first laser
  std::uint16_t first_point = 0;
  std::uint16_t point_count = 0;
  std::uint32_t return_mask = 0;  // bit r set: ring r has a return
};

struct DecodedPacket {
  PacketHeader header;
  double time_s = 0.0;  // absolute time of the packet timestamp
  int point_count = 0;
  int firing_count = 0;
  std::array<LidarPoint, kMaxPointsPerPacket> points;
  std::array<FiringInfo, kMaxFiringsPerPacket> firings;
};

struct RangeGate {
  double min_range_m = 0.4;
  double max_range_m = 130.0;
};

// Start of the hour (absolute seconds) that places `timestamp_us` nearest to `host_time_s`.
double nearest_hour_start_s(std::uint32_t timestamp_us, double host_time_s);

class PacketDecoder {
 public:
  PacketDecoder(const SensorCalibration& calibration, RangeGate gate);

  // Decodes one packet that read_packet_header accepted. `hour_start_s` is the absolute start of
  // the hour its timestamp counts from.
  PacketError decode(std::span<const std::uint8_t> bytes, double hour_start_s,
                     DecodedPacket& out) const;

  // Decodes a packet whose header read_packet_header has just read and accepted.
  void decode_checked(std::span<const std::uint8_t> bytes, const PacketHeader& header,
                      double hour_start_s, DecodedPacket& out) const;

  const SensorCalibration& calibration() const { return calibration_; }

 private:
  static constexpr int kChannels = velodyne_layout::kChannelsPerBlock;
  // Per-channel constants of a block, one array per field so that the loops over the 32
  // channels of a block vectorise.
  struct ChannelTables {
    std::array<float, kChannels> cos_elevation{};
    std::array<float, kChannels> sin_elevation{};
    std::array<float, kChannels> vertical_offset_m{};
    std::array<float, kChannels> block_fraction{};  // time into the block / block duration
    std::array<double, kChannels> offset_in_block_s{};
    std::array<std::uint32_t, kChannels> ring_bit{};  // 1 << ring
    // 1 << channel: a table, because SSE2 has no per-lane variable shift to vectorise it.
    std::array<std::uint32_t, kChannels> channel_bit{};
    // The point's last four bytes (intensity, ring, return type, firing) with only the ring
    // and the firing's place in the block filled in.
    std::array<std::uint32_t, kChannels> tail{};
  };
  // One block's candidate points, one array per field: every channel is computed, return or
  // not, in loops the compiler vectorises, and only the kept ones are copied out.
  struct BlockPoints {
    alignas(32) std::array<float, kChannels> x;
    alignas(32) std::array<float, kChannels> y;
    alignas(32) std::array<float, kChannels> z;
    alignas(32) std::array<float, kChannels> range_m;
    alignas(32) std::array<float, kChannels> azimuth_deg;
    alignas(32) std::array<std::int32_t, kChannels> distance;
    alignas(32) std::array<std::uint32_t, kChannels> intensity;
    alignas(32) std::array<std::uint32_t, kChannels> tail;
    std::uint32_t kept = 0;                    // bit c: channel c passed the range gate
    std::array<std::uint32_t, 2> ring_mask{};  // per sequence: bit r set if ring r has a point
  };

  void start_firings(int azimuth_cdeg, int step_cdeg, double block_time_s,
                     DecodedPacket& out) const;
  void decode_single(const std::uint8_t* bytes, DecodedPacket& out) const;
  template <int kSequences, int kLasers>
  void decode_single_as(const std::uint8_t* bytes, DecodedPacket& out) const;
  void decode_dual(const std::uint8_t* bytes, DecodedPacket& out) const;
  struct CosSin {
    float cos = 1.0F;
    float sin = 0.0F;
  };
  // What the channel loop writes to, held in locals so the compiler keeps it in registers.
  struct PointSink {
    LidarPoint* points;
    int count;
    std::uint32_t* masks;
  };
  // Direction, azimuth step and time of one block's first firing.
  struct BlockFrame {
    float cos_azimuth = 1.0F;
    float sin_azimuth = 0.0F;
    float azimuth_deg = 0.0F;
    float step_deg = 0.0F;
    float step_rad = 0.0F;
    double time_s = 0.0;
    int first_firing = 0;
  };
  BlockFrame block_frame(int azimuth_cdeg, int step_cdeg, double time_s, int first_firing) const;
  void block_points(const BlockFrame& frame, const std::uint8_t* channels, std::uint32_t tail,
                    BlockPoints& out) const;
  void emit_point(const BlockPoints& block, int c, double block_time_s, PointSink& sink) const;
  void finish_packet(const PointSink& sink, DecodedPacket& out) const;

  SensorCalibration calibration_;
  FiringTiming timing_;
  float distance_resolution_;
  std::uint16_t min_distance_;  // range gate in raw distance counts
  std::uint16_t max_distance_;
  double block_duration_s_;
  double sequence_period_s_;
  ChannelTables channels_;
  std::vector<CosSin> trig_;  // per 0.01 deg of azimuth
};

}  // namespace sightline
