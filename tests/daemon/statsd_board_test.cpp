#include "sightline/daemon/statsd_board.hpp"

#include <gtest/gtest.h>

#include "sightline/daemon/statsd.hpp"

namespace sightline::daemon {
namespace {

TEST(StatsdBoard, ReadsBackWhatTheBatcherWrites) {
  StatsdBatcher b("sightline", "robot:r1", 1432);
  b.counter("packets.received", 84);
  b.gauge("queue.depth", 3, "queue:packets");
  b.timing_ms("frame", 4.5);
  StatsdBoard board;
  for (const auto& d : b.take_datagrams()) board.ingest(d);
  b.counter("packets.received", 16);
  for (const auto& d : b.take_datagrams()) board.ingest(d);
  const auto& e = board.entries();
  ASSERT_TRUE(e.count("sightline.packets.received{robot:r1}"));
  EXPECT_EQ(e.at("sightline.packets.received{robot:r1}").value, 100.0);
  EXPECT_EQ(e.at("sightline.packets.received{robot:r1}").last_delta, 16.0);
  EXPECT_EQ(e.at("sightline.queue.depth{robot:r1,queue:packets}").value, 3.0);
  EXPECT_EQ(e.at("sightline.frame{robot:r1}").type, 'm');
  EXPECT_EQ(board.malformed_lines(), 0U);
}

TEST(StatsdBoard, CountsMalformedLinesAndScalesSampledCounters) {
  StatsdBoard board;
  EXPECT_EQ(board.ingest("a:1|c|@0.5\nnocolon|c\nb:x|g\nc:1|zz\n:1|c\nd:2|g"), 2);
  EXPECT_EQ(board.malformed_lines(), 4U);
  EXPECT_EQ(board.entries().at("a").value, 2.0);
  EXPECT_EQ(board.entries().at("d").value, 2.0);
}

}  // namespace
}  // namespace sightline::daemon
