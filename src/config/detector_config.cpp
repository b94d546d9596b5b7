// The `detector:` section's keys (detector::DetectorOptions). Each key is checked for its type
// and range as it is read; the checks DetectorOptions::validate() makes (model path, class list,
// thresholds; only for the kind chosen) then run as rules, each problem reported at its key.
// Whether the model file exists and loads is checked when the detector is built.
#include "sightline/config/detector_config.hpp"

#include <set>

#include "keys.hpp"

namespace sightline::config {
namespace {

using detector::DetectorOptions;

std::vector<std::string> read_names(const Value& v) {
  if (!v.node.IsSequence()) v.fail("must be a list of class names, [backpack, survivor, ...]");
  std::vector<std::string> names;
  std::set<std::string> seen;
  for (const YAML::Node& item : v.node) {
    if (!item.IsScalar() || item.Scalar().empty()) {
      v.fail("each class name must be a non-empty name");
    }
    if (!seen.insert(item.Scalar()).second) v.fail("lists '" + item.Scalar() + "' twice");
    names.push_back(item.Scalar());
  }
  if (names.empty()) v.fail("must list the model's classes, in its output order");
  return names;
}

std::string show_names(const std::vector<std::string>& names) {
  std::string out = "[";
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + show_text(names[i]);
  return out + "]";
}

// The problems validate() finds whose text starts with `field` (its messages name the field
// first: "confidence_threshold must be in (0, 1], got 1.5").
std::string problems_of(const DetectorOptions& o, const std::string& field) {
  std::string out;
  for (const std::string& e : o.validate()) {
    if (e.compare(0, field.size(), field) != 0) continue;
    if (e.size() > field.size() && e[field.size()] != ' ') continue;
    out += (out.empty() ? "" : "; ") + e;
  }
  return out;
}

void declare_onnx_keys(Group<SightlineConfig, DetectorOptions>& g) {
  using D = DetectorOptions;
  g.text("model_path", &D::model_path,
         {.doc = "the ONNX model (kind onnx); checked when the detector is built"},
         "an ONNX file, relative to this file");
  g.rule("model_path", [](D& o, const RuleContext& doc) -> std::string {
    o.model_path = resolve_config_path(o.model_path, doc.file());
    return "";
  });
  g.integer("input_width", &D::input_width, 1, 4096,
            {.unit = "px", .doc = "the network input the image is letterboxed to (the model's)"});
  g.integer("input_height", &D::input_height, 1, 4096, {.unit = "px", .doc = "... and its height"});
  g.custom(
      "class_names", "list", "distinct names, in the model's output order",
      {.doc = "the model's classes; their count must be the model's"},
      [](const Value& v, D& o) { o.class_names = read_names(v); },
      [](const D& o) { return show_names(o.class_names); },
      [](D& to, const D& from) { to.class_names = from.class_names; });
  g.number("confidence_threshold", &D::confidence_threshold, 0.0, 1.0,
           {.doc = "detections below this confidence are dropped; above 0"});
  g.number("nms_iou", &D::nms_iou, 0.0, 1.0,
           {.doc = "a box overlapping a kept one of its class by more is suppressed; above 0"});
  g.choice("layout", &D::layout,
           std::vector<std::pair<std::string, detection::OutputLayout>>{
               {"auto", detection::OutputLayout::automatic},
               {"yolov5", detection::OutputLayout::yolov5},
               {"yolov8", detection::OutputLayout::yolov8}},
           {.doc = "the model's output layout (auto: from its shape)"});
  g.integer("max_detections", &D::max_detections, 1, 100000,
            {.doc = "detections kept per image, highest confidence first"});
}

void declare_hog_keys(Group<SightlineConfig, DetectorOptions>& g) {
  using H = detector::HogOptions;
  const auto hog = [](auto member) { return path(&DetectorOptions::hog, member); };
  g.text("hog.class_name", hog(&H::class_name), {.doc = "the one class the HOG detector reports"});
  g.number("hog.hit_threshold", hog(&H::hit_threshold), -10.0, 10.0,
           {.doc = "SVM margin a window needs (kind hog)"});
  g.number("hog.scale", hog(&H::scale), 1.0, 2.0, {.doc = "pyramid step, above 1"});
  g.integer("hog.win_stride", hog(&H::win_stride), 8, 256,
            {.unit = "px", .doc = "window step, a multiple of 8"});
  g.integer("hog.group_threshold", hog(&H::group_threshold), 0, 100,
            {.doc = "overlapping windows a detection needs"});
}

}  // namespace

detector::DetectorOptions default_detector_options() {
  DetectorOptions o;
  o.kind = detector::DetectorKind::onnx;
  o.model_path = kShippedDetectorModel;
  o.input_width = 256;  // the shipped model's input: 4:3 frames fill it
  o.input_height = 192;
  // The shipped model's operating point, chosen on missions the evaluation does not use
  // (docs/detector.md, "Held-out figures"): above 0.25 it drops mostly false reports.
  o.confidence_threshold = 0.35F;
  return o;
}

void declare_detector_keys(SightlineSchema& s) {
  auto g = s.group("detector", [](SightlineConfig& c) -> DetectorOptions& { return c.detector; });
  g.choice("kind", &DetectorOptions::kind,
           std::vector<std::pair<std::string, detector::DetectorKind>>{
               {"onnx", detector::DetectorKind::onnx},
               {"hog", detector::DetectorKind::hog},
               {"none", detector::DetectorKind::none}},
           {.doc = "onnx (a YOLO model), hog (OpenCV's people detector) or none"});
  declare_onnx_keys(g);
  g.integer("threads", &DetectorOptions::threads, 1, 64,
            {.doc = "OpenCV worker threads for the detector (process-wide)"});
  declare_hog_keys(g);
  for (const char* field :
       {"model_path", "input_width", "input_height", "class_names", "confidence_threshold",
        "nms_iou", "max_detections", "threads", "hog.class_name", "hog.scale", "hog.win_stride",
        "hog.group_threshold"}) {
    g.rule(field,
           [field](DetectorOptions& o, const RuleContext&) { return problems_of(o, field); });
  }
}

}  // namespace sightline::config
