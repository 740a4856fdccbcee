#include "aras/fusion/options.hpp"

#include <filesystem>

#include "aras/vehicle/options.hpp"

namespace aras::fusion {

FusionOptions load_fusion_options(const runtime::ConfigNode& config) {
  FusionOptions o;
  std::filesystem::path vehicle_file(config.text("vehicle_file"));
  if (vehicle_file.is_relative())
    vehicle_file = std::filesystem::path(config.file()).parent_path() / vehicle_file;
  o.vehicle = vehicle::load_vehicle_file(vehicle_file.lexically_normal().string());
  if (!config.has("fusion")) return o;
  const runtime::ConfigNode f = config.child("fusion");
  const std::string aiding =
      f.has("roll_aiding") ? f.choice("roll_aiding", {"accelerometer", "kinematic_lean", "both"})
                           : "accelerometer";
  o.roll_aiding = aiding == "accelerometer"    ? RollAiding::kAccelerometer
                  : aiding == "kinematic_lean" ? RollAiding::kKinematicLean
                                               : RollAiding::kBoth;
  o.jerk_noise = f.number_or("jerk_noise", o.jerk_noise, 1e-3, 100.0);
  o.yaw_jerk_noise = f.number_or("yaw_jerk_noise", o.yaw_jerk_noise, 1e-3, 100.0);
  o.roll_jerk_noise = f.number_or("roll_jerk_noise", o.roll_jerk_noise, 1e-3, 1000.0);
  o.gyro_bias_walk = f.number_or("gyro_bias_walk", o.gyro_bias_walk, 0.0, 0.1);
  o.gyro_noise = f.number_or("gyro_noise", o.gyro_noise, 1e-5, 1.0);
  o.accel_noise = f.number_or("accel_noise", o.accel_noise, 1e-3, 10.0);
  o.wheel_speed_noise = f.number_or("wheel_speed_noise", o.wheel_speed_noise, 1e-3, 5.0);
  o.driven_wheel_noise = f.number_or("driven_wheel_noise", o.driven_wheel_noise, 1e-3, 20.0);
  o.braking_wheel_noise = f.number_or("braking_wheel_noise", o.braking_wheel_noise, 1e-3, 20.0);
  o.gnss_speed_noise = f.number_or("gnss_speed_noise", o.gnss_speed_noise, 1e-3, 5.0);
  o.gnss_course_noise = f.number_or("gnss_course_noise", o.gnss_course_noise, 1e-4, 1.0);
  o.kinematic_lean_noise = f.number_or("kinematic_lean_noise", o.kinematic_lean_noise, 1e-4, 1.0);
  o.gnss_latency = f.number_or("gnss_latency", o.gnss_latency, 0.0, 1.0);
  o.min_course_speed = f.number_or("min_course_speed", o.min_course_speed, 0.5, 20.0);
  o.gate = f.number_or("gate", o.gate, 1.0, 1e4);
  o.reacquire_after = f.number_or("reacquire_after", o.reacquire_after, 0.1, 600.0);
  o.degraded_after = f.number_or("degraded_after", o.degraded_after, 0.1, 600.0);
  o.invalid_after = f.number_or("invalid_after", o.invalid_after, o.degraded_after, 3600.0);
  o.max_prediction_step = f.number_or("max_prediction_step", o.max_prediction_step, 0.001, 0.1);
  o.restart_after = f.number_or("restart_after", o.restart_after, 0.1, 10.0);
  return o;
}

}  // namespace aras::fusion
