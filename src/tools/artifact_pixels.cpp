#include "artifact_pixels.hpp"

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "sightline/perception/labels.hpp"

namespace sightline::tools {
namespace {

using namespace sightline::perception;

// A pixel is on the artifact when its point lies within kMarginM of the oriented box, but more
// than kAboveBaseM above the box's base: the floor it stands on is not the artifact. (The box
// turns about z only, so its base is level.)
constexpr double kMarginM = 0.03;
constexpr double kAboveBaseM = 0.025;

bool on_artifact(const eval::TruthObject& o, const Eigen::Vector3d& p) {
  // Nearly every pixel is far from every artifact: the sphere around the box turns those away
  // before the box test's trigonometry (which made `--truth` replays 2.5x slower).
  const double reach = o.obb_size.norm() / 2.0 + kMarginM;
  if ((p - o.obb_center).squaredNorm() > reach * reach) return false;
  return p.z() > o.obb_center.z() - o.obb_size.z() / 2.0 + kAboveBaseM &&
         o.distance_to_box(p) <= kMarginM;
}

struct Tally {
  int pixels = 0, filled = 0, ground = 0, background = 0, speckle = 0, overflow = 0, clustered = 0;
  std::map<std::int32_t, int> per_cluster;
};

}  // namespace

ArtifactPixelLog::ArtifactPixelLog(const std::string& truth_path, const std::string& out_path,
                                   double max_range_m)
    : out_(out_path), max_range_m_(max_range_m) {
  if (!out_) throw std::runtime_error(out_path + ": cannot write");
  for (const eval::TruthObject& o : eval::read_truth(truth_path).objects) {
    if (o.category == "artifact") artifacts_.push_back(o);
  }
}

void ArtifactPixelLog::write(const FramePipeline& pipeline, const FrameResult& frame) {
  const RangeImage& image = pipeline.image();
  const std::vector<std::int32_t>& labels = pipeline.labels();
  const Eigen::Isometry3d world_from_lidar = frame.pose.isometry();
  std::vector<const eval::TruthObject*> near;
  for (const eval::TruthObject& o : artifacts_) {
    if ((o.obb_center - world_from_lidar.translation()).norm() <= max_range_m_) near.push_back(&o);
  }
  std::vector<Tally> tallies(near.size());
  for (int px = 0; px < static_cast<int>(image.pixels()); ++px) {
    if (!image.valid(px)) continue;
    const Eigen::Vector3d p = world_from_lidar * image.xyz[px].cast<double>();
    for (std::size_t a = 0; a < near.size(); ++a) {
      if (!on_artifact(*near[a], p)) continue;
      Tally& t = tallies[a];
      ++t.pixels;
      t.filled += image.filled[px] != 0;
      const std::int32_t l = labels[px];
      if (l == label::kGround) ++t.ground;
      if (l == label::kBackground) ++t.background;
      if (l == label::kSpeckle) ++t.speckle;
      if (l == label::kOverflow) ++t.overflow;
      if (l > 0) ++t.clustered, ++t.per_cluster[l];
    }
  }
  nlohmann::json artifacts = nlohmann::json::object();
  for (std::size_t a = 0; a < near.size(); ++a) {
    const Tally& t = tallies[a];
    int largest = 0;
    for (const auto& [id, n] : t.per_cluster) largest = std::max(largest, n);
    artifacts[near[a]->id] = {
        {"class", near[a]->cls},
        {"range_m", (near[a]->obb_center - world_from_lidar.translation()).norm()},
        {"pixels", t.pixels},
        {"filled", t.filled},
        {"ground", t.ground},
        {"background", t.background},
        {"speckle", t.speckle},
        {"overflow", t.overflow},
        {"clustered", t.clustered},
        {"largest_cluster", largest}};
  }
  out_ << nlohmann::json{{"t", frame.time_s}, {"frame", frame.frame}, {"artifacts", artifacts}}
              .dump()
       << '\n';
}

}  // namespace sightline::tools
