// The plant's physics against closed-form results: the steady turn's lean, the braking distance,
// friction saturation when braking in a lean, the IMU's specific force in a steady turn, and the
// energy of a coast-down.
#include "aras/ridesim/plant.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "aras/ridesim/rider.hpp"
#include "aras/ridesim/route.hpp"
#include "aras/ridesim/steering.hpp"
#include "aras/vehicle/vehicle_model.hpp"
#include "test_road.hpp"

namespace aras::ridesim {
namespace {

constexpr double kStep = 0.002;  // [s]
constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;

// A constant-speed rider on a long circle of the road's reference line: the state in the middle
// of it and the curvature of the lane the rider rides there.
struct SteadyTurn {
  PlantState state;
  double kappa;
};
SteadyTurn ride_circle(double speed, double kappa, double mu = 1.0) {
  const road::Map map = test::straight_arc_road(100.0, kappa, 800.0);
  Route route(map, {&map.roads.front(), -1, 0.0}, 1000.0);
  const Plant plant(PlantParameters{}, mu);
  RiderOptions options;
  options.set_speed = speed;
  Rider rider(options, plant, route);
  PlantState state = plant.upright(0.0, -1.75, 0.0, speed);
  RiderControls controls;
  for (int i = 0;; ++i) {
    const RoutePosition at = route.project(state.x[kX], state.x[kY], state.x[kYaw]);
    // The lane centre's curvature: the right lane of a left arc is outside the reference line.
    if (at.distance > 600.0) return {state, route.at(at.distance).kappa};
    if (i % 5 == 0) controls = rider.control(i * kStep, state, at, false, 5 * kStep);
    plant.step(state, controls, kStep);
  }
  return {state, 0.0};
}

// Straight along map x: the regulator keeps the motorcycle up while the test works the
// longitudinal controls.
class Straight {
 public:
  Straight(const Plant& plant) : plant_(plant), steering_(plant, SteeringOptions{}) {}
  double steer(const PlantState& s) { return steering_.steer(s, s.x[kY], s.x[kYaw], 0.0); }

