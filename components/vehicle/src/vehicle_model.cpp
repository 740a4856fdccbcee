#include "aras/vehicle/vehicle_model.hpp"

namespace aras::vehicle {

double steady_turn_roll(const VehicleParameters& p, double speed, double yaw_rate) {
  double roll = std::atan(-speed * yaw_rate / p.g);
  for (int i = 0; i < 20; ++i) {
    const double f = roll_acceleration(p, 0.0, roll, yaw_rate, speed);
    const double h = 1e-7;
    const double slope = (roll_acceleration(p, 0.0, roll + h, yaw_rate, speed) - f) / h;
    if (std::abs(slope) < 1e-12) break;
    const double step = f / slope;
    roll -= step;
    if (std::abs(step) < 1e-12) break;
  }
  return roll;
}

}  // namespace aras::vehicle
