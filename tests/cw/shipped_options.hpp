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

}  // namespace aras::cw::testing
