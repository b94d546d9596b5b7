// `sightline replay` through the waypoint planner (issue 5): a short simulated capture is
// replayed; every line of proposals.jsonl must be a unique waypoint the head can reach
// (pan/tilt/zoom inside the profile's limits), the map must have skipped some proposals as
// already observed (written to skipped_proposals.jsonl with their reason), and no two unique
// proposals may sit within a voxel of each other.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sightline/config/head_config.hpp"
#include "support/cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using sightline::test::read_jsonl;
using sightline::test::run_quiet;

class ReplayPlannerEndToEnd : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ =
        fs::temp_directory_path() / ("sightline_replay_planner_e2e_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    ASSERT_EQ(run_quiet(bin() + " simulate --scene mine --seed 2 --duration 12 --out " + sim()), 0);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string bin() { return std::string(SIGHTLINE_BINARY_DIR) + "/bin/sightline"; }
  static std::string sim() { return (dir_ / "sim").string(); }
  static std::string head_file() {
    return std::string(SIGHTLINE_SOURCE_DIR) + "/config/heads/sony_evi_d70.yaml";
  }
  static int replay(const fs::path& out, const std::string& extra,
                    const std::string& config = std::string(SIGHTLINE_SOURCE_DIR) +
                                                "/config/sightline.yaml") {
    return run_quiet(bin() + " replay --pcap " + sim() + "/scan.pcap --odom " + sim() +
                     "/odom.tum --config " + config + " --out " + out.string() + " " + extra);
  }
  // A config of its own folder that only names the head profile (relative to that folder).
  static std::string config_naming_head(const std::string& name, const std::string& profile) {
    const fs::path file = dir_ / name / "sightline.yaml";
    fs::create_directories(file.parent_path());
    std::ofstream(file) << "head:\n  profile: " << profile << "\n";
    return file.string();
  }
  static inline fs::path dir_;
};

TEST_F(ReplayPlannerEndToEnd, UniqueProposalsAreReachableAndNotAlreadyObserved) {
  const fs::path out = dir_ / "planned";
  ASSERT_EQ(replay(out, "--head " + head_file()), 0);
  const sightline::ptz::HeadModel head = sightline::config::load_head_config(head_file()).model;
  const std::vector<json> unique = read_jsonl(out / "proposals.jsonl");
  const std::vector<json> skipped = read_jsonl(out / "skipped_proposals.jsonl");
  ASSERT_GE(unique.size(), 2U);
  for (const json& p : unique) {
    for (const char* key : {"pan_deg", "tilt_deg", "zoom", "unique", "center_world", "t"}) {
      ASSERT_TRUE(p.contains(key)) << key << " in " << p.dump();
    }
    EXPECT_TRUE(p["unique"].get<bool>());
    EXPECT_FALSE(p.contains("skip_reason"));
    EXPECT_GE(p["pan_deg"].get<double>(), head.pan_min_deg);
    EXPECT_LE(p["pan_deg"].get<double>(), head.pan_max_deg);
    EXPECT_GE(p["tilt_deg"].get<double>(), head.tilt_min_deg);
    EXPECT_LE(p["tilt_deg"].get<double>(), head.tilt_max_deg);
    EXPECT_GE(p["zoom"].get<double>(), head.zoom_min);
    EXPECT_LE(p["zoom"].get<double>(), head.zoom_max);
  }
  // The ideal head looked at every unique proposal, so the map must have caught re-detections.
  int already_observed = 0;
  for (const json& p : skipped) {
    EXPECT_FALSE(p["unique"].get<bool>());
    ASSERT_TRUE(p.contains("skip_reason"));
    if (p["skip_reason"] == "already observed") ++already_observed;
  }
  EXPECT_GE(already_observed, 1);
  // No unique proposal inside the voxel of an earlier one (0.2 m voxels: 0.35 m is the
  // diagonal).
  for (std::size_t i = 0; i < unique.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      double d2 = 0.0;
      for (int k = 0; k < 3; ++k) {
        const double d =
            unique[i]["center_world"][k].get<double>() - unique[j]["center_world"][k].get<double>();
        d2 += d * d;
      }
      EXPECT_GT(d2, 0.35 * 0.35) << unique[i].dump() << " vs " << unique[j].dump();
    }
  }
  std::ifstream summary_in(out / "summary.json");
  const json summary = json::parse(summary_in);
  EXPECT_EQ(summary["proposals"].get<std::size_t>(), unique.size());
  EXPECT_EQ(summary["proposals_skipped"].get<std::size_t>(), skipped.size());
}

// Without --head, replay plans for the head the config names, as the daemon would drive it.
TEST_F(ReplayPlannerEndToEnd, TheConfigsHeadProfileIsUsedWithoutHeadOption) {
  const fs::path pelco = fs::path(SIGHTLINE_SOURCE_DIR) / "config/heads/generic_pelco_d.yaml";
  fs::create_directories(dir_ / "pelco_config/heads");
  fs::copy_file(pelco, dir_ / "pelco_config/heads/pelco.yaml");
  const fs::path out = dir_ / "pelco";
  ASSERT_EQ(replay(out, "", config_naming_head("pelco_config", "heads/pelco.yaml")), 0);
  std::ifstream summary_in(out / "summary.json");
  const json summary = json::parse(summary_in);
  EXPECT_EQ(fs::path(summary["head"].get<std::string>()), dir_ / "pelco_config/heads/pelco.yaml");
  const sightline::ptz::HeadModel head = sightline::config::load_head_config(pelco).model;
  const std::vector<json> unique = read_jsonl(out / "proposals.jsonl");
  ASSERT_GE(unique.size(), 1U);
  for (const json& p : unique) {
    EXPECT_GE(p["zoom"].get<double>(), head.zoom_min);
    EXPECT_LE(p["zoom"].get<double>(), head.zoom_max);
  }
}

TEST_F(ReplayPlannerEndToEnd, AMissingConfigHeadProfileFailsWithoutOutput) {
  const fs::path out = dir_ / "absent_config_head";
  EXPECT_NE(replay(out, "", config_naming_head("absent_config", "heads/absent.yaml")), 0);
  EXPECT_FALSE(fs::exists(out / "proposals.jsonl"));
}

TEST_F(ReplayPlannerEndToEnd, MissingHeadProfileFailsWithoutOutput) {
  const fs::path out = dir_ / "no_head";
  EXPECT_NE(replay(out, "--head " + (dir_ / "absent.yaml").string()), 0);
  EXPECT_FALSE(fs::exists(out / "proposals.jsonl"));
}

}  // namespace
