// The fusion's options: the `fusion:` section of config/fusion/fusion.yaml, and the motorcycle's
// parameters from the planner's own vehicle section (`vehicle_file`), which the roll models use.
#pragma once

#include <string>

#include "aras/runtime/config.hpp"
#include "aras/vehicle/vehicle_model.hpp"

namespace aras::fusion {

// How roll is observed besides integrating the roll gyro.
enum class RollAiding {
  kAccelerometer,  // gravity and the centre of mass's acceleration seen in the rolled body frame
  kKinematicLean,  // the lean of the steady turn at the estimated speed and yaw rate
  kBoth,
};

struct FusionOptions {
  vehicle::VehicleParameters vehicle;  // h and r set the centre of mass above the crown circle
  RollAiding roll_aiding = RollAiding::kAccelerometer;
  // Process noise: white-noise spectral densities of what the model takes as random walks.
  double jerk_noise = 2.0;        // longitudinal jerk [m/s^3/sqrt(Hz)] > 0
  double yaw_jerk_noise = 1.0;    // yaw jerk [rad/s^3/sqrt(Hz)] > 0
  double roll_jerk_noise = 15.0;  // roll jerk [rad/s^3/sqrt(Hz)] > 0
  double gyro_bias_walk = 2e-4;   // gyro bias drift [rad/s/sqrt(s)] >= 0
  // Measurement noise, one sigma, including what each model leaves out.
  double gyro_noise = 0.003;  // [rad/s] > 0
  double accel_noise = 0.2;   // side slip, vibration, pitch [m/s^2] > 0
  // The wheels' speeds differ from the motorcycle's by their slip, which the filter does not
  // estimate: small for the rolling front wheel, more for the driven rear, most for a braked one.
  double wheel_speed_noise = 0.05;     // the rolling front wheel [m/s] > 0
  double driven_wheel_noise = 0.4;     // the rear wheel, driven [m/s] > 0
  double braking_wheel_noise = 0.6;    // a braked wheel [m/s] > 0
  double gnss_speed_noise = 0.1;       // [m/s] > 0
  double gnss_course_noise = 0.03;     // includes the side slip [rad] > 0
  double kinematic_lean_noise = 0.02;  // of the steady-turn lean in a steady turn [rad] > 0
  double gnss_latency = 0.05;     // the fix describes the motorcycle this long before its stamp [s]
  double min_course_speed = 3.0;  // GNSS course is used above this speed [m/s]
  double gate = 13.8;             // NIS above which a fix is refused (chi-square 2 dof, 0.999)
  double reacquire_after = 3.0;   // fixes all refused this long: the next one is taken [s]
  double degraded_after = 2.0;    // without an accepted fix this long: DEGRADED [s]
  double invalid_after = 30.0;    // ... and this long: no valid estimate [s]
  // A longer gap between samples is integrated in steps of this [s].
  double max_prediction_step = 0.02;
  // No sample applied this long (an invalid wheel or GNSS sample is not; an IMU sample is): the
  // estimate starts again, as at start-up [s]. Gaps of up to 2 s are carried across within 1.5 m
  // and 0.1 rad, 3 s may leave the estimate 150 m off for good (tests/fusion/robustness_test.cpp).
  double restart_after = 1.0;
};

// Keys of the `fusion:` section (every one optional, the defaults above) and `vehicle_file`,
// relative to the configuration file. Bad values are a runtime::ConfigError naming file and key.
FusionOptions load_fusion_options(const runtime::ConfigNode& config);

}  // namespace aras::fusion
