// The road ahead's section of config/road/road.yaml, which the road node and aras-plan both read:
// the shipped one loads, a bad value is an error naming file and key.
#include "aras/road/options.hpp"

#include <gtest/gtest.h>

#include <string>

namespace aras::road {
namespace {

std::string error_loading(const std::string& text) {
  try {
    const auto config = runtime::ConfigNode::from_string(text, "road.yaml");
    load_road_ahead_options(config.child("ahead"));
    config.finish();
  } catch (const runtime::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(RoadAheadOptions, ShippedSectionLoads) {
  const auto file = runtime::ConfigNode::load_file(ARAS_ROAD_CONFIG_DIR "/road.yaml");
  const RoadAheadOptions o = load_road_ahead_options(file.child("ahead"));
  EXPECT_DOUBLE_EQ(o.length, 400.0);
  EXPECT_DOUBLE_EQ(o.step, 1.0);
  EXPECT_DOUBLE_EQ(o.curve_curvature, 0.002);
}

TEST(RoadAheadOptions, ErrorsNameFileAndKey) {
  EXPECT_EQ(error_loading("ahead: {length: 400, step: 1, curve_curvature: 0.002}"), "");
  EXPECT_EQ(error_loading("ahead: {length: 400, step: 1, curve_curvature: 0}"),
            "road.yaml: ahead.curve_curvature: 0 is out of range [1e-05, 1]");
  EXPECT_EQ(error_loading("ahead: {length: 400, step: 1}"),
            "road.yaml: ahead.curve_curvature: missing value");
}

}  // namespace
}  // namespace aras::road
