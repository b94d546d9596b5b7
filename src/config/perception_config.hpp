#pragma once
// The `perception:` section of sightline.yaml (defaults: the paper's Table 1).

#include "sightline/config/config_reader.hpp"
#include "sightline/perception/perception_options.hpp"

namespace sightline::config {

// Throws ConfigError "file:line: perception.key: problem; allowed: ..." for any invalid or
// unknown key.
perception::PerceptionOptions parse_perception_config(Section s);

// "depth" | "depth+intensity" | "full"; nullopt for anything else.
std::optional<perception::SegmentationMode> parse_segmentation_mode(const std::string& text);

}  // namespace sightline::config
