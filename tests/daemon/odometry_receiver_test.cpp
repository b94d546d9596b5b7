#include "sightline/daemon/odometry_receiver.hpp"

#include <gtest/gtest.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <chrono>
#include <thread>

#include "sightline/daemon/tum_line.hpp"

namespace sightline::daemon {
namespace {

namespace asio = boost::asio;
using asio::ip::udp;

TEST(TumLine, ParsesValidatesAndSkips) {
  PoseSample p;
  EXPECT_EQ(parse_tum_line("1700000000.5 1 2 3 0 0 0 1", p), TumLine::kPose);
  EXPECT_DOUBLE_EQ(p.t_s, 1700000000.5);
  EXPECT_DOUBLE_EQ(p.z_m, 3.0);
  EXPECT_DOUBLE_EQ(p.qw, 1.0);
  EXPECT_EQ(parse_tum_line("  # comment", p), TumLine::kSkip);
  EXPECT_EQ(parse_tum_line("", p), TumLine::kSkip);
  const char* why = nullptr;
  EXPECT_EQ(parse_tum_line("1 2 3 4 0 0 0", p, &why), TumLine::kMalformed);
  EXPECT_NE(std::string(why).find("fewer than 8"), std::string::npos);
  EXPECT_EQ(parse_tum_line("1 2 3 4 0 0 0 2", p, &why), TumLine::kMalformed);
  EXPECT_NE(std::string(why).find("unit"), std::string::npos);
  EXPECT_EQ(parse_tum_line("1 2 x 4 0 0 0 1", p), TumLine::kMalformed);
  EXPECT_EQ(parse_tum_line("1 2 3 4 0 0 0 1 9", p), TumLine::kMalformed);
  EXPECT_EQ(parse_tum_line("1 2 3 nan 0 0 0 1", p), TumLine::kMalformed);
}

TEST(OdometryUdpReceiver, HandlesLinesOrderAndGarbage) {
  LatestPose latest;
  DropOldestQueue<PoseSample> queue(16);
  OdometryUdpReceiver rx({"127.0.0.1", 0, ""}, latest, &queue);
  rx.handle_datagram("10 1 0 0 0 0 0 1\n11 2 0 0 0 0 0 1\nrubbish\n9 0 0 0 0 0 0 1\n", 5.0);
  EXPECT_EQ(rx.counters().poses.load(), 2U);
  EXPECT_EQ(rx.counters().malformed_lines.load(), 1U);
  EXPECT_EQ(rx.counters().out_of_order.load(), 1U);
  EXPECT_EQ(latest.load()->t_s, 11.0);
  EXPECT_EQ(latest.load()->received_s, 5.0);
  PoseSample p;
  ASSERT_TRUE(queue.pop(p));
  EXPECT_EQ(p.x_m, 1.0);
}

// Real datagrams over loopback to the receiver running on its own thread.
TEST(OdometryUdpReceiver, ReceivesPosesOverLoopbackAndStopsOnRequest) {
  LatestPose latest;
  DropOldestQueue<PoseSample> queue(64);
  OdometryUdpReceiver rx({"127.0.0.1", 0, "127.0.0.1"}, latest, &queue);
  RunState state;
  std::thread thread([&] { rx.run(state); });

  asio::io_context io;
  udp::socket tx(io, udp::endpoint(udp::v4(), 0));
  const udp::endpoint dest(asio::ip::make_address("127.0.0.1"), rx.bound_port());
  for (int i = 0; i < 20; ++i) {
    const std::string line = std::to_string(100 + i) + " " + std::to_string(i) + " 0 0 0 0 0 1";
    tx.send_to(asio::buffer(line), dest);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (rx.counters().poses.load() < 20 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  state.request_stop();
  thread.join();  // returns within ~100 ms of the request
  EXPECT_EQ(rx.counters().datagrams.load(), 20U);
  EXPECT_EQ(rx.counters().poses.load(), 20U);
  ASSERT_TRUE(latest.load().has_value());
  EXPECT_EQ(latest.load()->t_s, 119.0);
  EXPECT_EQ(latest.load()->x_m, 19.0);
  EXPECT_EQ(queue.counters().pushed, 20U);
}

TEST(OdometryUdpReceiver, ABadBindAddressNamesTheKey) {
  LatestPose latest;
  try {
    OdometryUdpReceiver rx({"not-an-ip", 0, ""}, latest, nullptr);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("odometry.udp.bind_address"), std::string::npos);
  }
}

}  // namespace
}  // namespace sightline::daemon
