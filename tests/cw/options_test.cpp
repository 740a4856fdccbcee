#include "aras/cw/options.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "shipped_options.hpp"

namespace aras::cw {
namespace {

std::string error_loading(const std::string& text) {
  try {
    const auto config = runtime::ConfigNode::from_string(text, "cw.yaml");
    load_cw_options(config, ARAS_CW_CONFIG_DIR "/profiles");
    config.skip("node");  // the node runtime's section
    config.finish();
  } catch (const runtime::ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string shipped_text() {
  std::ifstream in(ARAS_CW_CONFIG_DIR "/cw.yaml");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(CwOptions, ShippedConfigurationLoadsWithTheIssueDefaults) {
  const CwOptions o = testing::shipped_options();
  EXPECT_DOUBLE_EQ(o.vehicle.m, 270.0);
  EXPECT_DOUBLE_EQ(o.vehicle.h, 0.64);
  EXPECT_DOUBLE_EQ(o.vehicle.rho_x, 0.36);
  EXPECT_DOUBLE_EQ(o.vehicle.R, 0.30);
  EXPECT_DOUBLE_EQ(o.vehicle.r, 0.07);
  EXPECT_DOUBLE_EQ(o.vehicle.I_W, 1.4);
  EXPECT_DOUBLE_EQ(o.friction.ax_max, 8.0);
  EXPECT_DOUBLE_EQ(o.friction.ay_max, 8.0);
  EXPECT_EQ(o.rider.name, "normal");
  EXPECT_GE(o.planner.nodes, 101);
  EXPECT_GE(o.planner.min_horizon, 150.0);
  EXPECT_GE(o.planner.horizon_time, 6.0);
}

TEST(CwOptions, EveryRiderClassLoadsAndTheyAreOrdered) {
  const auto dir = std::string(ARAS_CW_CONFIG_DIR "/profiles");
  const RiderProfile novice = load_rider_profile("novice", dir);
  const RiderProfile normal = load_rider_profile("normal", dir);
  const RiderProfile expert = load_rider_profile("expert", dir);
  EXPECT_LT(novice.ay_max, normal.ay_max);
  EXPECT_LT(normal.ay_max, expert.ay_max);
  EXPECT_LT(novice.ax_brake_max, expert.ax_brake_max);
  EXPECT_EQ(load_rider_profile(dir + "/expert.yaml", "/nonexistent").name, "expert");
}

TEST(CwOptions, ErrorsNameFileAndKey) {
  std::string text = shipped_text();
  EXPECT_EQ(error_loading(text), "");
  const auto replace = [&](const std::string& from, const std::string& to) {
    std::string changed = text;
    changed.replace(changed.find(from), from.size(), to);
    return changed;
  };
  EXPECT_EQ(error_loading(replace("nodes: 101", "nodes: 50")),
            "cw.yaml: planner.nodes: 50 is out of range [101, 1001]");
  EXPECT_EQ(error_loading(replace("solver: fast", "solver: osqp")),
            "cw.yaml: planner.solver: 'osqp' is not one of ipopt, fast, rti");
  EXPECT_EQ(error_loading(replace("rti_iterations: 1", "rti_iterations: 0")),
            "cw.yaml: planner.rti_iterations: 0 is out of range [1, 20]");
  EXPECT_EQ(error_loading(replace("rate: 10.0", "rate: 200")),
            "cw.yaml: planner.rate: 200 is out of range [0.5, 100]");
  EXPECT_EQ(error_loading(replace("rider_profile: normal", "rider_profile: daredevil")),
            "cw.yaml: rider_profile: " + std::string(ARAS_CW_CONFIG_DIR) +
                "/profiles/daredevil.yaml: cannot open: No such file or directory (a configuration "
                "file)");
  // The file's own mistakes first, then those of the profile it names.
  std::string both = replace("rider_profile: normal", "rider_profile: daredevil");
  both.replace(both.find("imminent_jerk: -5.0"), 19, "imminent_jerk: -2.0");
  EXPECT_EQ(error_loading(both),
            "cw.yaml: warning.imminent_jerk: must be below warning.cautionary_jerk");
  EXPECT_EQ(error_loading(replace("imminent_jerk: -5.0", "imminent_jerk: -2.0")),
            "cw.yaml: warning.imminent_jerk: must be below warning.cautionary_jerk");
  EXPECT_EQ(error_loading(replace("jerk_window: 0.3", "jerk_window: 0.3\n  jerk_windw: 1")),
            "cw.yaml: warning.jerk_windw: unknown key");
  EXPECT_EQ(error_loading(replace("unavailable_after: 1.0",
                                  "unavailable_after: 1.0\n  curve_curvature: 0.002")),
            "cw.yaml: warning.curve_curvature: moved to road/road.yaml, ahead.curve_curvature (the "
            "road decides what counts as a curve)");
  EXPECT_EQ(error_loading(replace("ax_max: 8.0", "ax_max: 3.0")),
            "cw.yaml: rider_profile: the rider envelope of 'normal' exceeds the friction limits");
}

}  // namespace
}  // namespace aras::cw
