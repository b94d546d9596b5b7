#include "sightline/velodyne/packet_decoder.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sightline/velodyne/packet_layout.hpp"

namespace sightline {
namespace {

using namespace velodyne_layout;

constexpr double kRadPerCdeg = std::numbers::pi / 18000.0;
// More than 2 deg between consecutive blocks is no rotation speed a Velodyne has (a VLP-16 at
// 1200 RPM moves 0.8 deg a block, an HDL-32E 0.33 deg): the azimuth field is corrupt.
constexpr int kMaxBlockStepCdeg = 200;

// Channels are emitted in order and each sequence's channels are contiguous, so a firing's
// points end where the next firing's begin.
void count_firing_points(DecodedPacket& out) {
  for (int f = 0; f < out.firing_count; ++f) {
    const int end = f + 1 < out.firing_count ? out.firings[f + 1].first_point : out.point_count;
    out.firings[f].point_count = static_cast<std::uint16_t>(end - out.firings[f].first_point);
  }
}

int wrap_cdeg(int diff) {
  return diff < 0 ? diff + kAzimuthUnitsPerTurn : diff;
}

std::uint16_t block_azimuth(const std::uint8_t* bytes, int block) {
  return load_u16le(bytes + block * kBlockSize + kBlockAzimuthOffset);
}

}  // namespace

const char* packet_error_name(PacketError error) {
  switch (error) {
    case PacketError::kNone:
      return "none";
    case PacketError::kWrongSize:
      return "wrong size";
    case PacketError::kBadBlockFlag:
      return "bad block flag";
    case PacketError::kUnknownReturnMode:
      return "unknown return mode";
    case PacketError::kAzimuthOutOfRange:
      return "azimuth out of range";
    case PacketError::kAzimuthJump:
      return "azimuth jump";
  }
  return "unknown";
}

PacketError read_packet_header(std::span<const std::uint8_t> bytes, PacketHeader& header) {
  if (bytes.size() != kDataPacketSize) return PacketError::kWrongSize;
  const std::uint8_t* p = bytes.data();
  for (int b = 0; b < kBlocksPerPacket; ++b) {
    if (load_u16le(p + b * kBlockSize) != kUpperBlockFlag) return PacketError::kBadBlockFlag;
    if (block_azimuth(p, b) >= kAzimuthUnitsPerTurn) return PacketError::kAzimuthOutOfRange;
  }
  const auto mode = return_mode_from_byte(p[kReturnModeOffset]);
  if (!mode) return PacketError::kUnknownReturnMode;
  const int stride = *mode == ReturnMode::kDual ? 2 : 1;
  int total = 0;
  for (int b = stride; b < kBlocksPerPacket; b += stride) {
    const int step = wrap_cdeg(block_azimuth(p, b) - block_azimuth(p, b - stride));
    if (step > kMaxBlockStepCdeg) return PacketError::kAzimuthJump;
    total += step;
  }
  header.timestamp_us = load_u32le(p + kTimestampOffset);
  header.first_azimuth_cdeg = block_azimuth(p, 0);
  header.block_step_cdeg = static_cast<double>(total) / (kBlocksPerPacket / stride - 1);
  header.return_mode = *mode;
  header.product_id = p[kProductIdOffset];
  return PacketError::kNone;
}

double nearest_hour_start_s(std::uint32_t timestamp_us, double host_time_s) {
  const double hour = std::floor(host_time_s / 3600.0) * 3600.0;
  const double candidate = hour + timestamp_us * 1e-6;
  if (candidate - host_time_s > 1800.0) return hour - 3600.0;
  if (host_time_s - candidate > 1800.0) return hour + 3600.0;
  return hour;
}

PacketDecoder::PacketDecoder(const SensorCalibration& calibration, RangeGate gate)
    : calibration_(calibration),
      timing_(firing_timing(calibration.model)),
      distance_resolution_(static_cast<float>(calibration.distance_resolution_m)),
      min_distance_(static_cast<std::uint16_t>(std::clamp(
          std::ceil(gate.min_range_m / calibration.distance_resolution_m), 1.0, 65535.0))),
      max_distance_(static_cast<std::uint16_t>(std::clamp(
          std::floor(gate.max_range_m / calibration.distance_resolution_m), 0.0, 65535.0))),
      block_duration_s_(block_duration_us(calibration.model) * 1e-6),
      sequence_period_s_(firing_timing(calibration.model).sequence_period_us * 1e-6),
      trig_(kAzimuthUnitsPerTurn + 1) {
  for (int i = 0; i <= kAzimuthUnitsPerTurn; ++i) {
    trig_[i].cos = static_cast<float>(std::cos(i * kRadPerCdeg));
    trig_[i].sin = static_cast<float>(std::sin(i * kRadPerCdeg));
  }
  // Rings count up from the lowest elevation, whatever the firing order.
  const int lasers = calibration_.laser_count;
  std::array<int, kMaxLasers> order{};
  for (int i = 0; i < lasers; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.begin() + lasers, [&](int a, int b) {
    return calibration_.lasers[a].elevation_deg < calibration_.lasers[b].elevation_deg;
  });
  std::array<std::uint8_t, kMaxLasers> ring_of_laser{};
  for (int r = 0; r < lasers; ++r) ring_of_laser[order[r]] = static_cast<std::uint8_t>(r);

  const double block_us = timing_.sequence_period_us * timing_.sequences_per_block;
  for (int c = 0; c < kChannelsPerBlock; ++c) {
    const int laser = c % timing_.lasers_per_sequence;
    const int sequence = c / timing_.lasers_per_sequence;
    const double elevation = calibration_.lasers[laser].elevation_deg * std::numbers::pi / 180.0;
    ChannelGeometry& g = channels_[c];
    g.cos_elevation = static_cast<float>(std::cos(elevation));
    g.sin_elevation = static_cast<float>(std::sin(elevation));
    g.vertical_offset_m = static_cast<float>(calibration_.lasers[laser].vertical_offset_m);
    g.ring = ring_of_laser[laser];
    g.sequence_in_block = static_cast<std::uint8_t>(sequence);
    const double offset_us =
        sequence * timing_.sequence_period_us + laser * timing_.laser_spacing_us;
    g.offset_in_block_s = offset_us * 1e-6;
    g.block_fraction = static_cast<float>(offset_us / block_us);
  }
}

PacketError PacketDecoder::decode(std::span<const std::uint8_t> bytes, double hour_start_s,
                                  DecodedPacket& out) const {
  PacketHeader header;
  const PacketError error = read_packet_header(bytes, header);
  if (error != PacketError::kNone) return error;
  decode_checked(bytes, header, hour_start_s, out);
  return PacketError::kNone;
}

void PacketDecoder::decode_checked(std::span<const std::uint8_t> bytes, const PacketHeader& header,
                                   double hour_start_s, DecodedPacket& out) const {
  out.header = header;
  out.time_s = hour_start_s + out.header.timestamp_us * 1e-6;
  out.point_count = 0;
  out.firing_count = 0;
  if (out.header.return_mode == ReturnMode::kDual) {
    decode_dual(bytes.data(), out);
  } else {
    decode_single(bytes.data(), out);
  }
}

// Inlined into the channel loops: most channels indoors have no return, and a call per channel
// would cost more than the test that skips it. The point is built in a local and stored whole,
// so that its byte fields do not make the compiler reload the tables (a char store may alias).
// Returns the ring bit of the point, 0 if there was none.
[[gnu::always_inline]] inline std::uint32_t PacketDecoder::emit_point(const std::uint8_t* channel,
                                                                      const ChannelGeometry& g,
                                                                      const BlockFrame& frame,
                                                                      ReturnType type,
                                                                      PointSink& sink) const {
  const std::uint16_t distance = load_u16le(channel);
  // Gate on raw counts; min_distance >= 1, so a zero distance (no return) never passes.
  if (distance < sink.min_distance || distance > sink.max_distance) return 0;
  const float range = static_cast<float>(distance) * sink.resolution;
  // Rotate the block's direction by the laser's share of the step to the next block. The angle
  // is under 2 deg (read_packet_header rejects larger steps), so cos d = 1 - d^2/2 and
  // sin d = d - d^3/6 are exact to 1e-7 rad.
  const float d = frame.step_rad * g.block_fraction;
  const float d2 = d * d;
  const float cos_d = 1.0F - 0.5F * d2;
  const float sin_d = d - d * d2 * (1.0F / 6.0F);
  const float cos_a = frame.cos_azimuth * cos_d - frame.sin_azimuth * sin_d;
  const float sin_a = frame.sin_azimuth * cos_d + frame.cos_azimuth * sin_d;
  float azimuth_deg = frame.azimuth_deg + frame.step_deg * g.block_fraction;
  if (azimuth_deg >= 360.0F) azimuth_deg -= 360.0F;
  const float horizontal = range * g.cos_elevation;
  LidarPoint p;
  p.time_s = frame.time_s + g.offset_in_block_s;
  p.x = horizontal * cos_a;
  p.y = -horizontal * sin_a;
  p.z = range * g.sin_elevation + g.vertical_offset_m;
  p.range_m = range;
  p.azimuth_deg = azimuth_deg;
  p.intensity = channel[2];
  p.ring = g.ring;
  p.return_type = type;
  p.firing = static_cast<std::uint8_t>(frame.first_firing + g.sequence_in_block);
  sink.points[sink.count++] = p;
  return 1U << g.ring;
}

PacketDecoder::BlockFrame PacketDecoder::block_frame(int azimuth_cdeg, int step_cdeg, double time_s,
                                                     int first_firing) const {
  BlockFrame f;
  f.cos_azimuth = trig_[azimuth_cdeg].cos;
  f.sin_azimuth = trig_[azimuth_cdeg].sin;
  f.azimuth_deg = static_cast<float>(azimuth_cdeg) * 0.01F;
  f.step_deg = static_cast<float>(step_cdeg) * 0.01F;
  f.step_rad = static_cast<float>(step_cdeg * kRadPerCdeg);
  f.time_s = time_s;
  f.first_firing = first_firing;
  return f;
}

void PacketDecoder::start_firings(int azimuth_cdeg, int step_cdeg, double block_time_s,
                                  DecodedPacket& out) const {
  const int sequences = timing_.sequences_per_block;
  for (int s = 0; s < sequences; ++s) {
    FiringInfo& f = out.firings[out.firing_count++];
    f.time_s = block_time_s + s * sequence_period_s_;
    int azimuth = azimuth_cdeg + step_cdeg * s / sequences;
    if (azimuth >= kAzimuthUnitsPerTurn) azimuth -= kAzimuthUnitsPerTurn;
    f.azimuth_deg = static_cast<float>(azimuth) * 0.01F;
  }
}

void PacketDecoder::decode_single(const std::uint8_t* bytes, DecodedPacket& out) const {
  // Trip counts known at compile time let the compiler keep the block frame in registers.
  if (timing_.sequences_per_block == 2 && timing_.lasers_per_sequence == 16) {
    decode_single_as<2, 16>(bytes, out);
  } else {
    decode_single_as<1, 32>(bytes, out);
  }
}

template <int kSequences, int kLasers>
void PacketDecoder::decode_single_as(const std::uint8_t* bytes, DecodedPacket& out) const {
  const ReturnType type =
      out.header.return_mode == ReturnMode::kLast ? ReturnType::kLast : ReturnType::kStrongest;
  std::array<std::uint32_t, kMaxFiringsPerPacket> masks{};
  PointSink sink{out.points.data(),   0, masks.data(), min_distance_, max_distance_,
                 distance_resolution_};
  int step = 0;
  for (int b = 0; b < kBlocksPerPacket; ++b) {
    const std::uint16_t azimuth = block_azimuth(bytes, b);
    // The last block has no successor: it keeps the previous block's step.
    if (b + 1 < kBlocksPerPacket) step = wrap_cdeg(block_azimuth(bytes, b + 1) - azimuth);
    const std::uint8_t* channels = bytes + b * kBlockSize + kBlockChannelsOffset;
    const BlockFrame frame =
        block_frame(azimuth, step, out.time_s + b * block_duration_s_, out.firing_count);
    start_firings(azimuth, step, frame.time_s, out);
    for (int s = 0; s < kSequences; ++s) {
      out.firings[frame.first_firing + s].first_point = static_cast<std::uint16_t>(sink.count);
      std::uint32_t mask = 0;
      for (int l = 0; l < kLasers; ++l) {
        const int c = s * kLasers + l;
        mask |= emit_point(channels + c * kChannelSize, channels_[c], frame, type, sink);
      }
      masks[frame.first_firing + s] = mask;
    }
  }
  finish_packet(sink, out);
}

void PacketDecoder::decode_dual(const std::uint8_t* bytes, DecodedPacket& out) const {
  const int sequences = timing_.sequences_per_block;
  const int lasers = timing_.lasers_per_sequence;
  std::array<std::uint32_t, kMaxFiringsPerPacket> masks{};
  PointSink sink{out.points.data(),   0, masks.data(), min_distance_, max_distance_,
                 distance_resolution_};
  int step = 0;
  for (int b = 0; b < kBlocksPerPacket; b += 2) {
    // The even block holds the last return, the odd one the strongest (or second strongest).
    const std::uint16_t azimuth = block_azimuth(bytes, b);
    if (b + 2 < kBlocksPerPacket) step = wrap_cdeg(block_azimuth(bytes, b + 2) - azimuth);
    const std::uint8_t* last = bytes + b * kBlockSize + kBlockChannelsOffset;
    const std::uint8_t* strongest = last + kBlockSize;
    const BlockFrame frame =
        block_frame(azimuth, step, out.time_s + (b / 2) * block_duration_s_, out.firing_count);
    start_firings(azimuth, step, frame.time_s, out);
    for (int s = 0; s < sequences; ++s) {
      const int first = s * lasers;
      out.firings[frame.first_firing + s].first_point = static_cast<std::uint16_t>(sink.count);
      std::uint32_t mask = 0;
      for (int c = first; c < first + lasers; ++c) {
        const ChannelGeometry& g = channels_[c];
        const std::uint8_t* l = last + c * kChannelSize;
        const std::uint8_t* st = strongest + c * kChannelSize;
        if (load_u16le(l) == load_u16le(st)) {
          mask |= emit_point(l, g, frame, ReturnType::kBoth, sink);
        } else {
          mask |= emit_point(l, g, frame, ReturnType::kLast, sink);
          mask |= emit_point(st, g, frame, ReturnType::kStrongest, sink);
        }
      }
      masks[frame.first_firing + s] = mask;
    }
  }
  finish_packet(sink, out);
}

void PacketDecoder::finish_packet(const PointSink& sink, DecodedPacket& out) const {
  out.point_count = sink.count;
  for (int f = 0; f < out.firing_count; ++f) out.firings[f].return_mask = sink.masks[f];
  count_firing_points(out);
}

}  // namespace sightline
