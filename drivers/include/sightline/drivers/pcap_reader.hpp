#pragma once
// Reads UDP datagrams from a capture file with libpcap: classic pcap (micro- and nanosecond) and
// pcapng; link types Ethernet (with 802.1Q/802.1ad tags), Linux cooked (SLL, SLL2), raw IP,
// BSD loopback; IPv4 and IPv6. Everything that is not a whole UDP datagram is counted and
// skipped; a file that is not a capture, or ends inside a record, is a PcapError naming the
// file and the byte offset.

#include <cstdint>
#include <stdexcept>
#include <string>

#include "sightline/drivers/udp_datagram.hpp"

struct pcap;

namespace sightline::drivers {

class PcapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PcapCounters {
  std::uint64_t records = 0;
  std::uint64_t udp_datagrams = 0;
  std::uint64_t foreign = 0;    // not IP, or IP but not UDP
  std::uint64_t fragments = 0;  // IP fragments (a VLP-16 packet never needs one)
  std::uint64_t truncated = 0;  // record shorter than the headers or lengths it declares
  std::uint64_t unsupported_link = 0;
  std::uint64_t ip_length_mismatch = 0;  // IPv4 length beyond the frame; UDP length used instead
};

class PcapReader {
 public:
  explicit PcapReader(std::string path);
  ~PcapReader();
  PcapReader(const PcapReader&) = delete;
  PcapReader& operator=(const PcapReader&) = delete;

  // Next UDP datagram; false at the end of the file. Throws PcapError if the file is cut
  // inside a record.
  bool next(UdpDatagram& out);
  // Starts again from the first record (for looped replay); counters keep counting.
  void rewind();

  const PcapCounters& counters() const { return counters_; }
  int link_type() const { return link_type_; }
  const std::string& path() const { return path_; }

 private:
  void open();
  // Finds the UDP datagram in one record; false (and counted) if there is none.
  bool parse_record(const std::uint8_t* data, std::uint32_t caplen, std::uint32_t wirelen,
                    UdpDatagram& out);
  bool parse_ip(const std::uint8_t* data, std::size_t size, UdpDatagram& out);

  std::string path_;
  pcap* handle_ = nullptr;
  int link_type_ = 0;
  std::uint64_t next_record_ = 0;
  PcapCounters counters_;
};

}  // namespace sightline::drivers
