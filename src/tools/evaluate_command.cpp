// `sightline evaluate --truth truth.json --run DIR [--out REPORT_DIR]`: scores a replay's
// proposals against a mission's ground truth the way the paper did (see eval_metrics.hpp).
// DIR holds proposals.jsonl and clusters.jsonl; for the segmentation ablation, DIR may instead
// (or also) hold one sub-folder per mode: depth/, depth+intensity/, full/.
#include <fmt/core.h>

#include <filesystem>

#include "commands.hpp"
#include "eval_report.hpp"

namespace sightline::tools {
namespace {

struct EvaluateArgs {
  std::string truth;
  std::string run;
  std::string out;
  double match_distance_m = 0.3;
};

void run_evaluate(const EvaluateArgs& args) {
  namespace fs = std::filesystem;
  const eval::Truth truth = eval::read_truth(args.truth);
  std::vector<eval::RunRecords> modes;
  std::optional<eval::RunRecords> main;
  const fs::path root(args.run);
  if (fs::exists(root / "proposals.jsonl")) {
    main = eval::read_run(args.run, "full");
    modes.push_back(*main);
  }
  for (const char* mode : {"depth", "depth+intensity", "full"}) {
    const fs::path sub = root / mode;
    if (!fs::is_directory(sub)) continue;
    eval::RunRecords run = eval::read_run(sub.string(), mode);
    if (!main && run.mode == "full" && run.has_proposals) main = run;
    bool duplicate = false;
    for (const auto& m : modes) duplicate = duplicate || m.mode == run.mode;
    if (!duplicate) modes.push_back(std::move(run));
  }
  if (!main) {
    throw eval::EvalInputError(args.run +
                               ": no proposals.jsonl (neither in the folder nor in "
                               "its full/ sub-folder); run `sightline replay --out " +
                               args.run + "` first");
  }
  eval::EvalOptions options;
  options.match_distance_m = args.match_distance_m;
  const eval::Metrics metrics = eval::evaluate(truth, *main, modes, options);
  const std::string out = args.out.empty() ? (root / "evaluation").string() : args.out;
  eval::write_report(eval::ReportInputs{truth, metrics, args.truth, main->dir}, out);

  fmt::print(
      "{} seed {}: {} proposals, precision {}, artifact recall {:.1f} % ({}/{}), "
      "{:.2f} proposals per object, median first-proposal range {} m vs static camera {} m\n",
      truth.scene, truth.seed, metrics.proposals,
      metrics.proposals ? fmt::format("{:.1f} %", 100.0 * metrics.precision) : "-",
      100.0 * metrics.artifact_recall, metrics.artifacts_found, metrics.artifacts,
      metrics.proposals_per_object,
      metrics.median_lidar_range_m ? fmt::format("{:.2f}", *metrics.median_lidar_range_m) : "-",
      metrics.median_camera_range_m ? fmt::format("{:.2f}", *metrics.median_camera_range_m) : "-");
  for (const eval::ModeScore& s : metrics.ablation) {
    fmt::print("  {:<16} {:>5} frames  {:>7.1f} FP per 100 frames\n", s.mode, s.frames,
               s.fp_per_100_frames);
  }
  fmt::print("wrote {}/report.md, metrics.json, map.png, ranges.png, ablation.png\n", out);
}

}  // namespace

void add_evaluate_command(CLI::App& app) {
  auto args = std::make_shared<EvaluateArgs>();
  CLI::App* cmd = app.add_subcommand("evaluate", "Score a replay against a mission's truth.json");
  cmd->add_option("--truth", args->truth, "truth.json of the mission")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--run", args->run,
                  "Replay output folder (or a folder of depth/, depth+intensity/, full/)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--out", args->out, "Report folder (default RUN/evaluation)");
  cmd->add_option("--match-distance", args->match_distance_m,
                  "Matching distance to the oriented box [m]")
      ->check(CLI::Range(0.0, 5.0))
      ->capture_default_str();
  cmd->callback([args] { run_evaluate(*args); });
}

}  // namespace sightline::tools
