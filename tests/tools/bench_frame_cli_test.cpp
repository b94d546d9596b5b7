// `sightline bench frame` as external checks run it: every stage line, and a digest of the
// stage outputs that is the same for every frame (the work per frame is deterministic, which
// the callgrind count relies on) and that changes when the data does.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <regex>
#include <string>

namespace {

std::string run(const std::string& args) {
  const std::string command =
      std::string(SIGHTLINE_BINARY_DIR) + "/bin/sightline bench frame " + args + " 2>&1";
  std::string output;
  FILE* pipe = popen(command.c_str(), "r");
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe) != nullptr) output += buffer.data();
  EXPECT_EQ(pclose(pipe), 0) << output;
  return output;
}

std::string digest_of(const std::string& output) {
  std::smatch m;
  static const std::regex line("digest: +([0-9a-f]{16})");
  return std::regex_search(output, m, line) ? m[1].str() : "";
}

TEST(BenchFrameCli, PrintsEveryStageAndTheSameDigestForEveryFrame) {
  const std::string one = run("--frames 1");
  for (const char* stage : {"projection", "fill", "smooth", "normals", "ground", "label", "filter",
                            "merge", "propose", "total"}) {
    EXPECT_NE(one.find(std::string("  ") + stage + " "), std::string::npos) << stage << "\n" << one;
  }
  ASSERT_FALSE(digest_of(one).empty()) << one;
  EXPECT_EQ(digest_of(run("--frames 3")), digest_of(one));
}

TEST(BenchFrameCli, TheDigestFollowsTheData) {
  const std::string base = digest_of(run("--frames 1"));
  EXPECT_NE(digest_of(run("--frames 1 --noise 0.03")), base);
  EXPECT_NE(digest_of(run("--frames 1 --seed 11")), base);
}

// The paper's image and the 8 deg bend (config/table1.yaml): the digest docs/benchmarks.md
// lists for it, so that a change of results shows.
TEST(BenchFrameCli, TableOneReproducesThePapersImageDigest) {
  const std::string table1 =
      run("--frames 1 --config " + std::string(SIGHTLINE_SOURCE_DIR) + "/config/table1.yaml");
  EXPECT_NE(table1.find("image 180x1200"), std::string::npos) << table1;
  EXPECT_EQ(digest_of(table1), "7c2f68d4eb6efec5") << table1;
  EXPECT_NE(digest_of(run("--frames 1")), digest_of(table1));  // the defaults: 270 x 1800
}

}  // namespace
