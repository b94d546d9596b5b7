#include "sightline/velodyne/position_packet.hpp"

#include <algorithm>
#include <array>
#include <charconv>

#include "sightline/velodyne/packet_layout.hpp"

namespace sightline {
namespace {

using namespace velodyne_layout;

bool parse_int(std::string_view text, int& out) {
  if (text.empty()) return false;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size();
}

bool parse_double(std::string_view text, double& out) {
  if (text.empty()) return false;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size();
}

// "ddmm.mmmm" (latitude, 2 degree digits) or "dddmm.mmmm" (longitude, 3) to degrees.
bool parse_nmea_angle(std::string_view text, int degree_digits, double& out) {
  if (text.size() <= static_cast<std::size_t>(degree_digits)) return false;
  int degrees = 0;
  double minutes = 0.0;
  if (!parse_int(text.substr(0, degree_digits), degrees)) return false;
  if (!parse_double(text.substr(degree_digits), minutes) || minutes >= 60.0) return false;
  out = degrees + minutes / 60.0;
  return true;
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

}  // namespace

const char* pps_status_name(PpsStatus status) {
  switch (status) {
    case PpsStatus::kAbsent:
      return "absent";
    case PpsStatus::kSynchronizing:
      return "synchronizing";
    case PpsStatus::kLocked:
      return "locked";
    case PpsStatus::kError:
      return "error";
  }
  return "unknown";
}

std::optional<GprmcFix> parse_gprmc(std::string_view sentence) {
  if (sentence.substr(0, 7) != "$GPRMC,") return std::nullopt;
  GprmcFix fix;
  std::string_view body = sentence.substr(1);
  const std::size_t star = body.find('*');
  if (star != std::string_view::npos) {
    const std::string_view sum = body.substr(star + 1);
    int computed = 0;
    for (char c : body.substr(0, star)) computed ^= static_cast<unsigned char>(c);
    if (sum.size() >= 2 && hex_value(sum[0]) >= 0 && hex_value(sum[1]) >= 0) {
      fix.checksum_ok = computed == hex_value(sum[0]) * 16 + hex_value(sum[1]);
    }
    body = body.substr(0, star);
  }
  std::array<std::string_view, 13> fields{};
  std::size_t count = 0;
  while (count < fields.size()) {
    const std::size_t comma = body.find(',');
    fields[count++] = body.substr(0, comma);
    if (comma == std::string_view::npos) break;
    body = body.substr(comma + 1);
  }
  if (count < 10) return std::nullopt;
  const std::string_view time = fields[1];
  if (time.size() >= 6) {
    if (!parse_int(time.substr(0, 2), fix.hour) || !parse_int(time.substr(2, 2), fix.minute) ||
        !parse_double(time.substr(4), fix.second)) {
      return std::nullopt;
    }
  }
  fix.valid = fields[2] == "A";
  if (!fields[3].empty()) {
    if (!parse_nmea_angle(fields[3], 2, fix.latitude_deg)) return std::nullopt;
    if (fields[4] == "S") fix.latitude_deg = -fix.latitude_deg;
  }
  if (!fields[5].empty()) {
    if (!parse_nmea_angle(fields[5], 3, fix.longitude_deg)) return std::nullopt;
    if (fields[6] == "W") fix.longitude_deg = -fix.longitude_deg;
  }
  const std::string_view date = fields[9];
  if (date.size() == 6) {
    int yy = 0;
    if (!parse_int(date.substr(0, 2), fix.day) || !parse_int(date.substr(2, 2), fix.month) ||
        !parse_int(date.substr(4, 2), yy)) {
      return std::nullopt;
    }
    fix.year = 2000 + yy;
  }
  return fix;
}

PositionError decode_position_packet(std::span<const std::uint8_t> bytes, PositionPacket& out) {
  if (bytes.size() != kPositionPacketSize) return PositionError::kWrongSize;
  const std::uint8_t pps = bytes[kPositionPpsOffset];
  if (pps > 3) return PositionError::kBadPpsStatus;
  out.timestamp_us = load_u32le(bytes.data() + kPositionTimestampOffset);
  out.pps = static_cast<PpsStatus>(pps);
  const auto* text = reinterpret_cast<const char*>(bytes.data() + kPositionNmeaOffset);
  std::size_t length = 0;
  const std::size_t room = std::min(kPositionNmeaMaxSize, bytes.size() - kPositionNmeaOffset);
  while (length < room && text[length] != '\0' && text[length] != '\r' && text[length] != '\n') {
    ++length;
  }
  out.nmea = std::string_view(text, length);
  out.gprmc = parse_gprmc(out.nmea);
  return PositionError::kNone;
}

}  // namespace sightline
