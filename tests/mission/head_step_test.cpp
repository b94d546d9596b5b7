// The head stage on a virtual clock, with a scripted head: every proposal gets a decision, the
// head moves to waypoints in turn and the moves are recorded, a view is marked observed (so that
// a new proposal on the same object is skipped) at arrival without a camera and only after the
// detector's capture with one, an absent head is retried with backoff and an idle head probed,
// and a replay's head whose move ended in the sensor's future waits for the sensor.
#include "sightline/mission/head_step.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "sightline/mission/offline_mission.hpp"

namespace sightline::mission {
namespace {

class ScriptedHead final : public drivers::HeadControl {
 public:
  explicit ScriptedHead(time::VirtualClock& clock) : clock_(clock) {}
  bool connect() override {
    ++connects;
    return present;
  }
  drivers::MoveResult move_to(const ptz::PtzPose& target) override {
    moves.push_back(target);
    clock_.advance_by(move_time);
    drivers::MoveResult r;
    r.status = present ? drivers::MoveStatus::kArrived : drivers::MoveStatus::kLinkDown;
    r.pose_valid = present;
    r.achieved = target;
    r.attempts = 1;
    r.elapsed_s = time::to_seconds(move_time);
    return r;
  }
  bool query_pose(ptz::PtzPose& pose) override {
    ++queries;
    pose = {};
    return present;
  }
  void disconnect() override {}
  std::string link_error() const override { return present ? "" : "unplugged"; }

  bool present = true;
  time::Duration move_time = std::chrono::seconds(1);
  int connects = 0;
  int queries = 0;
  std::vector<ptz::PtzPose> moves;

 private:
  time::VirtualClock& clock_;
};

class StillRobot final : public PoseSource {
 public:
  std::optional<perception::TimedPose> pose_at(double t) const override {
    perception::TimedPose p;
    p.time_s = t;
    return p;
  }
};

class Records final : public RecordSink {
 public:
  void scan(const ScanRecord&) override {}
  void cluster(const ClusterRecord&) override {}
  void frame(const FrameRecord&) override {}
  void proposal(const ProposalRecord& r) override { proposals.push_back(r); }
  void head_move(const HeadMoveRecord& r) override { moves.push_back(r); }
  void detection(const DetectionRecord&) override {}
  std::vector<ProposalRecord> proposals;
  std::vector<HeadMoveRecord> moves;
};

class Views final : public SettledListener {
 public:
  drivers::CapturedFrame* frame_slot() override { return &frame; }
  void on_settled(const SettledView& v, drivers::CapturedFrame*) override { views.push_back(v); }
  drivers::CapturedFrame frame;
  std::vector<SettledView> views;
};

class OneFrameCamera final : public drivers::FrameSource {
 public:
  bool newest_after(time::Duration after, time::Duration, drivers::CapturedFrame& out) override {
    out.capture_time = after;
    out.image.reshape(4, 4);
    ++frames;
    return true;
  }
  drivers::CameraState state() const override { return drivers::CameraState::kStreaming; }
  std::string describe() const override { return "test camera"; }
  int frames = 0;
};

ptz::HeadModel head_model() {
  ptz::HeadModel m;
  m.T_lidar_ptz = Eigen::Isometry3d::Identity();
  m.zoom_table[0] = {0.0, 60.0};
  m.zoom_table[1] = {16384.0, 3.0};
  m.zoom_table_size = 2;
  return m;
}

// An object 3 m straight ahead of the robot at the origin.
ProposalRecord object_ahead(std::uint64_t id, double t) {
  ProposalRecord p;
  p.id = id;
  p.t = t;
  p.center_world = {3.0, 0.0, 0.0};
  p.center_lidar = {3.0, 0.0, 0.0};
  p.extent = {0.4, 0.4, 0.4};
  return p;
}

class HeadStepTest : public ::testing::Test {
 protected:
  HeadStepTest()
      : clock_(time::from_seconds(10.0)), timeline_(clock_), head_(clock_), depth_(projection()) {
    options_.head = head_model();
    options_.reconnect_initial_s = 0.5;
    options_.reconnect_max_s = 2.0;
    // The LiDAR saw a wall 3.2 m away all around: the object's front is in the marked band.
    perception::RangeImage image(projection());
    std::fill(image.range.begin(), image.range.end(), 3.2F);
    depth_.back().assign(image, perception::TimedPose{}, 0);
    depth_.publish();
  }
  static perception::ProjectionOptions projection() {
    perception::ProjectionOptions p;
    p.rows = 60;
    p.cols = 360;
    return p;
  }
  std::unique_ptr<HeadStep> make(drivers::FrameSource* camera = nullptr,
                                 drivers::HeadControl* head = nullptr) {
    auto step = std::make_unique<HeadStep>(options_, head ? head : &head_, camera, clock_,
                                           timeline_, robot_);
    step->set_depth(&depth_);
    return step;
  }

