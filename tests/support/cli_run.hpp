#pragma once
// Running the project's binaries from end-to-end tests and reading their JSON-lines outputs.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sightline::test {

// Runs a shell command with its output discarded; returns its exit status as system() does.
inline int run_quiet(const std::string& command) {
  return std::system((command + " > /dev/null 2>&1").c_str());
}

// One JSON value per line of a .jsonl file (none if the file is missing).
inline std::vector<nlohmann::json> read_jsonl(const std::filesystem::path& file) {
  std::vector<nlohmann::json> lines;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

}  // namespace sightline::test
