// The rolling-wheel model: the ISO 8855 sign convention on a steady turn, the upright equilibrium,
// and the space-domain dynamics as the time dynamics over ds/dt.
#include <gtest/gtest.h>

#include <cmath>

#include "aras/vehicle/vehicle_model.hpp"

namespace aras::vehicle {
namespace {

TEST(VehicleModel, SteadyLeftTurnHasPositiveYawRateAndNegativeRoll) {
  const VehicleParameters p;
  const double speed = 15.0;
  const double radius = 50.0;  // left curve: kappa = +1/50
  const double yaw_rate = speed / radius;
  const double roll = steady_turn_roll(p, speed, yaw_rate);
  EXPECT_LT(roll, 0.0);
  // Close to the ideal lean atan(u^2 / (g R)), a little more for the tyre width and the wheels'
  // gyroscopic moment.
  const double ideal = std::atan(speed * speed / (p.g * radius));
  EXPECT_GT(-roll, ideal);
  EXPECT_LT(-roll, ideal + 0.08);
  EXPECT_NEAR(roll_acceleration(p, 0.0, roll, yaw_rate, speed), 0.0, 1e-9);
  // Mirror image for a right turn.
  EXPECT_NEAR(steady_turn_roll(p, speed, -yaw_rate), -roll, 1e-12);
}

TEST(VehicleModel, UprightWithoutYawIsAnEquilibriumAndLeaningFallsFurther) {
  const VehicleParameters p;
  EXPECT_DOUBLE_EQ(roll_acceleration(p, 0.0, 0.0, 0.0, 20.0), 0.0);
  EXPECT_GT(roll_acceleration(p, 0.0, 0.1, 0.0, 20.0), 0.0);  // leaning right falls right
  EXPECT_LT(roll_acceleration(p, 0.0, -0.1, 0.0, 20.0), 0.0);
}

TEST(VehicleModel, SpaceDynamicsAreTimeDynamicsOverSpeed) {
  const VehicleParameters p;
  double z[kModelVariables] = {0.1, -0.2, 0.3, 0.05, 20.0, 1.0, 0.5, 0.02, 2.0, 0.1};
  double dx[kNodeStates];
  const double kappa = 0.01;
  space_dynamics(p, z, kappa, dx);
  const double dt_ds = (1.0 - 0.5 * kappa) / (20.0 * std::cos(0.02));
  EXPECT_NEAR(dx[kSpeed], dt_ds * 1.0, 1e-12);  // du/ds = a_x dt/ds
  EXPECT_NEAR(dx[kAccel], dt_ds * 2.0, 1e-12);
  EXPECT_NEAR(dx[kOffset], dt_ds * 20.0 * std::sin(0.02), 1e-12);
  EXPECT_NEAR(dx[kHeading], dt_ds * 0.3 - kappa, 1e-12);
}

}  // namespace
}  // namespace aras::vehicle
