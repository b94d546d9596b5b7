#pragma once
// The 512-byte position (telemetry) packet on UDP 8308: PPS state, time and the NMEA sentence.

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace sightline {

enum class PpsStatus : std::uint8_t { kAbsent = 0, kSynchronizing = 1, kLocked = 2, kError = 3 };
const char* pps_status_name(PpsStatus status);

// Fields of a $GPRMC sentence that Sightline uses.
struct GprmcFix {
  int hour = 0, minute = 0;
  double second = 0.0;
  bool valid = false;                // status field 'A'
  double latitude_deg = 0.0;         // north positive
  double longitude_deg = 0.0;        // east positive
  int day = 0, month = 0, year = 0;  // year as four digits, 0 if the date field is empty
  bool checksum_ok = false;
};

struct PositionPacket {
  std::uint32_t timestamp_us = 0;  // past the hour
  PpsStatus pps = PpsStatus::kAbsent;
  std::string_view nmea;          // into the caller's buffer, without CR/LF; empty if none
  std::optional<GprmcFix> gprmc;  // when the sentence is a well-formed $GPRMC
};

enum class PositionError : std::uint8_t { kNone, kWrongSize, kBadPpsStatus };

// Never reads past `bytes`; the returned string_view points into it.
PositionError decode_position_packet(std::span<const std::uint8_t> bytes, PositionPacket& out);

// Parses "$GPRMC,...*hh" (with or without the checksum); nullopt if it is not a GPRMC.
std::optional<GprmcFix> parse_gprmc(std::string_view sentence);

}  // namespace sightline
