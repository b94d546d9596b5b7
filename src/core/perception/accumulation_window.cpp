#include "sightline/perception/accumulation_window.hpp"

#include <algorithm>

namespace sightline::perception {

const char* to_string(Admission admission) {
  switch (admission) {
    case Admission::kAdmitted:
      return "admitted";
    case Admission::kNotMoved:
      return "not moved enough";
    case Admission::kNoPose:
      return "no odometry for the scan";
    case Admission::kEmptyScan:
      return "empty scan";
  }
  return "unknown";
}

AccumulationWindow::AccumulationWindow(const AccumulationOptions& options)
    : options_(options),
      points_(static_cast<std::size_t>(std::max<std::uint32_t>(options.window_scans, 1)) *
              options.max_points_per_scan),
      slots_(std::max<std::uint32_t>(options.window_scans, 1)) {
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    slots_[i].first = static_cast<std::uint32_t>(i * options.max_points_per_scan);
  }
}

std::size_t AccumulationWindow::points() const {
  std::size_t n = 0;
  for (std::uint32_t i = 0; i < filled_; ++i) n += slots_[i].count;
  return n;
}

namespace {

CloudPoint to_world(const LidarPoint& p, const Eigen::Matrix3f& rotation,
                    const Eigen::Vector3d& translation) {
  const Eigen::Vector3f local(p.x, p.y, p.z);
  const Eigen::Vector3d world = (rotation * local).cast<double>() + translation;
  return CloudPoint{static_cast<float>(world.x()), static_cast<float>(world.y()),
                    static_cast<float>(world.z()), static_cast<float>(p.intensity)};
}

}  // namespace

std::uint32_t AccumulationWindow::deskew_into(const Scan& scan, std::size_t n,
                                              const PoseBuffer& poses, CloudPoint* out) {
  // Each point at its own firing time: from the scan's pose grid, or for a point the grid
  // cannot place, from the pose buffer itself (a point it has no pose for is dropped).
  // The points come in time order, so one segment serves a run of them.
  deskew_grid_.sample(poses, scan.start_time_s, scan.end_time_s);
  DeskewSegment segment;
  const LidarPoint* points = scan.points.data();
  std::uint32_t count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const LidarPoint& p = points[i];
    CloudPoint& q = out[count];
    q.intensity = static_cast<float>(p.intensity);
    if (segment.holds(p.time_s) || deskew_grid_.segment_at(p.time_s, segment)) {
      segment.to_world(p.time_s, p.x, p.y, p.z, q);
      ++count;
      continue;
    }
    TimedPose pose;
    if (poses.query(p.time_s, pose) != PoseQueryStatus::kOk) {
      ++counters_.points_without_pose;
      continue;
    }
    q = to_world(p, pose.rotation.toRotationMatrix().cast<float>(), pose.position);
    ++count;
  }
  return count;
}

Admission AccumulationWindow::offer(const Scan& scan, const PoseBuffer& poses,
                                    TimedPose& scan_pose) {
  ++counters_.scans_offered;
  if (scan.points.empty()) return Admission::kEmptyScan;
  if (poses.query(scan.end_time_s, scan_pose) != PoseQueryStatus::kOk) {
    ++counters_.scans_without_pose;
    return Admission::kNoPose;
  }
  if (have_admitted_) {
    const bool moved =
        translation_between_m(last_admitted_, scan_pose) >= options_.min_translation_m;
    const bool turned =
        rotation_between_deg(last_admitted_, scan_pose) >= options_.min_rotation_deg;
    if (!moved && !turned) {
      ++counters_.scans_not_moved;
      return Admission::kNotMoved;
    }
  }

  Slot& slot = slots_[next_slot_];
  CloudPoint* out = points_.data() + slot.first;
  std::uint32_t count = 0;
  const std::size_t n = std::min<std::size_t>(scan.points.size(), options_.max_points_per_scan);
  counters_.points_over_capacity += scan.points.size() - n;

  if (options_.deskew) {
    count = deskew_into(scan, n, poses, out);
  } else {
    // Every point takes the scan's end pose.
    const Eigen::Matrix3f rotation = scan_pose.rotation.toRotationMatrix().cast<float>();
    for (std::size_t i = 0; i < n; ++i) {
      const LidarPoint& p = scan.points[i];
      out[count++] = to_world(p, rotation, scan_pose.position);
    }
  }
  slot.count = count;
  next_slot_ = (next_slot_ + 1) % static_cast<std::uint32_t>(slots_.size());
  filled_ = std::min<std::uint32_t>(filled_ + 1, static_cast<std::uint32_t>(slots_.size()));
  have_admitted_ = true;
  last_admitted_ = scan_pose;
  ++counters_.scans_admitted;
  return Admission::kAdmitted;
}

namespace {

// v = high + low, both floats. Out of line on purpose: inlined into the constructor's loop,
// GCC 12's SLP vectoriser folded the double -> float -> double round trip of x and y away and
// made low 0 (WorldToLidar.StaysPreciseKilometresFromTheWorldOrigin caught it).
[[gnu::noinline]] void split_into_floats(double v, float& high, float& low) {
  high = static_cast<float>(v);
  low = static_cast<float>(v - static_cast<double>(high));
}

}  // namespace

WorldToLidar::WorldToLidar(const TimedPose& frame_pose) {
  const Eigen::Matrix3f r = frame_pose.rotation.toRotationMatrix().transpose().cast<float>();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) rt[3 * i + j] = r(i, j);
    split_into_floats(frame_pose.position[i], origin_high[i], origin_low[i]);
  }
}

void AccumulationWindow::transform_into(const TimedPose& frame_pose, Cloud& out) const {
  const WorldToLidar transform(frame_pose);
  std::size_t k = 0;
  for (std::uint32_t s = 0; s < filled_; ++s) {
    const Slot& slot = slots_[s];
    const CloudPoint* in = points_.data() + slot.first;
    for (std::uint32_t i = 0; i < slot.count && k < out.capacity(); ++i) {
      CloudPoint& p = out.points[k++];
      transform.apply(in[i], p.x, p.y, p.z);
      p.intensity = in[i].intensity;
    }
  }
  out.size = k;
}

}  // namespace sightline::perception
