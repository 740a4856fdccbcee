#include "aras/vehicle/options.hpp"

namespace aras::vehicle {

VehicleParameters load_vehicle(const runtime::ConfigNode& v) {
  VehicleParameters p;
  p.m = v.number("m", 50.0, 2000.0);
  p.h = v.number("h", 0.1, 2.0);
  p.rho_x = v.number("rho_x", 0.05, 2.0);
  p.R = v.number("R", 0.1, 1.0);
  p.r = v.number("r", 0.0, 0.3);
  p.I_W = v.number("I_W", 0.0, 20.0);
  p.g = v.number("g", 9.0, 10.0);
  return p;
}

}  // namespace aras::vehicle