 private:
  const Plant& plant_;
  Steering steering_;
};

TEST(Plant, SteadyTurnLeansAsGravityCentrifugalForceAndGyroscopicMomentBalance) {
  for (const auto& [speed, road_kappa] :
       {std::pair{18.0, 1.0 / 80.0}, {25.0, 1.0 / 200.0}, {12.0, 1.0 / 40.0}}) {
    const SteadyTurn turn = ride_circle(speed, road_kappa);
    const double kappa = turn.kappa;
    const Plant plant(PlantParameters{}, 1.0);
    const double u = turn.state.x[kSpeed];
    const double roll = turn.state.x[kRoll];
    // The textbook balance about the contact point of a toroidal tyre, with the wheels'
    // gyroscopic moment: more lean than the ideal atan(u^2 kappa / g) of a knife-edge wheel.
    const double ideal = -std::atan(u * u * kappa / 9.81);
    const double balanced = plant.steady_lean(u, kappa);
    EXPECT_LT(balanced, ideal - 0.5 * kDegree) << "the corrections add lean";
    EXPECT_NEAR(roll, balanced, 0.5 * kDegree) << "u " << u << " kappa " << kappa;
    // The planner's Eq. 6 writes the same balance with the centre of mass height, not its
    // distance from the crown: within 1.5 degrees of it.
    const double planner = vehicle::steady_turn_roll(PlantParameters{}.vehicle, u, u * kappa);
    EXPECT_NEAR(roll, planner, 1.5 * kDegree);
    EXPECT_NEAR(turn.state.x[kYawRate], u * kappa, 0.01 * u * kappa + 1e-3);
  }
}

TEST(Plant, BrakesFrom25MetresPerSecondInTheDistanceItsDecelerationGives) {
  const Plant plant(PlantParameters{}, 1.0);
  Straight straight(plant);
  const PlantParameters& p = plant.parameters();
  PlantState state = plant.upright(0.0, 0.0, 0.0, 25.0);
  // 5 m/s^2 of brake force, 70 % front, engine disengaged so the brakes alone decelerate.
  state.gear = 0;
  state.x[kEngineTorque] = 0.0;
  const double decel = 5.0;
  const double force = (p.vehicle.m + p.vehicle.I_W / (p.vehicle.R * p.vehicle.R)) * decel;
  RiderControls controls;
  controls.front_brake_pressure = 0.7 * force / p.front_brake_gain;
  controls.rear_brake_pressure = 0.3 * force / p.rear_brake_gain;
  double distance = 0.0, resistance_work = 0.0;
  for (int i = 0; i < 20000 && state.x[kSpeed] > 0.0; ++i) {
    if (i % 5 == 0) controls.steer = straight.steer(state);
    const double x0 = state.x[kX];
    const PlantOutputs out = plant.evaluate(state, controls);
    resistance_work += (out.drag_force + out.rolling_force) * state.x[kSpeed] * kStep;
    plant.step(state, controls, kStep);
    distance += state.x[kX] - x0;
  }
  // The pressure builds with a first-order lag of brake_lag: the stop takes about u * lag
  // longer than v^2 / 2a, less what drag and rolling resistance take off.
  const double kinetic = 0.5 * (p.vehicle.m + p.vehicle.I_W / (p.vehicle.R * p.vehicle.R)) * 625.0;
  const double expected = 25.0 * p.brake_lag + (kinetic - resistance_work) / force;
  EXPECT_NEAR(distance, expected, 0.02 * expected);
}

TEST(Plant, BrakingHardInALeanSaturatesTheFrictionEllipse) {
  const double mu = 0.8;
  const Plant plant(PlantParameters{}, mu);
  const Steering steering(plant, SteeringOptions{});
  const double speed = 20.0, kappa = 6.0 / (speed * speed);  // 6 m/s^2 of the 7.8 available
  const Steering::Vector turn = steering.steady_turn(plant.upright(0.0, 0.0, 0.0, speed), kappa);
  PlantState state = plant.upright(0.0, 0.0, 0.0, speed);
  state.x[kLateralSpeed] = turn[0];
  state.x[kYawRate] = turn[1];
  state.x[kRoll] = turn[2];
  state.x[kSteer] = turn[4];
  const PlantParameters& p = plant.parameters();
  // Pressures that ask for 6 m/s^2, built up: upright the road has 7.8.
  const double force = p.vehicle.m * 6.0;
  state.x[kFrontPressure] = 0.8 * force / p.front_brake_gain;
  state.x[kRearPressure] = 0.2 * force / p.rear_brake_gain;
  RiderControls controls;
  controls.steer = turn[4];
  const PlantOutputs leaning = plant.evaluate(state, controls);
  EXPECT_TRUE(leaning.abs_active);
  EXPECT_LE(leaning.curve_margin, 1e-12) << "a wheel is on its ellipse";
  for (const TyreForces* tyre : {&leaning.front, &leaning.rear}) {
    const double load = tyre == &leaning.front ? leaning.front_load : leaning.rear_load;
    EXPECT_LE(std::hypot(tyre->longitudinal, tyre->lateral), mu * load * (1.0 + 1e-9));
  }
  const double resistance = (leaning.drag_force + leaning.rolling_force) / p.vehicle.m;
  EXPECT_GT(leaning.accel_x, -std::sqrt(mu * mu * 9.81 * 9.81 - 36.0) - resistance - 0.1)
      << "no more deceleration than the ellipse leaves beside the cornering";
  // Upright, the same pressures decelerate as asked.
  PlantState upright = plant.upright(0.0, 0.0, 0.0, speed);
  upright.x[kFrontPressure] = state.x[kFrontPressure];
  upright.x[kRearPressure] = state.x[kRearPressure];
  const PlantOutputs straight = plant.evaluate(upright, RiderControls{});
  EXPECT_FALSE(straight.abs_active);
  EXPECT_LT(straight.accel_x, -5.5);
  EXPECT_LT(straight.accel_x, leaning.accel_x - 0.5);
}

TEST(Plant, CoastDownLosesItsKineticEnergyToDragAndRollingResistance) {
  const Plant plant(PlantParameters{}, 1.0);
  Straight straight(plant);
  PlantState state = plant.upright(0.0, 0.0, 0.0, 30.0);
  state.gear = 0;  // clutch in: no engine braking
  state.x[kEngineTorque] = 0.0;
  RiderControls controls;
  const double start = plant.kinetic_energy(state);
  double dissipated = 0.0;
  for (int i = 0; i < 15000; ++i) {  // 30 s
    if (i % 5 == 0) controls.steer = straight.steer(state);
    // Trapezoidal: the loss power at both ends of the step.
    const PlantOutputs before = plant.evaluate(state, controls);
    const double p0 = (before.drag_force + before.rolling_force) * state.x[kSpeed];
    plant.step(state, controls, kStep);
    const PlantOutputs after = plant.evaluate(state, controls);
    const double p1 = (after.drag_force + after.rolling_force) * state.x[kSpeed];
    dissipated += 0.5 * (p0 + p1) * kStep;
  }
  const double end = plant.kinetic_energy(state);
  EXPECT_LT(state.x[kSpeed], 25.0);
  EXPECT_NEAR(start - end, dissipated, 1e-3 * (start - end));
}

}  // namespace
}  // namespace aras::ridesim
