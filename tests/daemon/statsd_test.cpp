#include "sightline/daemon/statsd.hpp"

#include <gtest/gtest.h>
#include <poll.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace sightline::daemon {
namespace {

namespace asio = boost::asio;
using asio::ip::udp;

std::vector<std::string> lines_of(const std::string& datagram) {
  std::vector<std::string> out;
  std::istringstream in(datagram);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(StatsdBatcher, FormatsDogStatsdLines) {
  StatsdBatcher b("sightline", "unit:sightlined", 1432);
  b.counter("packets.received", 84);
  b.gauge("odometry.age_ms", 12.25, "source:udp");
  b.timing_ms("frame.latency p99", 3.5);
  const auto d = b.take_datagrams();
  ASSERT_EQ(d.size(), 1U);
  EXPECT_EQ(d[0],
            "sightline.packets.received:84|c|#unit:sightlined\n"
            "sightline.odometry.age_ms:12.25|g|#unit:sightlined,source:udp\n"
            "sightline.frame.latency_p99:3.5|ms|#unit:sightlined");
  EXPECT_TRUE(b.take_datagrams().empty());
}

TEST(StatsdBatcher, SplitsAtLineBoundariesBelowTheLimit) {
  StatsdBatcher b("sightline", "host:robot1", 1432);
  for (int i = 0; i < 300; ++i) b.gauge("queue.depth" + std::to_string(i), i, "queue:packets");
  const auto datagrams = b.take_datagrams();
  ASSERT_GT(datagrams.size(), 1U);
  int total = 0;
  for (const auto& d : datagrams) {
    EXPECT_LT(d.size(), 1432U);
    EXPECT_NE(d.back(), '\n');
    total += static_cast<int>(lines_of(d).size());
  }
  EXPECT_EQ(total, 300);
  // Full datagrams really were filled: the next line would not have fitted.
  EXPECT_GT(datagrams[0].size() + 80, 1432U);
}

TEST(StatsdBatcher, DropsALineThatCannotFitAnyDatagram) {
  StatsdBatcher b("s", "", 64);
  b.gauge(std::string(100, 'x'), 1.0);
  b.gauge("ok", 1.0);
  const auto d = b.take_datagrams();
  ASSERT_EQ(d.size(), 1U);
  EXPECT_EQ(d[0], "s.ok:1|g");
  EXPECT_EQ(b.oversized_lines(), 1U);
}

TEST(StatsdBatcher, NegativeAndNonFiniteGaugesAreNotSentAsRelativeChanges) {
  StatsdBatcher b("", "", 1432);
  b.gauge("a", -5.0);
  b.gauge("b", std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(b.take_datagrams()[0], "a:0|g\nb:0|g");
}

TEST(ParseHostPort, AcceptsHostsAndRejectsBadPorts) {
  EXPECT_EQ(parse_host_port("127.0.0.1:8125").port, 8125);
  EXPECT_EQ(parse_host_port("[::1]:9125").host, "::1");
  EXPECT_EQ(parse_host_port("base.local:8125").host, "base.local");
  EXPECT_THROW(parse_host_port("127.0.0.1"), std::invalid_argument);
  EXPECT_THROW(parse_host_port("127.0.0.1:0"), std::invalid_argument);
  EXPECT_THROW(parse_host_port("127.0.0.1:99999"), std::invalid_argument);
  EXPECT_THROW(parse_host_port("h:12x"), std::invalid_argument);
}

// A real UDP listener on loopback receives every line, in datagrams under 1432 bytes.
TEST(StatsdSender, DeliversBatchesToALoopbackListener) {
  asio::io_context io;
  udp::socket listener(io, udp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  const std::uint16_t port = listener.local_endpoint().port();

  StatsdBatcher b("sightline", "unit:test", 1432);
  for (int i = 0; i < 120; ++i) b.counter("metric_" + std::to_string(i), i, "k:v");
  const auto datagrams = b.take_datagrams();
  StatsdSender sender("127.0.0.1", port);
  EXPECT_EQ(sender.send(datagrams), datagrams.size());
  EXPECT_EQ(sender.errors(), 0U);

  const std::regex line_re(R"(sightline\.metric_(\d+):(\d+)\|c\|#unit:test,k:v)");
  std::set<int> seen;
  std::vector<char> buf(65536);
  std::size_t received = 0;
  pollfd pfd{listener.native_handle(), POLLIN, 0};
  while (received < datagrams.size() && ::poll(&pfd, 1, 2000) > 0) {
    const std::size_t n = listener.receive(asio::buffer(buf));
    ++received;
    EXPECT_LT(n, 1432U);
    for (const auto& line : lines_of(std::string(buf.data(), n))) {
      std::smatch m;
      ASSERT_TRUE(std::regex_match(line, m, line_re)) << line;
      EXPECT_EQ(m[1], m[2]);
      seen.insert(std::stoi(m[1]));
    }
  }
  EXPECT_EQ(received, datagrams.size());
  EXPECT_EQ(seen.size(), 120U);
}

}  // namespace
}  // namespace sightline::daemon
