// The options the product ships (config/cw/cw.yaml and its normal rider): the behaviour tests
// check the calibration that is actually deployed.
#pragma once

#include "aras/cw/options.hpp"

namespace aras::cw::testing {

inline CwOptions shipped_options(const std::string& profile = "normal") {
  auto file = runtime::ConfigNode::load_file(ARAS_CW_CONFIG_DIR "/cw.yaml");
  CwOptions options = load_cw_options(file, ARAS_CW_CONFIG_DIR "/profiles");
  options.rider = load_rider_profile(profile, ARAS_CW_CONFIG_DIR "/profiles");
  return options;
}

// The same, with solve-time caps no test machine reaches: behaviour tests judge what the planner
// decides, not how fast (the caps have their own test; the speed is the benchmark's business).
inline CwOptions untimed_options(const std::string& profile = "normal") {
  CwOptions options = shipped_options(profile);
  options.planner.max_solve_time = 10.0;
  options.planner.max_cold_solve_time = 10.0;
  return options;
}

}  // namespace aras::cw::testing
