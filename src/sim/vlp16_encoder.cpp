#include "sightline/sim/vlp16_encoder.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace sightline::sim {

using namespace velodyne_layout;

void encode_data_packet(const DataPacketFields& fields, DataPayload& out) {
  out.fill(0);
  for (int b = 0; b < kBlocksPerPacket; ++b) {
    std::uint8_t* block = out.data() + b * kBlockSize;
    const DataBlock& f = fields.blocks[static_cast<std::size_t>(b)];
    store_u16le(block, kUpperBlockFlag);
    store_u16le(block + kBlockAzimuthOffset, static_cast<std::uint16_t>(f.azimuth_cdeg % 36000));
    for (int c = 0; c < kChannelsPerBlock; ++c) {
      std::uint8_t* channel = block + kBlockChannelsOffset + c * kChannelSize;
      store_u16le(channel, f.channels[static_cast<std::size_t>(c)].distance);
      channel[2] = f.channels[static_cast<std::size_t>(c)].reflectivity;
    }
  }
  store_u32le(out.data() + kTimestampOffset, fields.timestamp_us);
  out[kReturnModeOffset] = static_cast<std::uint8_t>(fields.return_mode);
  out[kProductIdOffset] = fields.product_id;
}

void encode_position_packet(const PositionPacketFields& fields, PositionPayload& out) {
  if (fields.nmea.size() + 2 > kPositionNmeaMaxSize) {
    throw std::invalid_argument("NMEA sentence of " + std::to_string(fields.nmea.size()) +
                                " characters does not fit the 128-byte field");
  }
  out.fill(0);
  out[0xBB] = fields.temperature_top_c;
  out[0xBC] = fields.temperature_bottom_c;
  out[0xBD] = fields.temperature_bottom_c;  // temperature at the last ADC calibration
  out[0xC4] = 1;                            // calibrated at power-on
  store_u32le(out.data() + kPositionTimestampOffset, fields.timestamp_us);
  out[kPositionPpsOffset] = static_cast<std::uint8_t>(fields.pps);
  out[0xCD] = fields.temperature_top_c;  // temperature at power-up
  std::uint8_t* nmea = out.data() + kPositionNmeaOffset;
  for (std::size_t i = 0; i < fields.nmea.size(); ++i) {
    nmea[i] = static_cast<std::uint8_t>(fields.nmea[i]);
  }
  nmea[fields.nmea.size()] = '\r';
  nmea[fields.nmea.size() + 1] = '\n';
}

namespace {

// Howard Hinnant's civil_from_days: days since 1970-01-01 -> (year, month, day).
void civil_from_days(long long z, int& y, int& m, int& d) {
  z += 719468;
  const long long era = (z >= 0 ? z : z - 146096) / 146097;
  const long long doe = z - era * 146097;
  const long long yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const long long doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const long long mp = (5 * doy + 2) / 153;
  d = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
  m = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  y = static_cast<int>(yoe + era * 400 + (m <= 2 ? 1 : 0));
}

}  // namespace

std::string gprmc_sentence(double utc_time_s, double latitude_deg, double longitude_deg) {
  const auto whole = static_cast<long long>(std::floor(utc_time_s));
  const long long days = whole / 86400;
  const long long sod = whole % 86400;
  int year = 0, month = 0, day = 0;
  civil_from_days(days, year, month, day);
  const double lat = std::abs(latitude_deg), lon = std::abs(longitude_deg);
  const int lat_d = static_cast<int>(lat), lon_d = static_cast<int>(lon);
  char body[120];
  std::snprintf(
      body, sizeof body,
      "GPRMC,%02lld%02lld%02lld,A,%02d%07.4f,%c,%03d%07.4f,%c,000.0,000.0,%02d%02d%02d,,,A",
      sod / 3600, (sod / 60) % 60, sod % 60, lat_d, (lat - lat_d) * 60.0,
      latitude_deg >= 0 ? 'N' : 'S', lon_d, (lon - lon_d) * 60.0, longitude_deg >= 0 ? 'E' : 'W',
      day, month, year % 100);
  unsigned checksum = 0;
  for (const char* p = body; *p != '\0'; ++p) checksum ^= static_cast<unsigned char>(*p);
  char sentence[128];
  std::snprintf(sentence, sizeof sentence, "$%s*%02X", body, checksum);
  return sentence;
}

}  // namespace sightline::sim
