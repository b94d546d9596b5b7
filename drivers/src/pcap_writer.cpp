#include "sightline/drivers/pcap_writer.hpp"

#include <pcap/pcap.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace sightline::drivers {

namespace {

constexpr std::size_t kEthernetHeader = 14;
constexpr std::size_t kIpv4Header = 20;
constexpr std::size_t kUdpHeader = 8;
constexpr int kSnapLength = 65535;

void put_u16be(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v >> 8);
  p[1] = static_cast<std::uint8_t>(v & 0xFF);
}

// RFC 1071 one's-complement sum.
std::uint32_t sum16(const std::uint8_t* p, std::size_t n, std::uint32_t sum = 0) {
  for (std::size_t i = 0; i + 1 < n; i += 2)
    sum += static_cast<std::uint32_t>(p[i] << 8 | p[i + 1]);
  if (n % 2 == 1) sum += static_cast<std::uint32_t>(p[n - 1] << 8);
  return sum;
}
std::uint16_t fold(std::uint32_t sum) {
  while (sum >> 16) sum = (sum & 0xFFFF) + (sum >> 16);
  return static_cast<std::uint16_t>(~sum & 0xFFFF);
}

}  // namespace

UdpEndpoint velodyne_source(std::uint16_t port) {
  return UdpEndpoint{{0x60, 0x76, 0x88, 0x00, 0x00, 0x01}, {192, 168, 1, 201}, port};
}

UdpEndpoint broadcast_destination(std::uint16_t port) {
  return UdpEndpoint{{0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF}, {255, 255, 255, 255}, port};
}

void build_udp_frame(const UdpEndpoint& src, const UdpEndpoint& dst, std::uint16_t ip_id,
                     std::span<const std::uint8_t> payload, std::vector<std::uint8_t>& frame) {
  const std::size_t udp_length = kUdpHeader + payload.size();
  const std::size_t ip_length = kIpv4Header + udp_length;
  frame.assign(kEthernetHeader + ip_length, 0);
  std::uint8_t* eth = frame.data();
  std::memcpy(eth, dst.mac.data(), 6);
  std::memcpy(eth + 6, src.mac.data(), 6);
  put_u16be(eth + 12, 0x0800);  // IPv4

  std::uint8_t* ip = eth + kEthernetHeader;
  ip[0] = 0x45;  // version 4, 5 words
  put_u16be(ip + 2, static_cast<std::uint16_t>(ip_length));
  put_u16be(ip + 4, ip_id);
  put_u16be(ip + 6, 0x4000);  // don't fragment
  ip[8] = 255;                // TTL as the sensor sends it
  ip[9] = 17;                 // UDP
  std::memcpy(ip + 12, src.ip.data(), 4);
  std::memcpy(ip + 16, dst.ip.data(), 4);
  put_u16be(ip + 10, fold(sum16(ip, kIpv4Header)));

  std::uint8_t* udp = ip + kIpv4Header;
  put_u16be(udp, src.port);
  put_u16be(udp + 2, dst.port);
  put_u16be(udp + 4, static_cast<std::uint16_t>(udp_length));
  std::memcpy(udp + kUdpHeader, payload.data(), payload.size());
  // Checksum over the pseudo-header (addresses, protocol, length) and the datagram.
  std::uint32_t sum = sum16(ip + 12, 8);
  sum += 17 + static_cast<std::uint32_t>(udp_length);
  std::uint16_t checksum = fold(sum16(udp, udp_length, sum));
  if (checksum == 0) checksum = 0xFFFF;  // 0 means "no checksum" in IPv4 UDP
  put_u16be(udp + 6, checksum);
}

PcapWriter::PcapWriter(const std::string& path) : path_(path) {
  dead_ = pcap_open_dead(DLT_EN10MB, kSnapLength);
  if (dead_ == nullptr) throw PcapWriteError("pcap_open_dead failed for " + path);
  dumper_ = pcap_dump_open(dead_, path.c_str());
  if (dumper_ == nullptr) {
    const std::string why = pcap_geterr(dead_);
    pcap_close(dead_);
    dead_ = nullptr;
    throw PcapWriteError("cannot create capture " + path + ": " + why +
                         " (check that the folder exists and is writable)");
  }
}

PcapWriter::~PcapWriter() {
  if (dumper_ != nullptr) pcap_dump_close(dumper_);
  if (dead_ != nullptr) pcap_close(dead_);
}

void PcapWriter::write_udp(double time_s, const UdpEndpoint& src, const UdpEndpoint& dst,
                           std::span<const std::uint8_t> payload) {
  if (dumper_ == nullptr) throw PcapWriteError("write to closed capture " + path_);
  build_udp_frame(src, dst, ip_id_++, payload, frame_);
  const long long total_us = std::llround(time_s * 1e6);
  pcap_pkthdr header{};
  header.ts.tv_sec = static_cast<time_t>(total_us / 1'000'000);
  header.ts.tv_usec = static_cast<suseconds_t>(total_us % 1'000'000);
  header.caplen = static_cast<bpf_u_int32>(frame_.size());
  header.len = header.caplen;
  pcap_dump(reinterpret_cast<u_char*>(dumper_), &header, frame_.data());
  ++records_;
}

void PcapWriter::close() {
  if (dumper_ == nullptr) return;
  const bool flushed = pcap_dump_flush(dumper_) == 0;
  pcap_dump_close(dumper_);
  dumper_ = nullptr;
  pcap_close(dead_);
  dead_ = nullptr;
  if (!flushed) throw PcapWriteError("could not write capture " + path_ + " (disk full?)");
}

}  // namespace sightline::drivers
