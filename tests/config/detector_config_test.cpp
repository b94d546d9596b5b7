// The `detector:` section: the defaults are the shipped model, the model path follows the
// config file's folder, every DetectorOptions field is read, and bad values are refused with
// the file, line and key.
#include "sightline/config/detector_config.hpp"

#include <gtest/gtest.h>

#include "sightline/config/sightline_config.hpp"
#include "support/config_error.hpp"

namespace sightline::config {
namespace {

using detector::DetectorKind;
using testing::error_of;

const std::vector<std::string> kArtifacts = {"backpack", "survivor", "drill", "fire_extinguisher",
                                             "helmet",   "rope",     "vent"};

TEST(DetectorConfig, ShippedConfigUsesTheShippedModelBesideIt) {
  const std::string dir = std::string(SIGHTLINE_SOURCE_DIR) + "/config";
  const SightlineConfig c = load_config(dir + "/sightline.yaml");
  EXPECT_EQ(c.detector.kind, DetectorKind::onnx);
  EXPECT_EQ(c.detector.model_path, dir + "/detector/sightline_artifacts.onnx");
  EXPECT_EQ(c.detector.input_width, 256);
  EXPECT_EQ(c.detector.input_height, 192);
  EXPECT_EQ(c.detector.class_names, kArtifacts);
  EXPECT_TRUE(c.detector.validate().empty());
}

TEST(DetectorConfig, AbsentSectionGivesTheShippedModelRelativeToTheFile) {
  const SightlineConfig c =
      parse_config(Section::load_string("sensor:\n  model: vlp16\n", "/etc/sightline/x.yaml"));
  EXPECT_EQ(c.detector.kind, DetectorKind::onnx);
  EXPECT_EQ(c.detector.model_path, "/etc/sightline/detector/sightline_artifacts.onnx");
  EXPECT_EQ(c.detector.input_width, 256);
  EXPECT_EQ(c.detector.input_height, 192);
  EXPECT_EQ(c.detector.class_names, kArtifacts);
  EXPECT_FLOAT_EQ(c.detector.confidence_threshold, 0.35F);
}

TEST(DetectorConfig, EveryFieldIsRead) {
  const SightlineConfig c = parse_config(Section::load_string(
      "detector:\n  kind: hog\n  model_path: /models/m.onnx\n  input_width: 320\n"
      "  input_height: 160\n  class_names: [person, dog]\n  confidence_threshold: 0.5\n"
      "  nms_iou: 0.3\n  layout: yolov5\n  max_detections: 7\n  threads: 2\n"
      "  hog:\n    class_name: person\n    hit_threshold: 0.4\n    scale: 1.1\n"
      "    win_stride: 16\n    group_threshold: 3\n",
      "/cfg/test.yaml"));
  const detector::DetectorOptions& d = c.detector;
  EXPECT_EQ(d.kind, DetectorKind::hog);
  EXPECT_EQ(d.model_path, "/models/m.onnx");  // absolute: as given
  EXPECT_EQ(d.input_width, 320);
  EXPECT_EQ(d.input_height, 160);
  EXPECT_EQ(d.class_names, (std::vector<std::string>{"person", "dog"}));
  EXPECT_FLOAT_EQ(d.confidence_threshold, 0.5F);
  EXPECT_FLOAT_EQ(d.nms_iou, 0.3F);
  EXPECT_EQ(d.layout, detection::OutputLayout::yolov5);
  EXPECT_EQ(d.max_detections, 7);
  EXPECT_EQ(d.threads, 2);
  EXPECT_EQ(d.hog.class_name, "person");
  EXPECT_DOUBLE_EQ(d.hog.hit_threshold, 0.4);
  EXPECT_DOUBLE_EQ(d.hog.scale, 1.1);
  EXPECT_EQ(d.hog.win_stride, 16);
  EXPECT_EQ(d.hog.group_threshold, 3);
}

TEST(DetectorConfig, RelativeModelPathFollowsTheConfigFile) {
  const SightlineConfig c = parse_config(
      Section::load_string("detector:\n  model_path: ../models/m.onnx\n", "/etc/s/sightline.yaml"));
  EXPECT_EQ(c.detector.model_path, "/etc/models/m.onnx");
}

void expect_error(const std::string& yaml, const std::string& where, const std::string& says) {
  const std::string e = error_of(yaml);
  EXPECT_NE(e.find(where), std::string::npos) << yaml << "\n -> " << e;
  EXPECT_NE(e.find(says), std::string::npos) << yaml << "\n -> " << e;
}

TEST(DetectorConfig, BadValuesNameFileLineAndKey) {
  expect_error("detector:\n  kind: yolo\n", "test.yaml:2: detector.kind", "onnx, hog, none");
  expect_error("detector:\n  layout: v7\n", "test.yaml:2: detector.layout", "yolov8");
  expect_error("detector:\n  class_names: backpack\n", "test.yaml:2: detector.class_names",
               "must be a list");
  expect_error("detector:\n  class_names: []\n", "test.yaml:2: detector.class_names", "must list");
  expect_error("detector:\n  class_names: [a, b, a]\n", "test.yaml:2: detector.class_names",
               "'a' twice");
  expect_error("detector:\n  class_names: [a, [b]]\n", "test.yaml:2: detector.class_names",
               "non-empty name");
  expect_error("detector:\n\n  confidence_threshold: 1.5\n",
               "test.yaml:3: detector.confidence_threshold", "allowed: 0 to 1");
  expect_error("detector:\n  confidence_threshold: 0\n",
               "test.yaml:2: detector.confidence_threshold", "must be in (0, 1], got 0");
  expect_error("detector:\n  nms_iou: 0\n", "test.yaml:2: detector.nms_iou", "(0, 1]");
  expect_error("detector:\n  input_width: 0\n", "test.yaml:2: detector.input_width", "1 to 4096");
  expect_error("detector:\n  max_detections: 0\n", "test.yaml:2: detector.max_detections",
               "1 to 100000");
  expect_error("detector:\n  threads: 0\n", "test.yaml:2: detector.threads", "1 to 64");
  expect_error("detector:\n  model_path: \"\"\n", "test.yaml:2: detector.model_path",
               "kind onnx needs an ONNX file");
  expect_error("detector:\n  kind: hog\n  hog:\n    win_stride: 12\n",
               "test.yaml:4: detector.hog.win_stride", "multiple of 8");
  expect_error("detector:\n  kind: hog\n  hog:\n    scale: 1.0\n",
               "test.yaml:4: detector.hog.scale", "greater than 1");
  expect_error("detector:\n  modelpath: m.onnx\n", "test.yaml:2: detector.modelpath",
               "unknown key");
}

// The checks follow the kind: an ONNX-only problem does not stop a HOG or no detector.
TEST(DetectorConfig, ChecksFollowTheKind) {
  EXPECT_EQ(error_of("detector:\n  kind: none\n  model_path: \"\"\n"), "");
  EXPECT_EQ(error_of("detector:\n  kind: hog\n  model_path: \"\"\n"), "");
  expect_error("detector:\n  kind: onnx\n  hog:\n    scale: 1.0\n  confidence_threshold: 0\n",
               "detector.confidence_threshold", "(0, 1]");
}

}  // namespace
}  // namespace sightline::config
