// PcapWriter frames read back by the lead's PcapReader and by plain byte arithmetic.
#include "sightline/drivers/pcap_writer.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "sightline/drivers/pcap_reader.hpp"
#include "support/real_capture.hpp"

namespace sightline::drivers {
namespace {

std::string temp_path(const char* name) {
  return (std::filesystem::temp_directory_path() / name).string();
}

TEST(PcapWriter, FramesReadBackWithPortsPayloadAndMicrosecondTimes) {
  const std::string path = temp_path("sightline_pcap_writer_test.pcap");
  std::vector<std::uint8_t> data(1206), position(512);
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<std::uint8_t>(i * 7);
  position[0xCA] = 2;
  {
    PcapWriter writer(path);
    writer.write_udp(1767225600.001327, velodyne_source(2368), broadcast_destination(2368), data);
    writer.write_udp(1767225600.999999, velodyne_source(8308), broadcast_destination(8308),
                     position);
    writer.close();
    EXPECT_EQ(writer.records(), 2U);
  }
  PcapReader reader(path);
  EXPECT_EQ(reader.link_type(), 1);  // Ethernet
  UdpDatagram d;
  ASSERT_TRUE(reader.next(d));
  EXPECT_EQ(d.dst_port, 2368);
  EXPECT_EQ(d.src_port, 2368);
  EXPECT_DOUBLE_EQ(d.time_s, 1767225600.001327);
  EXPECT_TRUE(std::equal(d.payload.begin(), d.payload.end(), data.begin(), data.end()));
  ASSERT_TRUE(reader.next(d));
  EXPECT_EQ(d.dst_port, 8308);
  EXPECT_EQ(d.payload.size(), 512U);
  EXPECT_NEAR(d.time_s, 1767225600.999999, 1e-7);
  EXPECT_FALSE(reader.next(d));
  EXPECT_EQ(reader.counters().truncated + reader.counters().foreign, 0U);

  // The same file through the tests' independent reader: 1248 bytes on the wire per data packet.
  const auto all = sightline::test::read_ethernet_udp(path);
  ASSERT_EQ(all.size(), 2U);
  EXPECT_EQ(all[0].payload.size(), 1206U);
  std::filesystem::remove(path);
}

TEST(PcapWriter, HeadersCarryValidIpv4AndUdpChecksums) {
  std::vector<std::uint8_t> frame;
  const std::vector<std::uint8_t> payload = {1, 2, 3, 4, 5};
  build_udp_frame(velodyne_source(2368), broadcast_destination(2368), 42, payload, frame);
  ASSERT_EQ(frame.size(), 14U + 20U + 8U + 5U);
  EXPECT_EQ(frame[12], 0x08);
  EXPECT_EQ(frame[13], 0x00);
  auto sum = [](const std::uint8_t* p, std::size_t n, std::uint32_t s) {
    for (std::size_t i = 0; i + 1 < n; i += 2)
      s += static_cast<std::uint32_t>(p[i] << 8 | p[i + 1]);
    if (n % 2) s += static_cast<std::uint32_t>(p[n - 1] << 8);
    while (s >> 16) s = (s & 0xFFFF) + (s >> 16);
    return s;
  };
  EXPECT_EQ(sum(frame.data() + 14, 20, 0), 0xFFFFU);  // a valid header sums to all ones
  const std::uint32_t pseudo = sum(frame.data() + 26, 8, 0) + 17 + 13;
  EXPECT_EQ(sum(frame.data() + 34, 13, pseudo), 0xFFFFU);
  EXPECT_EQ(frame[26], 192);
  EXPECT_EQ(frame[29], 201);
}

TEST(PcapWriter, NamesTheFileItCannotCreate) {
  try {
    PcapWriter writer("/nonexistent-folder/x.pcap");
    FAIL() << "expected PcapWriteError";
  } catch (const PcapWriteError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-folder/x.pcap"), std::string::npos);
  }
}

}  // namespace
}  // namespace sightline::drivers
