// The encoder is the exact inverse of the lead's decoder: every field survives a round trip.
#include "sightline/sim/vlp16_encoder.hpp"

#include <gtest/gtest.h>

#include "sightline/sim/rng.hpp"
#include "sightline/velodyne/packet_decoder.hpp"
#include "sightline/velodyne/position_packet.hpp"

namespace sightline::sim {
namespace {

DataPacketFields random_fields(std::uint64_t seed) {
  Rng rng(seed);
  DataPacketFields f;
  f.timestamp_us = static_cast<std::uint32_t>(rng.uniform() * 3'599'998'000.0);
  int az = rng.uniform_int(0, 35999);
  for (auto& block : f.blocks) {
    block.azimuth_cdeg = static_cast<std::uint16_t>(az);
    az = (az + 40) % 36000;  // 600 RPM step, crossing 0 for some seeds
    for (auto& ch : block.channels) {
      const bool hit = rng.chance(0.8);
      ch.distance = hit ? static_cast<std::uint16_t>(rng.uniform_int(1, 65535)) : 0;
      ch.reflectivity = static_cast<std::uint8_t>(rng.uniform_int(0, 255));
    }
  }
  return f;
}

TEST(Vlp16Encoder, WritesTheManualsByteLayout) {
  DataPacketFields f = random_fields(3);
  f.blocks[5].azimuth_cdeg = 0x1234;
  f.blocks[5].channels[31] = {0xBEEF, 0x7F};
  f.timestamp_us = 0x0A0B0C0D;
  DataPayload bytes;
  encode_data_packet(f, bytes);
  for (int b = 0; b < 12; ++b) {
    EXPECT_EQ(bytes[100 * b], 0xFF);
    EXPECT_EQ(bytes[100 * b + 1], 0xEE);
  }
  EXPECT_EQ(bytes[502], 0x34);
  EXPECT_EQ(bytes[503], 0x12);
  EXPECT_EQ(bytes[500 + 4 + 31 * 3], 0xEF);
  EXPECT_EQ(bytes[500 + 4 + 31 * 3 + 1], 0xBE);
  EXPECT_EQ(bytes[500 + 4 + 31 * 3 + 2], 0x7F);
  EXPECT_EQ(bytes[1200], 0x0D);
  EXPECT_EQ(bytes[1203], 0x0A);
  EXPECT_EQ(bytes[1204], 0x37);
  EXPECT_EQ(bytes[1205], 0x22);
}

TEST(Vlp16Encoder, DecoderReadsBackAzimuthDistanceReflectivityAndTimestampExactly) {
  const PacketDecoder decoder(default_calibration(SensorModel::kVlp16), RangeGate{0.0, 200.0});
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const DataPacketFields f = random_fields(seed);
    DataPayload bytes;
    encode_data_packet(f, bytes);
    DecodedPacket out;
    const double hour = 1767225600.0;
    ASSERT_EQ(decoder.decode(bytes, hour, out), PacketError::kNone);
    EXPECT_EQ(out.header.timestamp_us, f.timestamp_us);
    EXPECT_EQ(out.header.first_azimuth_cdeg, f.blocks[0].azimuth_cdeg);
    EXPECT_DOUBLE_EQ(out.time_s, hour + f.timestamp_us * 1e-6);
    ASSERT_EQ(out.firing_count, 24);
    int point = 0;
    for (int b = 0; b < 12; ++b) {
      EXPECT_FLOAT_EQ(out.firings[2 * b].azimuth_deg, f.blocks[b].azimuth_cdeg * 0.01F);
      for (int c = 0; c < 32; ++c) {
        const ChannelReturn& ch = f.blocks[b].channels[c];
        if (ch.distance == 0) continue;
        ASSERT_LT(point, out.point_count);
        const LidarPoint& p = out.points[point++];
        EXPECT_EQ(p.firing, 2 * b + c / 16);
        EXPECT_FLOAT_EQ(p.range_m, static_cast<float>(ch.distance * 0.002));
        EXPECT_EQ(p.intensity, ch.reflectivity);
        if (c == 0) {
          EXPECT_FLOAT_EQ(p.azimuth_deg, f.blocks[b].azimuth_cdeg * 0.01F);
          EXPECT_DOUBLE_EQ(p.time_s, out.time_s + b * 110.592e-6);
        }
      }
    }
    EXPECT_EQ(point, out.point_count);
  }
}

TEST(Vlp16Encoder, PositionPacketRoundTripsThroughTheDecoder) {
  PositionPacketFields f;
  f.timestamp_us = 3'723'500'000 % 3'600'000'000;
  f.pps = PpsStatus::kLocked;
  // 2026-01-01 01:02:03.5 UTC.
  f.nmea = gprmc_sentence(1767225600.0 + 3723.5, 47.4087, -8.5067);
  PositionPayload bytes;
  encode_position_packet(f, bytes);
  PositionPacket out;
  ASSERT_EQ(decode_position_packet(bytes, out), PositionError::kNone);
  EXPECT_EQ(out.timestamp_us, f.timestamp_us);
  EXPECT_EQ(out.pps, PpsStatus::kLocked);
  EXPECT_EQ(out.nmea, f.nmea);
  ASSERT_TRUE(out.gprmc.has_value());
  EXPECT_TRUE(out.gprmc->checksum_ok);
  EXPECT_TRUE(out.gprmc->valid);
  EXPECT_EQ(out.gprmc->hour, 1);
  EXPECT_EQ(out.gprmc->minute, 2);
  EXPECT_DOUBLE_EQ(out.gprmc->second, 3.0);
  EXPECT_EQ(out.gprmc->day, 1);
  EXPECT_EQ(out.gprmc->month, 1);
  EXPECT_EQ(out.gprmc->year, 2026);
  EXPECT_NEAR(out.gprmc->latitude_deg, 47.4087, 1e-6);
  EXPECT_NEAR(out.gprmc->longitude_deg, -8.5067, 1e-6);
}

TEST(Vlp16Encoder, RejectsASentenceTooLongForThePacket) {
  PositionPacketFields f;
  f.nmea = std::string(127, 'x');
  PositionPayload bytes;
  EXPECT_THROW(encode_position_packet(f, bytes), std::invalid_argument);
}

}  // namespace
}  // namespace sightline::sim