  time::VirtualClock clock_;
  VirtualTimeline timeline_;
  ScriptedHead head_;
  StillRobot robot_;
  DepthExchange depth_;
  HeadStepOptions options_;
  Records records_;
  Views views_;
};

TEST_F(HeadStepTest, AProposalIsQueuedVisitedAndItsObjectThenCountsAsObserved) {
  auto step = make();
  step->plan(object_ahead(1, 10.0), records_);
  ASSERT_EQ(records_.proposals.size(), 1U);
  EXPECT_EQ(records_.proposals[0].decision, PlanDecision::kQueued);
  EXPECT_NEAR(records_.proposals[0].pan_deg, 0.0, 1e-9);
  EXPECT_TRUE(step->advance(10.0, records_, views_));
  ASSERT_EQ(records_.moves.size(), 1U);
  const HeadMoveRecord& m = records_.moves[0];
  EXPECT_EQ(m.status.view(), "arrived");
  EXPECT_EQ(m.proposal, 1U);
  EXPECT_NEAR(m.started_t, 10.0, 1e-9);
  EXPECT_NEAR(m.t, 11.0, 1e-9) << "the move took the head's time";
  ASSERT_EQ(views_.views.size(), 1U);
  EXPECT_FALSE(views_.views[0].frame_captured);
  EXPECT_EQ(step->counters().captures_marked.load(), 1U) << "no camera: marked at arrival";
  step->plan(object_ahead(2, 11.5), records_);
  EXPECT_EQ(records_.proposals.back().decision, PlanDecision::kSkipped);
  EXPECT_EQ(records_.proposals.back().skip_reason.view(), "already observed");
}

TEST_F(HeadStepTest, WithACameraAViewCountsAsObservedOnlyOnceTheDetectorHasLookedAtIt) {
  OneFrameCamera camera;
  auto step = make(&camera);
  step->plan(object_ahead(1, 10.0), records_);
  ASSERT_TRUE(step->advance(10.0, records_, views_));
  ASSERT_EQ(views_.views.size(), 1U);
  EXPECT_TRUE(views_.views[0].frame_captured);
  EXPECT_TRUE(records_.moves[0].frame_captured);
  EXPECT_EQ(step->counters().captures_marked.load(), 0U);
  step->plan(object_ahead(2, 11.1), records_);
  EXPECT_EQ(records_.proposals.back().decision, PlanDecision::kQueued)
      << "the detector has not seen the view yet: the object gets a look of its own";
  CaptureReport c;
  c.waypoint = views_.views[0].waypoint;
  c.t = views_.views[0].t;
  c.achieved = views_.views[0].achieved;
  c.robot = views_.views[0].robot;
  step->on_capture(c, depth_.newest());
  step->plan(object_ahead(3, 11.5), records_);
  EXPECT_EQ(records_.proposals.back().skip_reason.view(), "already observed");
}

TEST_F(HeadStepTest, ARelocalisationDropsTheOldTracksWaypointsMapAndLateCaptures) {
  OneFrameCamera camera;
  auto step = make(&camera);
  step->plan(object_ahead(1, 10.0), records_);
  ProposalRecord left = object_ahead(2, 10.0);
  left.center_world = left.center_lidar = {0.0, 6.0, 0.0};  // another view, still queued below
  step->plan(left, records_);
  ASSERT_TRUE(step->advance(10.0, records_, views_));
  ASSERT_EQ(views_.views.size(), 1U);
  CaptureReport c;
  c.waypoint = views_.views[0].waypoint;
  c.t = views_.views[0].t;
  c.achieved = views_.views[0].achieved;
  c.robot = views_.views[0].robot;
  ASSERT_EQ(step->counters().pending.load(), 1U);

  step->restart_track(11.5);
  EXPECT_EQ(step->counters().pending.load(), 0U) << "the left view was planned on the old track";
  EXPECT_EQ(step->counters().dropped_at_restart.load(), 1U);
  EXPECT_EQ(step->counters().track_restarts.load(), 1U);
  EXPECT_FALSE(step->advance(12.0, records_, views_)) << "nothing left to visit";
  step->on_capture(c, depth_.newest());  // the detector finishes the old track's view
  EXPECT_EQ(step->counters().voxels.load(), 0U) << "a view from before the restart is not marked";
  step->plan(object_ahead(3, 12.0), records_);
  EXPECT_EQ(records_.proposals.back().decision, PlanDecision::kQueued)
      << "the new track's map is empty: the object gets a look";
}

TEST_F(HeadStepTest, AReplaysHeadWhoseMoveEndedInTheSensorsFutureWaitsForTheSensor) {
  auto step = make();
  step->plan(object_ahead(1, 10.0), records_);
  ProposalRecord far = object_ahead(2, 10.0);
  far.center_world = far.center_lidar = {0.0, 6.0, 0.0};  // to the left, another view
  step->plan(far, records_);
  ASSERT_TRUE(step->advance(10.0, records_, views_));  // ends at 11.0 on the head's clock
  EXPECT_FALSE(step->advance(10.5, records_, views_)) << "the sensor has not reached 11.0";
  EXPECT_EQ(records_.moves.size(), 1U);
  EXPECT_TRUE(step->advance(11.2, records_, views_));
  ASSERT_EQ(records_.moves.size(), 2U);
  EXPECT_NEAR(records_.moves[1].started_t, 11.2, 1e-9) << "an idle head catches up with the sensor";
}

TEST_F(HeadStepTest, AnAbsentHeadIsRetriedWithABackoffThatDoubles) {
  head_.present = false;
  auto step = make();
  EXPECT_FALSE(step->advance(10.0, records_, views_));
  EXPECT_EQ(step->state(), HeadState::kUnavailable);
  EXPECT_EQ(head_.connects, 1);
  step->advance(10.0, records_, views_);
  EXPECT_EQ(head_.connects, 1) << "within the 0.5 s backoff";
  clock_.advance_by(std::chrono::milliseconds(500));
  step->advance(clock_.now_s(), records_, views_);
  EXPECT_EQ(head_.connects, 2);
  clock_.advance_by(std::chrono::milliseconds(900));
  step->advance(clock_.now_s(), records_, views_);
  EXPECT_EQ(head_.connects, 2) << "the backoff doubled to 1 s";
  head_.present = true;
  clock_.advance_by(std::chrono::milliseconds(100));
  step->advance(clock_.now_s(), records_, views_);
  EXPECT_EQ(head_.connects, 3);
  EXPECT_EQ(step->state(), HeadState::kIdle);
  EXPECT_EQ(step->counters().reconnects.load(), 0U) << "first contact, not a reconnection";
}

TEST_F(HeadStepTest, AnIdleHeadIsAskedWhereItIsSoThatAnUnpluggedOneIsNoticed) {
  options_.idle_probe_s = 1.0;
  auto step = make();
  step->advance(10.0, records_, views_);  // connects
  EXPECT_EQ(head_.queries, 0);
  clock_.advance_by(std::chrono::milliseconds(999));
  step->advance(clock_.now_s(), records_, views_);
  EXPECT_EQ(head_.queries, 0);
  clock_.advance_by(std::chrono::milliseconds(1));
  head_.present = false;
  step->advance(clock_.now_s(), records_, views_);
  EXPECT_EQ(head_.queries, 1);
  EXPECT_EQ(step->state(), HeadState::kUnavailable);
  head_.present = true;
  clock_.advance_by(std::chrono::milliseconds(600));
  step->advance(clock_.now_s(), records_, views_);
  EXPECT_EQ(step->state(), HeadState::kIdle);
  EXPECT_EQ(step->counters().reconnects.load(), 1U);
}

TEST_F(HeadStepTest, WithoutAHeadEveryProposalIsRecordedAsSkipped) {
  options_.configured = false;
  HeadStep step(options_, nullptr, nullptr, clock_, timeline_, robot_);
  step.plan(object_ahead(1, 10.0), records_);
  ASSERT_EQ(records_.proposals.size(), 1U);
  EXPECT_EQ(records_.proposals[0].skip_reason.view(), "no head");
  EXPECT_FALSE(step.advance(10.0, records_, views_));
  EXPECT_EQ(step.state(), HeadState::kDisabled);
}

}  // namespace
}  // namespace sightline::mission
