#include "sightline/perception/tunables.hpp"

#include "sightline/perception/frame_pipeline.hpp"

namespace sightline::perception {

PerceptionOptions with_tunables(const PerceptionOptions& running, const PerceptionOptions& fresh) {
  PerceptionOptions o = fresh;
  o.poses = running.poses;
  o.accumulation.window_scans = running.accumulation.window_scans;
  o.accumulation.max_points_per_scan = running.accumulation.max_points_per_scan;
  o.projection = running.projection;
  o.smooth = running.smooth;
  o.ground.savitzky_golay_window = running.ground.savitzky_golay_window;
  o.ground.max_baseline_rows = running.ground.max_baseline_rows;  // sizes its row ring
  o.label.max_clusters = running.label.max_clusters;
  o.proposals.max_remembered = running.proposals.max_remembered;
  return o;
}

void FramePipeline::retune(const PerceptionOptions& options) {
  options_ = with_tunables(options_, options);
  window_.retune(options_.accumulation);
  filler_.retune(options_.fill);
  normal_estimator_.retune(options_.normals);
  ground_.retune(options_.ground);
  labeler_.retune(options_.projection, options_.label);
  analyzer_.retune(options_.label, options_.filter);
  merger_.retune(options_.merge);
  memory_.retune(options_.proposals);
}

}  // namespace sightline::perception
