// The vehicle section of a node's configuration (config/cw/cw.yaml `vehicle:` today): every
// process that models the motorcycle reads its parameters the same way.
#pragma once

#include "aras/runtime/config.hpp"
#include "aras/vehicle/vehicle_model.hpp"

namespace aras::vehicle {

// Keys m, h, rho_x, R, r, I_W, g, each required and range-checked; a bad one throws
// runtime::ConfigError naming file and key.
VehicleParameters load_vehicle(const runtime::ConfigNode& section);

}  // namespace aras::vehicle
