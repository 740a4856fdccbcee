// The vehicle section of a node's configuration (config/cw/cw.yaml `vehicle:` today): every
// process that models the motorcycle reads its parameters the same way.
#pragma once

#include <string>

#include "aras/runtime/config.hpp"
#include "aras/vehicle/vehicle_model.hpp"

namespace aras::vehicle {

// Keys m, h, rho_x, R, r, I_W, g, each required and range-checked; a bad one throws
// runtime::ConfigError naming file and key.
VehicleParameters load_vehicle(const runtime::ConfigNode& section);

// The `vehicle:` section of another component's file (the planner's config/cw/cw.yaml), the one
// place the motorcycle is described; the file's other sections are that component's business.
VehicleParameters load_vehicle_file(const std::string& path);

}  // namespace aras::vehicle
