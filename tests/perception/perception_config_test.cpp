// The perception: section: defaults are the paper's Table 1, the shipped sightline.yaml parses,
// and bad values or unknown keys are errors naming the file, line and key.
#include <gtest/gtest.h>

#include <string>

#include "sightline/config/sightline_config.hpp"

namespace sightline::config {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_config(Section::load_string(text, "test.yaml"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(PerceptionConfig, TheShippedFileHoldsTheTableOneDefaults) {
  const SightlineConfig c =
      load_config(std::string(SIGHTLINE_SOURCE_DIR) + "/config/sightline.yaml");
  const perception::PerceptionOptions& p = c.perception;
  EXPECT_EQ(p.accumulation.window_scans, 10U);
  EXPECT_DOUBLE_EQ(p.accumulation.min_translation_m, 0.15);
  EXPECT_DOUBLE_EQ(p.accumulation.min_rotation_deg, 30.0);
  EXPECT_DOUBLE_EQ(p.accumulation.frame_rate_hz, 2.0);
  EXPECT_EQ(p.projection.rows, 180);
  EXPECT_EQ(p.projection.cols, 1200);
  EXPECT_DOUBLE_EQ(p.label.beta_min_deg, 14.0);
  EXPECT_DOUBLE_EQ(p.label.intensity_min, 25.0);
  EXPECT_DOUBLE_EQ(p.label.intensity_jump, 60.0);
  EXPECT_EQ(p.label.mode, perception::SegmentationMode::kFull);
  EXPECT_DOUBLE_EQ(p.filter.volume_min_m3, 0.01);
  EXPECT_DOUBLE_EQ(p.filter.volume_max_m3, 0.8);
  EXPECT_EQ(p.filter.points_min, 50U);
  EXPECT_EQ(p.filter.points_max, 5000U);
  EXPECT_DOUBLE_EQ(p.filter.normal_std_min, 0.01);
  EXPECT_DOUBLE_EQ(p.proposals.unique_radius_m, 0.5);
}

TEST(PerceptionConfig, ParsesOverrides) {
  const SightlineConfig c =
      parse_config(Section::load_string("perception:\n  labeling:\n    segmentation: depth\n  "
                                        "filters:\n    volume_box: axis_aligned\n",
                                        "test.yaml"));
  EXPECT_EQ(c.perception.label.mode, perception::SegmentationMode::kDepth);
  EXPECT_EQ(c.perception.filter.volume_box, perception::VolumeBox::kAxisAligned);
}

TEST(PerceptionConfig, ErrorsNameFileLineAndKey) {
  const std::string unknown = error_of("perception:\n  labeling:\n    beta_min: 14\n");
  EXPECT_NE(unknown.find("test.yaml:3"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("perception.labeling.beta_min"), std::string::npos) << unknown;
  const std::string range = error_of("perception:\n  projection:\n    rows: 1\n");
  EXPECT_NE(range.find("test.yaml:3"), std::string::npos) << range;
  EXPECT_NE(range.find("perception.projection.rows"), std::string::npos) << range;
  const std::string even = error_of("perception:\n  images:\n    smooth_kernel_size: 4\n");
  EXPECT_NE(even.find("smooth_kernel_size"), std::string::npos) << even;
  const std::string mode = error_of("perception:\n  labeling:\n    segmentation: fancy\n");
  EXPECT_NE(mode.find("depth+intensity"), std::string::npos) << mode;
}

}  // namespace
}  // namespace sightline::config
