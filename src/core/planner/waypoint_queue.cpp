#include "sightline/planner/waypoint_queue.hpp"

#include <algorithm>

namespace sightline::planner {

WaypointQueue::WaypointQueue(const WaypointQueueConfig& config) : config_(config) {
  config_.capacity = std::max<std::size_t>(config_.capacity, 1);
  items_.reserve(config_.capacity);
}

bool WaypointQueue::covers(const Waypoint& view, const Waypoint& object) const {
  const double off =
      ptz::angle_between_deg(ptz::ptz_axis(view.pose.pan_deg, view.pose.tilt_deg),
                             ptz::ptz_axis(object.pose.pan_deg, object.pose.tilt_deg));
  // The object's whole angular disc must fit inside the narrower half-angle of the view.
  const double half = std::min(view.hfov_deg, view.vfov_deg) / 2.0;
  return off + object.angular_radius_deg + config_.merge_margin_deg <= half;
}

PushResult WaypointQueue::push(const Waypoint& w, std::uint32_t* merged_into) {
  for (Waypoint& q : items_) {
    if (covers(q, w)) {
      ++q.merged;
      if (merged_into != nullptr) *merged_into = q.id;
      ++counters_.merged;
      return PushResult::kMerged;
    }
    if (covers(w, q)) {  // the new, wider view takes the queued object in
      const std::uint32_t id = q.id;
      const std::uint16_t merged = q.merged;
      const double created = std::min(q.created_s, w.created_s);
      q = w;
      q.id = id;
      q.merged = static_cast<std::uint16_t>(merged + 1);
      q.created_s = created;
      if (merged_into != nullptr) *merged_into = id;
      ++counters_.merged;
      return PushResult::kMerged;
    }
  }
  if (items_.size() >= config_.capacity) {
    ++counters_.full;
    return PushResult::kFull;
  }
  items_.push_back(w);
  ++counters_.queued;
  return PushResult::kQueued;
}

std::size_t WaypointQueue::drop_stale(double now_s) {
  const auto before = items_.size();
  std::erase_if(items_,
                [&](const Waypoint& w) { return now_s - w.created_s > config_.stale_after_s; });
  const std::size_t dropped = before - items_.size();
  counters_.stale += dropped;
  return dropped;
}

bool WaypointQueue::pop(double now_s, Waypoint& out) {
  drop_stale(now_s);
  if (items_.empty()) return false;
  const auto better = [&](const Waypoint& a, const Waypoint& b) {
    if (config_.order == QueueOrder::kOldestFirst) return a.created_s < b.created_s;
    return a.range_m < b.range_m;
  };
  const auto best = std::min_element(items_.begin(), items_.end(), better);
  out = *best;
  items_.erase(best);
  ++counters_.popped;
  return true;
}

}  // namespace sightline::planner
