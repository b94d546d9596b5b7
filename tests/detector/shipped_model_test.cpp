// The artifact model Sightline ships (config/detector/sightline_artifacts.onnx), built from the
// shipped configuration's `detector:` section as the daemon builds it, on views of missions it
// was not trained on: the held-out missions' views (seeds 201-215, `sightline dataset --seed 2`,
// docs/detector.md), re-rendered here. A detection counts when its box overlaps a label of its
// class by IoU >= 0.5. The model must find most artifacts: recall at least 0.7 (the held-out
// report states 0.74 over all 450 views; 0.81 on these 30) with precision at least 0.6 (0.64
// and 0.76): floors a little under what it does, far above what an untrained or mis-wired model
// does (about 0). Frames that hold nothing must give nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sightline/config/head_config.hpp"
#include "sightline/config/sightline_config.hpp"
#include "sightline/detection/nms.hpp"
#include "sightline/detector/make_detector.hpp"
#include "sightline/sim/dataset_views.hpp"
#include "test_images.hpp"

namespace sightline::detector {
namespace {

std::string source(const std::string& relative) {
  return std::string(SIGHTLINE_SOURCE_DIR) + "/" + relative;
}

// As train.py --min-visible-pixels for the shipped model: smaller artifacts are don't care.
constexpr int kMinVisiblePixels = 100;
// Each held-out mission's first views (the held-out set renders 10 of each): the same views in
// every build, sanitized ones included, so that the floors below hold on the same sample (three
// views a mission held only 8 artifacts, too few for a recall floor).
constexpr int kViewsPerMission = 10;
constexpr std::uint64_t kHeldOutViewsSeed = 2;

struct Tally {
  int true_positives = 0;
  int false_positives = 0;
  int missed = 0;
  double precision() const {
    const int found = true_positives + false_positives;
    return found ? static_cast<double>(true_positives) / found : 1.0;
  }
  double recall() const {
    const int all = true_positives + missed;
    return all ? static_cast<double>(true_positives) / all : 1.0;
  }
};

class ShippedModel : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const config::SightlineConfig shipped = config::load_config(source("config/sightline.yaml"));
    options_ = new DetectorOptions(shipped.detector);
    detector_ = make_detector(*options_).release();
  }
  static void TearDownTestSuite() {
    delete detector_;
    delete options_;
  }

  static sim::PtzCameraSpec ptz_camera() {
    const config::HeadConfig head =
        config::load_head_config(source("config/heads/sony_evi_d70.yaml"));
    const auto& c = head.camera;  // as `sightline dataset` takes it
    return {.model = head.model,
            .width = c.width,
            .height = c.height,
            .light = {.intensity_cd = c.led_intensity_cd, .half_power_deg = c.led_half_power_deg}};
  }

  // Greedy matching by confidence, as the training report's (scripts/detector/metrics.py): a
  // detection takes the best unmatched target of its class at IoU >= 0.5; one on a don't-care
  // artifact counts for nothing, any other is a false positive.
  static void score(const std::vector<detection::Detection>& detections,
                    const std::vector<sim::ObjectLabel>& labels, const sim::Scene& scene,
                    std::map<std::string, Tally>& tally) {
    std::vector<detection::Detection> sorted = detections;
    std::sort(sorted.begin(), sorted.end(),
              [](const auto& a, const auto& b) { return a.confidence > b.confidence; });
    std::vector<bool> used(labels.size(), false);
    const auto& names = detector_->class_names();
    for (const detection::Detection& d : sorted) {
      const std::string& cls = names[static_cast<std::size_t>(d.class_id)];
      int best = -1;
      float best_iou = 0.5F;
      bool dont_care = false;
      for (std::size_t i = 0; i < labels.size(); ++i) {
        const sim::ObjectLabel& l = labels[i];
        if (scene.objects[static_cast<std::size_t>(l.object)].cls != cls) continue;
        const detection::Box box{static_cast<float>(l.x0), static_cast<float>(l.y0),
                                 static_cast<float>(l.x1), static_cast<float>(l.y1)};
        const float overlap = detection::iou(d.box, box);
        if (l.visible_pixels < kMinVisiblePixels) {
          dont_care = dont_care || overlap >= 0.5F;
        } else if (!used[i] && overlap >= best_iou) {
          best = static_cast<int>(i);
          best_iou = overlap;
        }
      }
      if (best >= 0) {
        used[static_cast<std::size_t>(best)] = true;
        ++tally[cls].true_positives;
      } else if (!dont_care) {
        ++tally[cls].false_positives;
      }
    }
    for (std::size_t i = 0; i < labels.size(); ++i) {
      const sim::ObjectTruth& o = scene.objects[static_cast<std::size_t>(labels[i].object)];
      if (used[i] || labels[i].visible_pixels < kMinVisiblePixels) continue;
      if (std::find(names.begin(), names.end(), o.cls) != names.end()) ++tally[o.cls].missed;
    }
  }

