#include "sightline/daemon/config_reload.hpp"

#include <spdlog/spdlog.h>

#include <exception>

#include "sightline/config/perception_fields.hpp"
#include "sightline/config/sightline_config.hpp"
#include "sightline/perception/tunables.hpp"

namespace sightline::daemon {

bool reload_config(const std::string& path, ReloadTargets t) {
  config::SightlineConfig fresh;
  try {
    fresh = config::load_config(path);
  } catch (const std::exception& e) {
    spdlog::error("SIGHUP: configuration rejected, keeping the running one: {}", e.what());
    return false;
  }
  const perception::PerceptionOptions merged =
      perception::with_tunables(t.running_perception, fresh.perception);
  const auto changes = config::perception_changes(t.running_perception, fresh.perception, merged);
  const std::string applied = config::describe_changes(changes, true);
  const std::string kept = config::describe_changes(changes, false);
  t.tunables.next.store(merged);  // the loop picks it up before its next frame
  t.running_perception = merged;
  t.metrics_interval_s.store(fresh.daemon.metrics.interval_s);
  spdlog::info("SIGHUP: {} accepted; perception tunables applied at the next frame: {}", path,
               applied.empty() ? "none changed" : applied);
  if (!kept.empty()) {
    spdlog::warn("SIGHUP: needs a restart (running values kept): {}", kept);
  }
  spdlog::info(
      "SIGHUP: metrics.interval_s = {} s; sensor, threads, outputs, odometry_udp, head and "
      "planner take effect at the next restart",
      fresh.daemon.metrics.interval_s);
  return true;
}

}  // namespace sightline::daemon
