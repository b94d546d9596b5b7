#include "sightline/ptz/pelco_codec.hpp"

#include <algorithm>
#include <cmath>

namespace sightline::ptz {

std::uint8_t pelco_checksum(std::span<const std::uint8_t> frame) {
  unsigned sum = 0;
  for (std::size_t i = 1; i < 6 && i < frame.size(); ++i) sum += frame[i];
  return static_cast<std::uint8_t>(sum & 0xFF);
}

bool pelco_checksum_ok(std::span<const std::uint8_t> frame) {
  return frame.size() == kPelcoFrameSize && frame[0] == kPelcoSync &&
         pelco_checksum(frame) == frame[6];
}

PelcoFrame pelco_frame(std::uint8_t address, std::uint8_t cmd1, std::uint8_t cmd2,
                       std::uint8_t data1, std::uint8_t data2) {
  PelcoFrame f{kPelcoSync, address, cmd1, cmd2, data1, data2, 0};
  f[6] = pelco_checksum(f);
  return f;
}

PelcoFrame pelco_move(std::uint8_t address, std::uint8_t cmd2_bits, std::uint8_t pan_speed,
                      std::uint8_t tilt_speed) {
  // Bit 0 of cmd2 marks an extended command: never set it on a standard move.
  return pelco_frame(address, 0x00, static_cast<std::uint8_t>(cmd2_bits & 0xFE),
                     std::min(pan_speed, kPelcoSpeedMax), std::min(tilt_speed, kPelcoSpeedMax));
}

PelcoFrame pelco_stop(std::uint8_t address) {
  return pelco_frame(address, 0, 0, 0, 0);
}

std::uint8_t pelco_set_opcode(PelcoAxis axis) {
  return axis == PelcoAxis::kPan ? 0x4B : axis == PelcoAxis::kTilt ? 0x4D : 0x4F;
}
std::uint8_t pelco_query_opcode(PelcoAxis axis) {
  return axis == PelcoAxis::kPan ? 0x51 : axis == PelcoAxis::kTilt ? 0x53 : 0x55;
}
std::uint8_t pelco_reply_opcode(PelcoAxis axis) {
  return axis == PelcoAxis::kPan ? 0x59 : axis == PelcoAxis::kTilt ? 0x5B : 0x5D;
}

PelcoFrame pelco_set_position(std::uint8_t address, PelcoAxis axis, std::uint16_t value) {
  return pelco_frame(address, 0x00, pelco_set_opcode(axis), static_cast<std::uint8_t>(value >> 8),
                     static_cast<std::uint8_t>(value & 0xFF));
}

PelcoFrame pelco_query_position(std::uint8_t address, PelcoAxis axis) {
  return pelco_frame(address, 0x00, pelco_query_opcode(axis), 0, 0);
}

PelcoFrame pelco_position_reply(std::uint8_t address, PelcoAxis axis, std::uint16_t value) {
  return pelco_frame(address, 0x00, pelco_reply_opcode(axis), static_cast<std::uint8_t>(value >> 8),
                     static_cast<std::uint8_t>(value & 0xFF));
}

bool pelco_parse_position_reply(std::span<const std::uint8_t> frame, PelcoPositionReply& out) {
  if (!pelco_checksum_ok(frame) || frame[2] != 0x00) return false;
  PelcoPositionReply r;
  r.address = frame[1];
  switch (frame[3]) {
    case 0x59:
      r.axis = PelcoAxis::kPan;
      break;
    case 0x5B:
      r.axis = PelcoAxis::kTilt;
      break;
    case 0x5D:
      r.axis = PelcoAxis::kZoom;
      break;
    default:
      return false;
  }
  r.value = static_cast<std::uint16_t>((frame[4] << 8) | frame[5]);
  out = r;
  return true;
}

std::uint16_t pelco_deg_to_cdeg(double deg) {
  long cdeg = std::lround(deg * 100.0) % kPelcoCdegPerTurn;
  if (cdeg < 0) cdeg += kPelcoCdegPerTurn;
  return static_cast<std::uint16_t>(cdeg);
}

double pelco_cdeg_to_deg(std::uint16_t cdeg) {
  const int c = cdeg % kPelcoCdegPerTurn;
  return (c > kPelcoCdegPerTurn / 2 ? c - kPelcoCdegPerTurn : c) / 100.0;
}

void PelcoFrameStream::drop_front() {
  // Drop the first byte and everything up to the next sync byte.
  std::size_t drop = 1;
  while (drop < size_ && buffer_[drop] != kPelcoSync) ++drop;
  std::copy(buffer_.begin() + static_cast<std::ptrdiff_t>(drop),
            buffer_.begin() + static_cast<std::ptrdiff_t>(size_), buffer_.begin());
  size_ -= drop;
  garbage_bytes_ += drop;
}

bool PelcoFrameStream::next(std::span<const std::uint8_t>& input, PelcoFrame& frame) {
  while (!input.empty()) {
    const std::uint8_t b = input.front();
    input = input.subspan(1);
    if (size_ == 0 && b != kPelcoSync) {
      ++garbage_bytes_;
      continue;
    }
    buffer_[size_++] = b;
    while (size_ == kPelcoFrameSize) {
      if (pelco_checksum(buffer_) == buffer_[6]) {
        frame = buffer_;
        size_ = 0;
        return true;
      }
      ++bad_checksums_;
      drop_front();
    }
  }
  return false;
}

}  // namespace sightline::ptz
