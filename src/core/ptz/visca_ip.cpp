#include "sightline/ptz/visca_ip.hpp"

#include <algorithm>

namespace sightline::ptz {

bool visca_ip_wrap(ViscaIpType type, std::uint32_t sequence, std::span<const std::uint8_t> payload,
                   ViscaIpDatagram& out) {
  if (payload.empty() || payload.size() > kViscaIpMaxPayload) return false;
  const auto t = static_cast<std::uint16_t>(type);
  const auto n = static_cast<std::uint16_t>(payload.size());
  out.data[0] = static_cast<std::uint8_t>(t >> 8);
  out.data[1] = static_cast<std::uint8_t>(t & 0xFF);
  out.data[2] = static_cast<std::uint8_t>(n >> 8);
  out.data[3] = static_cast<std::uint8_t>(n & 0xFF);
  for (int i = 0; i < 4; ++i) out.data[4 + i] = static_cast<std::uint8_t>(sequence >> (24 - 8 * i));
  std::copy(payload.begin(), payload.end(), out.data.begin() + kViscaIpHeaderSize);
  out.size = static_cast<std::uint8_t>(kViscaIpHeaderSize + payload.size());
  return true;
}

ViscaIpType visca_ip_type_for(std::span<const std::uint8_t> m) {
  if (m.size() >= 2 && m[1] == 0x09) return ViscaIpType::kInquiry;
  return ViscaIpType::kCommand;
}

bool visca_ip_parse(std::span<const std::uint8_t> d, ViscaIpHeader& h,
                    std::span<const std::uint8_t>& payload) {
  if (d.size() < kViscaIpHeaderSize) return false;
  h.type = static_cast<std::uint16_t>((d[0] << 8) | d[1]);
  h.length = static_cast<std::uint16_t>((d[2] << 8) | d[3]);
  h.sequence = (std::uint32_t{d[4]} << 24) | (std::uint32_t{d[5]} << 16) |
               (std::uint32_t{d[6]} << 8) | std::uint32_t{d[7]};
  if (h.length == 0 || h.length > kViscaIpMaxPayload || d.size() != kViscaIpHeaderSize + h.length) {
    return false;
  }
  payload = d.subspan(kViscaIpHeaderSize, h.length);
  return true;
}

ViscaIpDatagram visca_ip_reset(std::uint32_t sequence) {
  ViscaIpDatagram out;
  const std::uint8_t payload[] = {0x01};
  visca_ip_wrap(ViscaIpType::kControl, sequence, payload, out);
  return out;
}

}  // namespace sightline::ptz
