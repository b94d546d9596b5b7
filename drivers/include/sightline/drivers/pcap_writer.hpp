#pragma once
// Writes UDP datagrams as Ethernet/IPv4/UDP frames into a classic (microsecond) pcap through
// libpcap's pcap_open_dead/pcap_dump: the format the VLP-16 captures come in, readable by
// PcapReader, tcpdump and Wireshark.

#include <array>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

struct pcap;
struct pcap_dumper;

namespace sightline::drivers {

class PcapWriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct UdpEndpoint {
  std::array<std::uint8_t, 6> mac{};
  std::array<std::uint8_t, 4> ip{};
  std::uint16_t port = 0;
};

// The VLP-16's factory network settings: it broadcasts from 192.168.1.201.
UdpEndpoint velodyne_source(std::uint16_t port);
UdpEndpoint broadcast_destination(std::uint16_t port);

// Ethernet II + IPv4 (no options, header checksum) + UDP (with checksum) around `payload`.
void build_udp_frame(const UdpEndpoint& src, const UdpEndpoint& dst, std::uint16_t ip_id,
                     std::span<const std::uint8_t> payload, std::vector<std::uint8_t>& frame);

class PcapWriter {
 public:
  // Creates (truncates) `path`; throws PcapWriteError naming the file if it cannot.
  explicit PcapWriter(const std::string& path);
  ~PcapWriter();
  PcapWriter(const PcapWriter&) = delete;
  PcapWriter& operator=(const PcapWriter&) = delete;

  // One record at absolute time `time_s` (rounded to the microsecond).
  void write_udp(double time_s, const UdpEndpoint& src, const UdpEndpoint& dst,
                 std::span<const std::uint8_t> payload);
  // Flushes and closes; throws PcapWriteError if the data could not be written.
  void close();
  std::uint64_t records() const { return records_; }

 private:
  std::string path_;
  pcap* dead_ = nullptr;
  pcap_dumper* dumper_ = nullptr;
  std::vector<std::uint8_t> frame_;
  std::uint16_t ip_id_ = 0;
  std::uint64_t records_ = 0;
};

}  // namespace sightline::drivers