  static DetectorOptions* options_;
  static detection::Detector* detector_;
};

DetectorOptions* ShippedModel::options_ = nullptr;
detection::Detector* ShippedModel::detector_ = nullptr;

TEST_F(ShippedModel, TheShippedConfigurationBuildsIt) {
  ASSERT_NE(detector_, nullptr);
  EXPECT_EQ(options_->kind, DetectorKind::onnx);
  EXPECT_EQ(options_->model_path, source("config/detector/sightline_artifacts.onnx"));
  const auto names = detector_->class_names();
  EXPECT_EQ(std::vector<std::string>(names.begin(), names.end()),
            (std::vector<std::string>{"backpack", "survivor", "drill", "fire_extinguisher",
                                      "helmet", "rope", "vent"}));
  EXPECT_NE(detector_->description().find("yolov8"), std::string::npos) << detector_->description();
}

TEST_F(ShippedModel, FindsArtifactsInHeldOutMissions) {
  const sim::PtzCameraSpec ptz = ptz_camera();
  std::map<std::string, Tally> tally;
  std::vector<detection::Detection> detections;
  std::vector<sim::ObjectLabel> labels;
  image::BgrImage image;
  const std::pair<sim::SceneKind, std::uint64_t> missions[] = {
      {sim::SceneKind::kMine, 201}, {sim::SceneKind::kUrban, 202}, {sim::SceneKind::kCave, 203}};
  for (const auto& [kind, seed] : missions) {
    const sim::DatasetMission mission(kind, seed);
    const sim::DatasetViewSampler sampler(mission.scene, mission.caster, mission.walk, ptz);
    sim::CameraRenderer renderer(mission.scene, mission.caster);
    const std::uint64_t views_seed = sim::dataset_views_seed(kHeldOutViewsSeed, kind, seed);
    for (int k = 0; k < kViewsPerMission; ++k) {
      const sim::DatasetView view = sampler.view(views_seed, static_cast<std::uint64_t>(k));
      renderer.render(view.request(), image, &labels);
      detector_->detect(image, detections);
      score(detections, labels, mission.scene, tally);
    }
  }
  Tally all;
  for (const auto& [cls, t] : tally) {
    all.true_positives += t.true_positives;
    all.false_positives += t.false_positives;
    all.missed += t.missed;
    std::printf("%-18s tp %2d fp %2d missed %2d\n", cls.c_str(), t.true_positives,
                t.false_positives, t.missed);
  }
  // Enough artifacts in view that the figures mean something.
  EXPECT_GE(all.true_positives + all.missed, kViewsPerMission);
  EXPECT_GE(all.precision(), 0.6) << all.true_positives << " tp, " << all.false_positives << " fp";
  EXPECT_GE(all.recall(), 0.7) << all.true_positives << " tp, " << all.missed << " missed";
}

TEST_F(ShippedModel, FramesThatHoldNothingGiveNothing) {
  std::vector<detection::Detection> detections;
  image::BgrImage black;
  black.reshape(640, 480);
  std::fill(black.bgr.begin(), black.bgr.end(), std::uint8_t{0});
  image::BgrImage grey = black;
  std::fill(grey.bgr.begin(), grey.bgr.end(), std::uint8_t{114});
  for (const image::BgrImage* frame : {&black, &grey}) {
    detector_->detect(*frame, detections);
    EXPECT_TRUE(detections.empty()) << detections.size() << " detections";
  }
  for (unsigned seed = 1; seed <= 3; ++seed) {
    detector_->detect(test::dark_frame(640, 480, seed), detections);
    EXPECT_TRUE(detections.empty()) << "dark noise " << seed << ": " << detections.size();
  }
}

}  // namespace
}  // namespace sightline::detector
