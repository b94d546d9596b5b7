// End to end through the real binary: simulate a short mine mission, replay it with the
// perception pipeline (issue 3), evaluate, and check that the artifacts are found.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

int run(const std::string& command) {
  return std::system((command + " > /dev/null 2>&1").c_str());
}

TEST(MissionEndToEnd, ReplayOfAShortMineMissionFindsItsLargeArtifacts) {
  const std::string bin = std::string(SIGHTLINE_BINARY_DIR) + "/bin/sightline";
  const fs::path dir = fs::temp_directory_path() / "sightline_mission_e2e";
  fs::remove_all(dir);
  const std::string sim = (dir / "sim").string(), out = (dir / "run").string();
  ASSERT_EQ(run(bin + " simulate --scene mine --seed 3 --duration 15 --out " + sim), 0);
  ASSERT_EQ(run(bin + " replay --pcap " + sim + "/scan.pcap --odom " + sim + "/odom.tum --config " +
                SIGHTLINE_SOURCE_DIR + "/config/sightline.yaml --out " + out),
            0);
  ASSERT_EQ(run(bin + " evaluate --truth " + sim + "/truth.json --run " + out), 0);

  // truth.json carries exactly the keys issue 4 fixes; the visibility lives beside it.
  std::ifstream truth_in(fs::path(sim) / "truth.json");
  const auto truth = nlohmann::json::parse(truth_in);
  std::vector<std::string> keys;
  for (const auto& [key, value] : truth.items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"duration_s", "objects", "path", "scene", "seed"}));
  std::vector<std::string> object_keys;
  for (const auto& [key, value] : truth["objects"][0].items()) object_keys.push_back(key);
  EXPECT_EQ(object_keys,
            (std::vector<std::string>{"category", "center", "class", "id", "obb", "reflectivity"}));
  EXPECT_TRUE(fs::exists(fs::path(sim) / "visibility.json"));

  std::ifstream in(fs::path(out) / "evaluation" / "metrics.json");
  ASSERT_TRUE(in.good());
  const auto m = nlohmann::json::parse(in);
  EXPECT_GE(m["proposals"].get<int>(), 3);
  EXPECT_GE(m["precision"].get<double>(), 0.8);
  EXPECT_GE(m["artifact_recall"].get<double>(), 0.4);
  for (const auto& a : m["per_artifact"]) {
    const std::string cls = a["class"];
    if (cls == "backpack" || cls == "survivor" || cls == "fire_extinguisher") {
      EXPECT_GE(a["proposals"].get<int>(), 1) << a["id"] << " " << cls;
      // Found from farther away than the static cameras see it.
      EXPECT_GT(a["lidar_range_m"].get<double>(), a["camera_range_m"].get<double>()) << cls;
    }
  }
  fs::remove_all(dir);
}

}  // namespace
