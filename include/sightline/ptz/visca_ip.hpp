#pragma once
// VISCA over IP framing (Sony SRG-300H manual p.31; protocols.md 2.9): an 8-byte big-endian
// header (payload type, payload length 1..16, 32-bit sequence number) before the VISCA bytes.
// Pure functions over bytes.

#include <array>
#include <cstdint>
#include <span>

namespace sightline::ptz {

inline constexpr std::uint16_t kViscaIpPort = 52381;
inline constexpr std::size_t kViscaIpHeaderSize = 8;
inline constexpr std::size_t kViscaIpMaxPayload = 16;
inline constexpr std::size_t kViscaIpMaxDatagram = kViscaIpHeaderSize + kViscaIpMaxPayload;

enum class ViscaIpType : std::uint16_t {
  kCommand = 0x0100,
  kInquiry = 0x0110,
  kReply = 0x0111,
  kDeviceSetting = 0x0120,
  kControl = 0x0200,
  kControlReply = 0x0201,
};

struct ViscaIpDatagram {
  std::array<std::uint8_t, kViscaIpMaxDatagram> data{};
  std::uint8_t size = 0;
  std::span<const std::uint8_t> bytes() const { return {data.data(), size}; }
};

// False if the payload is empty or longer than 16 bytes.
bool visca_ip_wrap(ViscaIpType type, std::uint32_t sequence, std::span<const std::uint8_t> payload,
                   ViscaIpDatagram& out);
// The type a VISCA message travels as: commands (8x 01 ..) and inquiries (8x 09 ..).
ViscaIpType visca_ip_type_for(std::span<const std::uint8_t> visca_message);

struct ViscaIpHeader {
  std::uint16_t type = 0;
  std::uint16_t length = 0;
  std::uint32_t sequence = 0;
};
// Parses a received datagram; `payload` views its VISCA bytes. False if the header is short or
// its length disagrees with the datagram.
bool visca_ip_parse(std::span<const std::uint8_t> datagram, ViscaIpHeader& header,
                    std::span<const std::uint8_t>& payload);

// Control command RESET (payload 01): the camera sets its expected sequence number to 0.
ViscaIpDatagram visca_ip_reset(std::uint32_t sequence = 0);

}  // namespace sightline::ptz
