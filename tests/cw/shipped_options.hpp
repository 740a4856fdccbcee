// The options the product ships (config/cw/cw.yaml and its normal rider): the behaviour tests
// check the calibration that is actually deployed.
#pragma once

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "aras/cw/options.hpp"

namespace aras::cw::testing {

// ARAS_CW_SOLVER picks the solver a test binary's planner behaviour tests judge: ipopt, the
// reference, or fast, the structured interior point alone (no Ipopt fallback); unset, the
// shipped configuration's. ctest registers each planner test binary once per solver
// (tests/cw/CMakeLists.txt).
inline void apply_solver_under_test(CwOptions& options) {
  const char* solver = std::getenv("ARAS_CW_SOLVER");
  if (solver == nullptr) return;
  if (std::string(solver) == "ipopt") {
    options.planner.solver = OcpSolverKind::kIpopt;
    return;
  }
  if (std::string(solver) != "fast") throw std::invalid_argument("ARAS_CW_SOLVER: ipopt or fast");
  options.planner.solver = OcpSolverKind::kFast;
  options.planner.ipopt_fallback = false;
}

inline CwOptions shipped_options(const std::string& profile = "normal") {
  auto file = runtime::ConfigNode::load_file(ARAS_CW_CONFIG_DIR "/cw.yaml");
  CwOptions options = load_cw_options(file, ARAS_CW_CONFIG_DIR "/profiles");
  options.rider = load_rider_profile(profile, ARAS_CW_CONFIG_DIR "/profiles");
  apply_solver_under_test(options);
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
