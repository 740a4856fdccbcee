// Everything the curve-warning core is configured with, loaded from config/cw/cw.yaml and a
// rider profile from config/cw/profiles/. Every field's unit and range is in its struct.
#pragma once

#include <string>

#include "aras/cw/capability_envelope.hpp"
#include "aras/cw/curve_warning.hpp"
#include "aras/cw/preview_planner.hpp"
#include "aras/runtime/config.hpp"
#include "aras/vehicle/vehicle_model.hpp"

namespace aras::cw {

struct CwOptions {
  double plan_rate = 10.0;  // plans per second, as fast as the solver allows up to this [Hz]
  PlannerOptions planner;
  aras::vehicle::VehicleParameters vehicle;
  FrictionLimits friction;
  RiderProfile rider;
  WarningOptions warning;
};

// `config` is the whole cw.yaml; its `rider_profile` names a profile in `profiles_dir` or is a
// path to a profile file. Unknown keys and out-of-range values throw runtime::ConfigError.
CwOptions load_cw_options(const runtime::ConfigNode& config, const std::string& profiles_dir);

// NAME (a file NAME.yaml in profiles_dir) or a path to a YAML profile file.
RiderProfile load_rider_profile(const std::string& name_or_file, const std::string& profiles_dir);

// The friction section alone, for tools that take it from the same file.
FrictionLimits load_friction(const runtime::ConfigNode& section);

}  // namespace aras::cw
