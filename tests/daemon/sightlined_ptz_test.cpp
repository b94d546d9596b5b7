// sightlined as a process with its PTZ thread: a short simulated mine mission is replayed while
// the simulated VISCA head answers on a pty (tools::PtySimulator, in this process). The head
// moves land in head_moves.jsonl with the pose the head REPORTED; with the device absent the
// daemon still writes every proposal and reports the head unavailable in STATUS and metrics.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "daemon/daemon_process.hpp"
#include "ptz_sim_pty.hpp"
#include "sightline/config/head_config.hpp"

namespace sightline::test {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;

std::string bin(const char* name) {
  return std::string(SIGHTLINE_BINARY_DIR) + "/bin/" + name;
}
std::string head_profile() {
  return std::string(SIGHTLINE_SOURCE_DIR) + "/config/heads/sony_evi_d70.yaml";
}

std::vector<std::string> read_lines(const fs::path& p) {
  std::vector<std::string> out;
  std::ifstream in(p);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class SightlinedPtz : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    sim_dir_ = fs::temp_directory_path() / ("sightlined-ptz-" + std::to_string(::getpid()));
    fs::remove_all(sim_dir_);
    fs::create_directories(sim_dir_);
    const std::string cmd =
        bin("sightline") + " simulate --scene mine --seed 1 --duration 8 --out " +
        (sim_dir_ / "sim").string() + " > " + (sim_dir_ / "sim.log").string() + " 2>&1";
    sim_ok_ = std::system(cmd.c_str()) == 0;
  }
  static void TearDownTestSuite() { fs::remove_all(sim_dir_); }

  void SetUp() override {
    ASSERT_TRUE(sim_ok_) << read_text(sim_dir_ / "sim.log");
    dir_ = sim_dir_ / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::create_directories(dir_);
  }

  void write_config(const std::string& device) const {
    std::ofstream cfg(dir_ / "sightline.yaml");
    cfg << "threads:\n  lock_memory: false\n"
           "  receiver: {priority: 0}\n  odometry: {priority: 0}\n  realtime: {priority: 0}\n"
           "  ptz: {priority: 0}\n"
           "metrics:\n  interval_s: 0.2\n"
           "head:\n  profile: "
        << head_profile() << "\n  device: " << device << "\n";
  }

  // Replays the capture at 2x and waits for --exit-when-done; returns the exit status.
  std::optional<int> run_daemon(const std::vector<std::string>& extra = {}) const {
    std::vector<std::string> args = {bin("sightlined"),
                                     "--config",
                                     (dir_ / "sightline.yaml").string(),
                                     "--replay",
                                     (sim_dir_ / "sim" / "scan.pcap").string(),
                                     "--odom",
                                     (sim_dir_ / "sim" / "odom.tum").string(),
                                     "--speed",
                                     "2",
                                     "--out",
                                     (dir_ / "out").string(),
                                     "--exit-when-done"};
    args.insert(args.end(), extra.begin(), extra.end());
    DaemonProcess daemon(args, {}, dir_ / "sightlined.log");
    if (!daemon.started()) return std::nullopt;
    return daemon.wait(milliseconds(60000));  // an upper bound for slow ASan builds
  }

  static inline fs::path sim_dir_;
  static inline bool sim_ok_ = false;
  fs::path dir_;
};

TEST_F(SightlinedPtz, PicksUpTheHeadWhenItAppearsAndLogsConfirmedMoves) {
  const config::HeadConfig head = config::load_head_config(head_profile());
  const std::string link = (dir_ / "ttyPTZ").string();
  tools::PtySimulator sim(head.model, link, 0.002);
  write_config(link);
  // The head appears half a second after the daemon started: it must pick it up (backoff).
  std::string error;
  bool sim_started = false;
  std::thread plug_in([&] {
    std::this_thread::sleep_for(milliseconds(500));
    sim_started = sim.start(error);
  });
  const auto status = run_daemon();
  plug_in.join();
  ASSERT_TRUE(sim_started) << error;
  sim.stop();
  ASSERT_TRUE(status.has_value()) << read_text(dir_ / "sightlined.log");
  EXPECT_EQ(*status, 0) << read_text(dir_ / "sightlined.log");

  const auto proposals = read_lines(dir_ / "out" / "proposals.jsonl");
  ASSERT_FALSE(proposals.empty()) << read_text(dir_ / "sightlined.log");
  const auto moves = read_lines(dir_ / "out" / "head_moves.jsonl");
  ASSERT_FALSE(moves.empty()) << read_text(dir_ / "sightlined.log");
  int arrived = 0;
  for (const std::string& line : moves) {
    const auto j = nlohmann::json::parse(line);
    for (const char* k : {"t", "waypoint", "commanded", "achieved", "status"}) {
      EXPECT_TRUE(j.contains(k)) << k << " in " << line;
    }
    if (j["status"] != "arrived") continue;
    ++arrived;
    // Arrival means the head's own position reply is within the profile's tolerances.
    EXPECT_NEAR(j["achieved"]["pan_deg"].get<double>(), j["commanded"]["pan_deg"].get<double>(),
                head.model.pan_tolerance_deg)
        << line;
    EXPECT_NEAR(j["achieved"]["tilt_deg"].get<double>(), j["commanded"]["tilt_deg"].get<double>(),
                head.model.tilt_tolerance_deg)
        << line;
    EXPECT_NEAR(j["achieved"]["zoom"].get<double>(), j["commanded"]["zoom"].get<double>(),
                head.model.zoom_tolerance)
        << line;
  }
  EXPECT_GT(arrived, 0) << read_text(dir_ / "out" / "head_moves.jsonl");
  // The simulated head saw the daemon's commands: it is no longer at home.
  const ptz::PtzPose p = sim.pose_deg();
  EXPECT_TRUE(p.pan_deg != 0.0 || p.tilt_deg != 0.0 || p.zoom != 0.0);
  const std::string log = read_text(dir_ / "sightlined.log");
  EXPECT_NE(log.find("PTZ head:"), std::string::npos);
  EXPECT_NE(log.find("connected"), std::string::npos) << log;
}

TEST_F(SightlinedPtz, WithoutTheHeadWritesProposalsAndReportsItUnavailable) {
  write_config((dir_ / "no-such-tty").string());
  auto metrics = DatagramListener::udp_loopback();
  ASSERT_TRUE(metrics.ok());
  std::string ptz_metric;
  std::thread listener([&] {
    for (int i = 0; i < 40 && ptz_metric.empty(); ++i) {
      const auto d = metrics.receive(250);
      if (!d) continue;
      const auto at = d->find("sightline.ptz.available:");
      if (at != std::string::npos) ptz_metric = d->substr(at, d->find('\n', at) - at);
    }
  });
  const auto status = run_daemon({"--metrics", "127.0.0.1:" + std::to_string(metrics.port())});
  listener.join();
  ASSERT_TRUE(status.has_value()) << read_text(dir_ / "sightlined.log");
  EXPECT_EQ(*status, 0) << read_text(dir_ / "sightlined.log");
  EXPECT_FALSE(read_lines(dir_ / "out" / "proposals.jsonl").empty())
      << read_text(dir_ / "sightlined.log");
  EXPECT_TRUE(read_lines(dir_ / "out" / "head_moves.jsonl").empty());
  EXPECT_EQ(ptz_metric, "sightline.ptz.available:0|g|#state:unavailable");
  const std::string log = read_text(dir_ / "sightlined.log");
  EXPECT_NE(log.find("PTZ unavailable (0 moves"), std::string::npos) << log;
}

}  // namespace
}  // namespace sightline::test
