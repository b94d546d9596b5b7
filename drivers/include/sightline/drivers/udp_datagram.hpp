#pragma once
// A UDP payload as any packet source (capture file or live socket) hands it on.

#include <cstdint>
#include <span>

namespace sightline::drivers {

struct UdpDatagram {
  double time_s = 0.0;  // capture record time or kernel receive time (absolute seconds)
  std::uint16_t src_port = 0;
  std::uint16_t dst_port = 0;
  std::span<const std::uint8_t> payload;  // valid until the source's next call
  std::uint64_t record_index = 0;         // 0-based record number in the capture
  std::uint64_t file_offset = 0;          // byte offset of the record in the capture file
};

}  // namespace sightline::drivers
