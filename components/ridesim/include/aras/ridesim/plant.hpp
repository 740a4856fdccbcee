// The ride simulator's motorcycle: a rigid rolling body on two tyres, integrated with fixed-step
// RK4 in time, deliberately not the planner's space-domain model (components/vehicle), so that
// the chain is tested against physics it does not share. What it has, and where it is simpler
// than a multibody motorcycle model, is in components/ridesim/README.md.
//
// Frames: the map frame (east-north-up), and the vehicle frame at the tyres' contact line below
// the centre of mass, x forward, y left, z up, turned by the yaw but not by the roll (ISO 8855).
// Roll is positive leaning right.
#pragma once

#include <array>
#include <vector>

#include "aras/ridesim/tyre.hpp"
#include "aras/runtime/config.hpp"
#include "aras/vehicle/vehicle_model.hpp"

namespace aras::ridesim {

struct PlantParameters {
  // The planner's parameters (m, h, rho_x, R, r, I_W, g), read from the same vehicle section.
  vehicle::VehicleParameters vehicle;
  double wheelbase = 1.45;  // front to rear contact point [m] > 0
  double rear_to_com =
      0.70;  // rear contact point to the centre of mass along x [m], (0, wheelbase)
  double yaw_inertia = 40.0;  // about the vertical through the centre of mass [kg m^2] > 0
  TyreParameters front_tyre, rear_tyre;
  double drag_area = 0.60;            // C_d A [m^2] >= 0
  double air_density = 1.2;           // [kg/m^3] > 0
  double rolling_resistance = 0.015;  // rolling resistance coefficient [-] >= 0
  // Full-throttle engine torque against engine speed, linear between points (speeds rising).
  std::vector<double> engine_speeds = {105.0, 300.0, 500.0, 730.0, 1000.0};  // [rad/s]
  std::vector<double> engine_torques = {70.0, 105.0, 125.0, 130.0, 105.0};   // [N m]
  double engine_drag = 20.0;  // closed-throttle drag torque at the top speed [N m] >= 0
  double idle_speed = 125.0;  // below it the clutch slips: the engine turns at idle [rad/s]
  double engine_lag = 0.08;   // engine torque response time constant [s] > 0
  // Engine over rear-wheel speed in each gear, primary and final drive included [-], 1st first.
  std::vector<double> gear_ratios = {14.5, 10.7, 8.6, 7.3, 6.4, 5.8};
  double driveline_efficiency = 0.92;  // [-], (0, 1]
  double upshift_speed = 850.0;        // the rider changes up above this engine speed [rad/s]
  double downshift_speed = 350.0;      // ... and down below this [rad/s]
  double front_brake_gain = 5.0e-4;    // brake force at the contact per circuit pressure [N/Pa]
  double rear_brake_gain = 2.5e-4;     // [N/Pa]
  double brake_lag = 0.10;             // brake pressure build-up time constant [s] > 0
  double abs_efficiency = 0.95;        // share of the friction limit ABS keeps when it acts [-]
  double steer_lag = 0.04;             // steering response to the rider's command [s] > 0
  double max_steer = 0.6;              // steering lock [rad] > 0
};

// The integrated states; their indices into PlantState::x.
enum PlantVariable : int {
  kX = 0,          // map-frame position of the contact line below the centre of mass [m]
  kY,              // [m]
  kYaw,            // counter-clockwise from map x [rad], not wrapped
  kSpeed,          // forward speed u [m/s]
  kLateralSpeed,   // v, + left [m/s]
  kYawRate,        // r, + left [rad/s]
  kRoll,           // phi, + right [rad]
  kRollRate,       // [rad/s]
  kSteer,          // ground steering angle delta, + left [rad]
  kFrontPressure,  // front brake circuit pressure [Pa]
  kRearPressure,   // rear brake circuit pressure [Pa]
  kEngineTorque,   // engine torque at the crankshaft [N m]
  kPlantStates
};

struct PlantState {
  std::array<double, kPlantStates> x{};
  int gear = 1;  // engaged gear, 0 neutral [-]
};

// What the rider does with the controls.
struct RiderControls {
  double throttle = 0.0;              // 0 closed to 1 wide open [-]
  double front_brake_pressure = 0.0;  // commanded [Pa]
  double rear_brake_pressure = 0.0;   // [Pa]
  double steer = 0.0;                 // commanded ground steering angle, + left [rad]
};

// Everything derived from a state and the controls: forces, accelerations, what the sensors see.
struct PlantOutputs {
  std::array<double, kPlantStates> derivative{};
  double accel_x = 0.0;      // du/dt [m/s^2]
  double com_accel_y = 0.0;  // lateral acceleration of the centre of mass, vehicle frame [m/s^2]
  double com_accel_z = 0.0;  // vertical acceleration of the centre of mass [m/s^2]
  double roll_accel = 0.0;   // [rad/s^2]
  double yaw_accel = 0.0;    // [rad/s^2]
  double front_load = 0.0, rear_load = 0.0;  // normal forces [N]
  TyreForces front, rear;
  double engine_speed = 0.0;                               // [rad/s]
  double front_wheel_speed = 0.0, rear_wheel_speed = 0.0;  // peripheral [m/s]
  bool abs_active = false;     // a brake demand exceeded the friction ellipse [-]
  double curve_margin = 1.0;   // 1 - the worse wheel's utilisation [-]
  double drag_force = 0.0;     // aerodynamic drag [N]
  double rolling_force = 0.0;  // rolling resistance [N]
  double engine_force = 0.0;   // engine (drive or drag) force at the rear contact [N]
  double brake_force = 0.0;    // demanded brake force, both wheels [N] >= 0
};

class Plant {
 public:
  // `mu`: the road's friction coefficient [-].
  Plant(const PlantParameters& parameters, double mu);

