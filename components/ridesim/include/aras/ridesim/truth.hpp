// What the simulator knows and the sensors only measure: the ride's ground truth at one instant,
// in the terms of the bus's VehicleState plus where on the road, what the rider does and the lead
// vehicle. The node publishes it on aras/sim/truth; the sensors emulate measurements of it.
#pragma once

#include <ostream>
#include <string>

#include "aras/ridesim/rider.hpp"

namespace aras::ridesim {

struct Truth {
  double time = 0.0;  // simulated, from the scenario's start [s]
  // VehicleState's fields.
  double x = 0.0, y = 0.0;  // map frame [m]
  double yaw = 0.0;         // (-pi, pi] [rad]
  double speed = 0.0;       // [m/s]
  double accel_x = 0.0;     // du/dt [m/s^2]
  double yaw_rate = 0.0;    // [rad/s]
  double yaw_accel = 0.0;   // [rad/s^2]
  double roll = 0.0;        // + right [rad]
  double roll_rate = 0.0;   // [rad/s]
  // Body-frame kinematics the IMU senses.
  double lateral_speed = 0.0;     // v [m/s]
  double inertial_accel_x = 0.0;  // of the centre of mass along the vehicle's x [m/s^2]
  double com_accel_y = 0.0, com_accel_z = 0.0;  // [m/s^2]
  // On the road.
  std::string road_id;
  int lane = 0;
  double s = 0.0, n = 0.0, alpha = 0.0;  // [m], [m], [rad]
  double distance = 0.0;                 // along the ridden lane since the start [m]
  double curvature = 0.0;                // of the lane centre here [1/m]
  double curve_margin = 1.0;             // 1 - the worse tyre's friction use [-]
  // Rider and motorcycle.
  double throttle = 0.0;                                         // [-]
  double front_brake_pressure = 0.0, rear_brake_pressure = 0.0;  // [Pa]
  double steer = 0.0;                                            // [rad]
  double front_wheel_speed = 0.0, rear_wheel_speed = 0.0;        // [m/s]
  double engine_speed = 0.0;                                     // [rad/s]
  int gear = 0;
  bool abs_active = false;
  RiderIntent intent = RiderIntent::kCruising;
  bool hmi_warning = false;  // the HMI shows the rider a warning now
  // The lead vehicle.
  bool lead_present = false;
  double lead_x = 0.0, lead_y = 0.0;  // map frame [m]
  double lead_yaw = 0.0;              // its heading, the lane's direction there [rad]
  double lead_range = 0.0;            // along the lane, centre to centre [m]
  double lead_speed = 0.0;            // [m/s]
};

// The truth as CSV (aras-ridesim --truth): a header line naming the columns, then one line per
// sample, SI units as above, booleans 0/1, the intent by name.
void write_truth_header(std::ostream& out);
void write_truth_row(std::ostream& out, const Truth& truth);

}  // namespace aras::ridesim
