#include "sightline/planner/waypoint_queue.hpp"

#include <gtest/gtest.h>

namespace sightline::planner {
namespace {

Waypoint at(std::uint32_t id, double pan_deg, double range_m, double created_s,
            double hfov_deg = 10.0, double radius_deg = 1.0) {
  Waypoint w;
  w.id = id;
  w.pose = {pan_deg, 0.0, 0.0};
  w.range_m = range_m;
  w.created_s = created_s;
  w.hfov_deg = hfov_deg;
  w.vfov_deg = hfov_deg;
  w.angular_radius_deg = radius_deg;
  return w;
}

TEST(WaypointQueue, NearestFirstByDefaultOldestFirstIfAsked) {
  WaypointQueue nearest({8, 100.0, QueueOrder::kNearestFirst, 1.0});
  nearest.push(at(1, 0, 30, 0.0));
  nearest.push(at(2, 90, 10, 1.0));
  nearest.push(at(3, -90, 20, 2.0));
  Waypoint w;
  ASSERT_TRUE(nearest.pop(3.0, w));
  EXPECT_EQ(w.id, 2U);
  ASSERT_TRUE(nearest.pop(3.0, w));
  EXPECT_EQ(w.id, 3U);
  WaypointQueue oldest({8, 100.0, QueueOrder::kOldestFirst, 1.0});
  oldest.push(at(1, 0, 30, 0.0));
  oldest.push(at(2, 90, 10, 1.0));
  ASSERT_TRUE(oldest.pop(3.0, w));
  EXPECT_EQ(w.id, 1U);
}

TEST(WaypointQueue, StaleWaypointsAreDroppedNotVisited) {
  WaypointQueue q({8, 5.0, QueueOrder::kNearestFirst, 1.0});
  q.push(at(1, 0, 5, 0.0));  // nearest, but old
  q.push(at(2, 90, 50, 4.0));
  Waypoint w;
  ASSERT_TRUE(q.pop(6.0, w));
  EXPECT_EQ(w.id, 2U);
  EXPECT_EQ(q.counters().stale, 1U);
  EXPECT_FALSE(q.pop(6.0, w));
}

TEST(WaypointQueue, MergesWhatOneViewCovers) {
  WaypointQueue q({8, 100.0, QueueOrder::kNearestFirst, 1.0});
  std::uint32_t into = 0;
  EXPECT_EQ(q.push(at(1, 0, 10, 0.0, 20.0, 1.0), &into), PushResult::kQueued);
  // 5 deg off-axis, 1 deg radius, 1 deg margin: inside the 10 deg half-angle.
  EXPECT_EQ(q.push(at(2, 5, 12, 0.0, 6.0, 1.0), &into), PushResult::kMerged);
  EXPECT_EQ(into, 1U);
  // 9 deg off: 9 + 1 + 1 > 10, a view of its own.
  EXPECT_EQ(q.push(at(3, 9, 12, 0.0, 6.0, 1.0), &into), PushResult::kQueued);
  // A wide view that covers the queued narrow one at 40 deg replaces it, keeping its id.
  EXPECT_EQ(q.push(at(4, 40, 8, 0.0, 4.0, 0.5)), PushResult::kQueued);
  EXPECT_EQ(q.push(at(5, 41, 7, 0.0, 30.0, 1.0), &into), PushResult::kMerged);
  EXPECT_EQ(into, 4U);
  EXPECT_EQ(q.size(), 3U);
  Waypoint w;
  ASSERT_TRUE(q.pop(0.0, w));
  EXPECT_EQ(w.id, 4U);
  EXPECT_DOUBLE_EQ(w.hfov_deg, 30.0);
  EXPECT_EQ(w.merged, 1);
}

TEST(WaypointQueue, FullQueueRefusesAndCounts) {
  WaypointQueue q({2, 100.0, QueueOrder::kNearestFirst, 1.0});
  EXPECT_EQ(q.push(at(1, 0, 1, 0)), PushResult::kQueued);
  EXPECT_EQ(q.push(at(2, 90, 1, 0)), PushResult::kQueued);
  EXPECT_EQ(q.push(at(3, -90, 1, 0)), PushResult::kFull);
  EXPECT_EQ(q.counters().full, 1U);
}

}  // namespace
}  // namespace sightline::planner
