// The vehicle section as every process that models the motorcycle reads it: the shipped one holds
// the sport-tourer, a bad value is an error naming file and key.
#include "aras/vehicle/options.hpp"

#include <gtest/gtest.h>

#include <string>

namespace aras::vehicle {
namespace {

constexpr const char* kSportTourer =
    "vehicle: {m: 270.0, h: 0.64, rho_x: 0.36, R: 0.30, r: 0.07, I_W: 1.4, g: 9.81}\n";

std::string error_loading(const std::string& text) {
  try {
    const auto config = runtime::ConfigNode::from_string(text, "vehicle.yaml");
    load_vehicle(config.child("vehicle"));
    config.finish();
  } catch (const runtime::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(VehicleOptions, ShippedSectionLoadsTheSportTourer) {
  const auto file = runtime::ConfigNode::load_file(ARAS_CW_CONFIG_DIR "/cw.yaml");
  const VehicleParameters p = load_vehicle(file.child("vehicle"));
  const VehicleParameters defaults;
  EXPECT_DOUBLE_EQ(p.m, defaults.m);
  EXPECT_DOUBLE_EQ(p.h, defaults.h);
  EXPECT_DOUBLE_EQ(p.rho_x, defaults.rho_x);
  EXPECT_DOUBLE_EQ(p.R, defaults.R);
  EXPECT_DOUBLE_EQ(p.r, defaults.r);
  EXPECT_DOUBLE_EQ(p.I_W, defaults.I_W);
  EXPECT_DOUBLE_EQ(p.g, defaults.g);
  EXPECT_EQ(error_loading(kSportTourer), "");
}

TEST(VehicleOptions, ErrorsNameFileAndKey) {
  const std::string text = kSportTourer;
  const auto replace = [&](const std::string& from, const std::string& to) {
    std::string changed = text;
    changed.replace(changed.find(from), from.size(), to);
    return changed;
  };
  EXPECT_EQ(error_loading(replace("m: 270.0", "m: 20.0")),
            "vehicle.yaml: vehicle.m: 20.0 is out of range [50, 2000]");
  EXPECT_EQ(error_loading(replace(", g: 9.81", "")), "vehicle.yaml: vehicle.g: missing value");
  EXPECT_EQ(error_loading(replace("g: 9.81", "g: 9.81, mass: 270")),
            "vehicle.yaml: vehicle.mass: unknown key");
}

}  // namespace
}  // namespace aras::vehicle