  // State derivative and everything derived, at `state` with `controls` held.
  PlantOutputs evaluate(const PlantState& state, const RiderControls& controls) const;
  // One RK4 step of `dt` seconds, then the gear the rider selects for the new engine speed.
  void step(PlantState& state, const RiderControls& controls, double dt) const;

  // A state riding straight at `speed` along heading `yaw` from (x, y), in the gear a cruising
  // rider would choose, the engine holding the speed.
  PlantState upright(double x, double y, double yaw, double speed) const;
  // The gear a rider would be in at `speed` [-].
  int gear_for(double speed, int current) const;
  // The roll of a steady turn of `curvature` [1/m] at `speed` [m/s]: gravity, the centrifugal
  // force and the wheels' gyroscopic moment balanced about the contact point of the toroidal
  // tyre (so a little more lean than atan(u^2 kappa / g)) [rad].
  double steady_lean(double speed, double curvature) const;
  // The throttle that gives the rear wheel `force` [N] at the state's engine speed and gear, and
  // the force the closed throttle gives (engine braking, <= 0) [N]: what a rider knows of the
  // bike's response, for the riders' speed control.
  double throttle_for(const PlantState& state, double force) const;
  double engine_braking(const PlantState& state) const;
  // Translational plus wheel-spin kinetic energy [J].
  double kinetic_energy(const PlantState& state) const;

  const PlantParameters& parameters() const { return p_; }
  double mu() const { return mu_; }

 private:
  double full_throttle_torque(double engine_speed) const;
  double engine_speed(const PlantState& state) const;
  double drag_torque(double engine_speed) const;  // closed throttle [N m]

  PlantParameters p_;
  double mu_;
};

// The plant's extras, from the `plant:` section (every key optional, defaults above), with the
// planner's vehicle parameters.
PlantParameters load_plant(const runtime::ConfigNode& plant,
                           const vehicle::VehicleParameters& vehicle);

}  // namespace aras::ridesim
