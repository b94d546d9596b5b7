#include "sightline/velodyne/packet_decoder.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <numbers>

#include "sightline/velodyne/packet_layout.hpp"
#include "sightline/velodyne/vector_clones.hpp"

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

// The last four bytes of a LidarPoint (intensity, ring, return type, firing) as one word, so
// that the per-point work adds the intensity to a constant instead of storing four bytes.
static_assert(offsetof(LidarPoint, firing) == offsetof(LidarPoint, intensity) + 3 &&
                  offsetof(LidarPoint, ring) == offsetof(LidarPoint, intensity) + 1 &&
                  offsetof(LidarPoint, return_type) == offsetof(LidarPoint, intensity) + 2,
              "the tail word covers the point's four byte fields");
std::uint32_t point_tail(std::uint8_t intensity, std::uint8_t ring, ReturnType type, int firing) {
  LidarPoint p{};
  p.intensity = intensity;
  p.ring = ring;
  p.return_type = type;
  p.firing = static_cast<std::uint8_t>(firing);
  std::uint32_t tail = 0;
  std::memcpy(&tail, &p.intensity, sizeof tail);
  return tail;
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
    ChannelTables& t = channels_;
    t.cos_elevation[c] = static_cast<float>(std::cos(elevation));
    t.sin_elevation[c] = static_cast<float>(std::sin(elevation));
    t.vertical_offset_m[c] = static_cast<float>(calibration_.lasers[laser].vertical_offset_m);
    t.ring_bit[c] = 1U << ring_of_laser[laser];
    t.channel_bit[c] = 1U << c;
    t.tail[c] = point_tail(0, ring_of_laser[laser], static_cast<ReturnType>(0), sequence);
    const double offset_us =
        sequence * timing_.sequence_period_us + laser * timing_.laser_spacing_us;
    t.offset_in_block_s[c] = offset_us * 1e-6;
    t.block_fraction[c] = static_cast<float>(offset_us / block_us);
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

// Whether a channel has a return is as good as random, so every channel of a block is computed
// without a branch, in loops the compiler vectorises, and the range gate only decides which
// points are copied out. That costs less than scalar maths and a mispredicted branch per point.
// `tail` holds the return type and the block's first firing.
SIGHTLINE_VECTOR_CLONES
void PacketDecoder::block_points(const BlockFrame& frame, const std::uint8_t* channels,
                                 std::uint32_t tail, BlockPoints& out) const {
  // The byte layout (3-byte stride) does not vectorise: gather it first.
#pragma GCC unroll 32
  for (int c = 0; c < kChannels; ++c) {
    out.distance[c] = load_u16le(channels + c * kChannelSize);
    out.intensity[c] = channels[c * kChannelSize + 2];
  }
  // Locals, so that the compiler need not reload them after every store to `out`.
  const ChannelTables& t = channels_;
  const float cos_azimuth = frame.cos_azimuth;
  const float sin_azimuth = frame.sin_azimuth;
  const float azimuth_deg = frame.azimuth_deg;
  const float step_deg = frame.step_deg;
  const float step_rad = frame.step_rad;
  const float resolution = distance_resolution_;
  // min_distance >= 1, so a zero distance (no return) never passes.
  const std::int32_t min_distance = min_distance_;
  const std::int32_t max_distance = max_distance_;
  std::array<std::uint32_t, kChannels> kept_bit;
  std::array<std::uint32_t, kChannels> ring_bit;
  for (int c = 0; c < kChannels; ++c) {
    // Rotate the block's direction by the laser's share of the step to the next block. The
    // angle is under 2 deg (read_packet_header rejects larger steps), so cos d = 1 - d^2/2 and
    // sin d = d - d^3/6 are exact to 1e-7 rad.
    const float d = step_rad * t.block_fraction[c];
    const float d2 = d * d;
    const float cos_d = 1.0F - 0.5F * d2;
    const float sin_d = d - d * d2 * (1.0F / 6.0F);
    const float cos_a = cos_azimuth * cos_d - sin_azimuth * sin_d;
    const float sin_a = sin_azimuth * cos_d + cos_azimuth * sin_d;
    const std::int32_t distance = out.distance[c];
    const float range = static_cast<float>(distance) * resolution;
    const float horizontal = range * t.cos_elevation[c];
    out.x[c] = horizontal * cos_a;
    out.y[c] = -horizontal * sin_a;
    out.z[c] = range * t.sin_elevation[c] + t.vertical_offset_m[c];
    out.range_m[c] = range;
    // May reach past 360 deg: wrapped below (a comparison here stops GCC vectorising).
    out.azimuth_deg[c] = azimuth_deg + step_deg * t.block_fraction[c];
    out.tail[c] = tail + t.tail[c] + out.intensity[c];
    const std::uint32_t all_if_kept =
        0U - static_cast<std::uint32_t>((distance >= min_distance) & (distance <= max_distance));
    kept_bit[c] = t.channel_bit[c] & all_if_kept;
    ring_bit[c] = t.ring_bit[c] & all_if_kept;
  }
  std::uint32_t kept = 0;
  for (int c = 0; c < kChannels; ++c) kept |= kept_bit[c];
  out.kept = kept;
  const int lasers = timing_.lasers_per_sequence;
  for (int s = 0; s < timing_.sequences_per_block; ++s) {
    std::uint32_t rings = 0;
    for (int l = 0; l < lasers; ++l) rings |= ring_bit[s * lasers + l];
    out.ring_mask[s] = rings;
  }
  // Only the block that crosses 0 deg needs the wrap.
  if (azimuth_deg + step_deg >= 360.0F) {
    for (float& a : out.azimuth_deg) a = a >= 360.0F ? a - 360.0F : a;
  }
}

// Copies channel c of the block to the next point.
[[gnu::always_inline]] inline void PacketDecoder::emit_point(const BlockPoints& block, int c,
                                                             double block_time_s,
                                                             PointSink& sink) const {
  LidarPoint& p = sink.points[sink.count++];
  p.time_s = block_time_s + channels_.offset_in_block_s[c];
  p.x = block.x[c];
  p.y = block.y[c];
  p.z = block.z[c];
  p.range_m = block.range_m[c];
  p.azimuth_deg = block.azimuth_deg[c];
  std::memcpy(&p.intensity, &block.tail[c], sizeof block.tail[c]);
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
  PointSink sink{out.points.data(), 0, masks.data()};
  BlockPoints block;
  int step = 0;
  for (int b = 0; b < kBlocksPerPacket; ++b) {
    const std::uint16_t azimuth = block_azimuth(bytes, b);
    // The last block has no successor: it keeps the previous block's step.
    if (b + 1 < kBlocksPerPacket) step = wrap_cdeg(block_azimuth(bytes, b + 1) - azimuth);
    const std::uint8_t* channels = bytes + b * kBlockSize + kBlockChannelsOffset;
    const BlockFrame frame =
        block_frame(azimuth, step, out.time_s + b * block_duration_s_, out.firing_count);
    start_firings(azimuth, step, frame.time_s, out);
    block_points(frame, channels, point_tail(0, 0, type, frame.first_firing), block);
    for (int s = 0; s < kSequences; ++s) {
      out.firings[frame.first_firing + s].first_point = static_cast<std::uint16_t>(sink.count);
      masks[frame.first_firing + s] = block.ring_mask[s];
      // Visit only the kept channels, lowest first: one loop exit per sequence instead of a
      // mispredicted test per channel.
      constexpr std::uint32_t kSequenceLanes = kLasers == 32 ? 0xFFFFFFFFU : ((1U << kLasers) - 1U);
      for (std::uint32_t lanes = (block.kept >> (s * kLasers)) & kSequenceLanes; lanes != 0;
           lanes &= lanes - 1) {
        emit_point(block, s * kLasers + std::countr_zero(lanes), frame.time_s, sink);
      }
    }
  }
  finish_packet(sink, out);
}

void PacketDecoder::decode_dual(const std::uint8_t* bytes, DecodedPacket& out) const {
  const int sequences = timing_.sequences_per_block;
  const int lasers = timing_.lasers_per_sequence;
  std::array<std::uint32_t, kMaxFiringsPerPacket> masks{};
  PointSink sink{out.points.data(), 0, masks.data()};
  BlockPoints last_block;
  BlockPoints strongest_block;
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
    const std::uint32_t firing_tail =
        point_tail(0, 0, static_cast<ReturnType>(0), frame.first_firing);
    block_points(frame, last, firing_tail + point_tail(0, 0, ReturnType::kLast, 0), last_block);
    block_points(frame, strongest, firing_tail + point_tail(0, 0, ReturnType::kStrongest, 0),
                 strongest_block);
    // Both returns the same: one point, flagged as both.
    const std::uint32_t last_to_both =
        point_tail(0, 0, ReturnType::kBoth, 0) - point_tail(0, 0, ReturnType::kLast, 0);
    std::uint32_t same = 0;
    for (int c = 0; c < kChannels; ++c) {
      if (last_block.distance[c] == strongest_block.distance[c]) {
        last_block.tail[c] += last_to_both;
        same |= 1U << c;
      }
    }
    const std::uint32_t strongest_kept = strongest_block.kept & ~same;
    for (int s = 0; s < sequences; ++s) {
      out.firings[frame.first_firing + s].first_point = static_cast<std::uint16_t>(sink.count);
      masks[frame.first_firing + s] = last_block.ring_mask[s] | strongest_block.ring_mask[s];
      for (int c = s * lasers; c < (s + 1) * lasers; ++c) {
        if ((last_block.kept >> c) & 1U) emit_point(last_block, c, frame.time_s, sink);
        if ((strongest_kept >> c) & 1U) emit_point(strongest_block, c, frame.time_s, sink);
      }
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
