#include "sightline/config/config_reader.hpp"

#include <gtest/gtest.h>

#include "sightline/config/sightline_config.hpp"
#include "support/config_error.hpp"

namespace sightline::config {
namespace {

using testing::error_of;

TEST(ConfigReader, ShippedDefaultConfigLoads) {
  const SightlineConfig c =
      load_config(std::string(SIGHTLINE_SOURCE_DIR) + "/config/sightline.yaml");
  EXPECT_EQ(c.sensor.stream.calibration.model, SensorModel::kVlp16);
  EXPECT_EQ(c.sensor.data_port, 2368);
  EXPECT_DOUBLE_EQ(c.sensor.stream.range.max_range_m, 100.0);
}

TEST(ConfigReader, OutOfRangeValueNamesKeyLineAndAllowedRange) {
  const std::string e = error_of("sensor:\n  model: vlp16\n  max_range_m: 900\n");
  EXPECT_NE(e.find("test.yaml:3: sensor.max_range_m"), std::string::npos) << e;
  EXPECT_NE(e.find("allowed: 1 to 250"), std::string::npos) << e;
}

TEST(ConfigReader, UnknownKeysAreErrorsWithTheirLine) {
  const std::string e = error_of("sensor:\n  modle: vlp16\n");
  EXPECT_NE(e.find("test.yaml:2: sensor.modle: unknown key"), std::string::npos) << e;
  const std::string top = error_of("sensr:\n  model: vlp16\n");
  EXPECT_NE(top.find("test.yaml:1: sensr: unknown key"), std::string::npos) << top;
}

TEST(ConfigReader, BadChoiceListsTheAllowedValues) {
  const std::string e = error_of("sensor:\n  model: hdl64\n");
  EXPECT_NE(e.find("test.yaml:2: sensor.model: 'hdl64' is not allowed; allowed: vlp16, "
                   "puck-hires, hdl32e"),
            std::string::npos)
      << e;
}

TEST(ConfigReader, CalibrationOverrideNeedsOneValuePerLaser) {
  const std::string e = error_of("sensor:\n  calibration:\n    elevation_deg: [1, 2, 3]\n");
  EXPECT_NE(e.find("test.yaml:3: sensor.calibration.elevation_deg: must hold exactly 16"),
            std::string::npos)
      << e;
  const SightlineConfig ok = parse_config(
      Section::load_string("sensor:\n  model: vlp16\n  calibration:\n    vertical_offset_mm: "
                           "[0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,5]\n",
                           "ok.yaml"));
  EXPECT_DOUBLE_EQ(ok.sensor.stream.calibration.lasers[15].vertical_offset_m, 0.005);
}

TEST(ConfigReader, WrongTypesAndBrokenYamlAreReported) {
  EXPECT_NE(error_of("sensor:\n  data_port: lots\n")
                .find("test.yaml:2: sensor.data_port: must be "
                      "an integer"),
            std::string::npos);
  EXPECT_NE(error_of("sensor: [1, 2\n").find("not valid YAML"), std::string::npos);
  EXPECT_NE(error_of("sensor: 5\n").find("sensor: must be a mapping"), std::string::npos);
  EXPECT_NE(error_of("sensor:\n  min_range_m: 5\n  max_range_m: 4\n").find("must be greater"),
            std::string::npos);
}

}  // namespace
}  // namespace sightline::config
