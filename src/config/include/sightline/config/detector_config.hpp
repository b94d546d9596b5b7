#pragma once
// The `detector:` section of sightline.yaml: detector::DetectorOptions field by field (keys:
// src/config/detector_config.cpp). The built-in defaults are what config/sightline.yaml ships:
// the ONNX artifact model trained on simulated missions (docs/detector.md), beside the file.

#include "sightline/detector/detector_options.hpp"

namespace sightline::config {

// config/detector/sightline_artifacts.onnx, relative to the configuration file.
inline constexpr const char* kShippedDetectorModel = "detector/sightline_artifacts.onnx";

// DetectorOptions' own defaults with kind onnx, the shipped model, its 256 x 192 input and its
// confidence threshold.
detector::DetectorOptions default_detector_options();

}  // namespace sightline::config
