#pragma once
// The waypoint planner inside `sightline replay`. Replay has no physical head, so it models an
// IDEAL head: it reaches every unique waypoint at once and captures there, and the capture is
// marked in the observed-voxel map (depth from the frame's LiDAR range image) before the next
// proposal is decided. Proposals the map says were already seen are not unique.

#include <memory>
#include <string>

#include "sightline/config/daemon_head_config.hpp"
#include "sightline/perception/frame_pipeline.hpp"
#include "sightline/planner/waypoint_planner.hpp"
#include "sightline/ptz/head_model.hpp"

namespace sightline::tools {

// The head profile replay uses: `head_file` (--head) when given, else the config's
// head.profile (already resolved against the config's folder), as the daemon does. A config that
// does not name one and sits outside the tree (a copy in out/) falls back to
// config/heads/sony_evi_d70.yaml from the working directory. Throws naming head.profile and
// what was tried when none exists.
std::string replay_head_profile(const std::string& head_file, const config::DaemonHeadConfig& head,
                                const std::string& config_file);

class ReplayPlanner {
 public:
  ReplayPlanner(const ptz::HeadModel& head, const planner::PlannerConfig& config);

  // Aims at one proposal of `frame` and, when unique, captures it with the ideal head (marks
  // the camera frustum up to the depth in `image`, the frame's range image).
  planner::PlanResult visit(const perception::Proposal& proposal,
                            const perception::FrameResult& frame,
                            const perception::RangeImage& image,
                            const perception::ProjectionOptions& projection);

  const planner::WaypointPlanner& planner() const { return *planner_; }

 private:
  std::unique_ptr<planner::WaypointPlanner> planner_;  // large map: on the heap
};

}  // namespace sightline::tools
