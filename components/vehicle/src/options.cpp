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

VehicleParameters load_vehicle_file(const std::string& path) {
  const runtime::ConfigNode file = runtime::ConfigNode::load_file(path);
  for (const std::string& key : file.keys())
    if (key != "vehicle") file.skip(key);
  const VehicleParameters p = load_vehicle(file.child("vehicle"));
  file.finish();
  return p;
}

}  // namespace aras::vehicle
