#include "aras/cw/options.hpp"

#include "aras/vehicle/options.hpp"

namespace aras::cw {

using runtime::ConfigError;
using runtime::ConfigNode;

FrictionLimits load_friction(const ConfigNode& f) {
  FrictionLimits limits;
  limits.ax_max = f.number("ax_max", 1.0, 15.0);
  limits.ay_max = f.number("ay_max", 1.0, 15.0);
  return limits;
}

RiderProfile load_rider_profile(const std::string& name_or_file, const std::string& profiles_dir) {
  const bool is_path =
      name_or_file.find('/') != std::string::npos ||
      (name_or_file.size() > 5 && name_or_file.compare(name_or_file.size() - 5, 5, ".yaml") == 0);
  const std::string file = is_path ? name_or_file : profiles_dir + "/" + name_or_file + ".yaml";
  const ConfigNode profile = ConfigNode::load_file(file);
  RiderProfile rider;
  rider.name = profile.text("name");
  rider.ax_brake_max = profile.number("ax_brake_max", 0.5, 12.0);
  rider.ax_accel_max = profile.number("ax_accel_max", 0.5, 12.0);
  rider.ay_max = profile.number("ay_max", 0.5, 12.0);
  rider.jx_comfort = profile.number("jx_comfort", 0.5, 30.0);
  rider.jpsi_comfort = profile.number("jpsi_comfort", 0.05, 10.0);
  profile.finish();
  return rider;
}

CwOptions load_cw_options(const ConfigNode& config, const std::string& profiles_dir) {
  CwOptions o;
  const ConfigNode planner = config.child("planner");
  o.plan_rate = planner.number("rate", 0.5, 100.0);
  PlannerOptions& p = o.planner;
  p.nodes = static_cast<int>(planner.integer("nodes", 101, 1001));
  p.min_horizon = planner.number("min_horizon", 20.0, 2000.0);
  p.horizon_time = planner.number("horizon_time", 1.0, 60.0);
  p.max_step_time = planner.number("max_step_time", 0.01, 1.0);
  p.response_time = planner.number("response_time", 0.0, 3.0);
  p.terminal_curvature_time = planner.number("terminal_curvature_time", 0.01, 10.0);
  p.envelope_use = planner.number("envelope_use", 0.5, 0.995);
  p.jerk_weight = planner.number("jerk_weight", 0.0, 100.0);
  p.excess_weight = planner.number("excess_weight", 1.0, 1e6);
  p.adherence_weight = planner.number("adherence_weight", 1.0, 1e7);
  p.lane_weight = planner.number("lane_weight", 1.0, 1e7);
  p.max_lane_excess = planner.number("max_lane_excess", 0.1, 10.0);
  p.initial_roll_weight = planner.number("initial_roll_weight", 1e-4, 100.0);
  p.min_roll_std = planner.number("min_roll_std", 1e-3, 0.5);
  p.roll_rate_std = planner.number("roll_rate_std", 1e-3, 2.0);
  p.jerk_bound_factor = planner.number("jerk_bound_factor", 1.01, 20.0);
  p.lane_margin = planner.number("lane_margin", 0.0, 5.0);
  p.min_speed = planner.number("min_speed", 0.1, 20.0);
  p.max_speed = planner.number("max_speed", 10.0, 150.0);
  p.max_roll = planner.number("max_roll", 0.2, 1.4);
  p.max_heading = planner.number("max_heading", 0.1, 1.4);
  p.recovery_time = planner.number("recovery_time", 0.1, 10.0);
  p.max_solve_time = planner.number("max_solve_time", 0.005, 10.0);
  p.max_cold_solve_time = planner.number("max_cold_solve_time", 0.005, 60.0);
  p.restart_after = static_cast<int>(planner.integer("restart_after", 1, 100));
  p.max_iterations = static_cast<int>(planner.integer("max_iterations", 1, 10000));
  p.tolerance = planner.number("tolerance", 1e-10, 1e-1);
  const std::string solver = planner.choice("solver", {"ipopt", "fast", "rti"});
  p.solver = solver == "fast"  ? OcpSolverKind::kFast
             : solver == "rti" ? OcpSolverKind::kRti
                               : OcpSolverKind::kIpopt;
  p.rti_iterations = static_cast<int>(planner.integer("rti_iterations", 1, 20));
  p.ipopt_fallback = planner.flag_or("ipopt_fallback", true);
  if (p.adherence_weight <= p.excess_weight) {
    throw ConfigError(planner.where("adherence_weight") + ": must be above planner.excess_weight");
  }
  if (p.min_speed >= p.max_speed) {
    throw ConfigError(planner.where("min_speed") + ": must be below planner.max_speed");
  }

  o.vehicle = vehicle::load_vehicle(config.child("vehicle"));
  o.friction = load_friction(config.child("friction"));
  const std::string rider_profile = config.text("rider_profile");

  const ConfigNode warning = config.child("warning");
  WarningOptions& w = o.warning;
  w.jerk_window = warning.number("jerk_window", 0.0, 2.0);
  w.cautionary_jerk = warning.number("cautionary_jerk", -50.0, -0.1);
  w.imminent_jerk = warning.number("imminent_jerk", -50.0, -0.1);
  w.hysteresis = warning.number("hysteresis", 0.0, 20.0);
  w.hold_time = warning.number("hold_time", 0.0, 10.0);
  w.imminent_excess = warning.number("imminent_excess", 1e-3, 10.0);
  w.excess_recovery_time = warning.number("excess_recovery_time", 0.0, 5.0);
  w.excess_horizon = warning.number("excess_horizon", 0.1, 30.0);
  w.imminent_adherence = warning.number("imminent_adherence", 1e-3, 10.0);
  w.imminent_lane_excess = warning.number("imminent_lane_excess", 1e-3, 10.0);
  w.recommendation_time = warning.number("recommendation_time", 0.0, 5.0);
  w.min_slowing = warning.number("min_slowing", 0.0, 10.0);
  w.min_braking = warning.number("min_braking", 0.0, 10.0);
  w.full_risk_jerk = warning.number("full_risk_jerk", -100.0, -0.1);
  w.unavailable_after = warning.number("unavailable_after", 0.0, 60.0);
  w.stale_plan_fraction = warning.number("stale_plan_fraction", 0.01, 1.0);
  w.stale_cautionary_braking = warning.number("stale_cautionary_braking", 0.05, 5.0);
  w.stale_imminent_braking = warning.number("stale_imminent_braking", 0.05, 5.0);
  w.stale_lookahead_time = warning.number("stale_lookahead_time", 0.0, 5.0);
  w.min_speed = warning.number("min_speed", 0.0, 30.0);
  if (warning.has("curve_curvature")) {
    throw ConfigError(warning.where("curve_curvature") +
                      ": moved to road/road.yaml, ahead.curve_curvature (the road decides what "
                      "counts as a curve)");
  }
  if (w.imminent_jerk >= w.cautionary_jerk) {
    throw ConfigError(warning.where("imminent_jerk") + ": must be below warning.cautionary_jerk");
  }
  if (w.excess_horizon <= w.excess_recovery_time) {
    throw ConfigError(warning.where("excess_horizon") +
                      ": must be above warning.excess_recovery_time");
  }
  if (w.stale_imminent_braking <= w.stale_cautionary_braking) {
    throw ConfigError(warning.where("stale_imminent_braking") +
                      ": must be above warning.stale_cautionary_braking");
  }
  if (w.full_risk_jerk >= w.imminent_jerk) {
    throw ConfigError(warning.where("full_risk_jerk") + ": must be below warning.imminent_jerk");
  }
  // Last, so that the mistakes in this file are named before those of the file it points to.
  try {
    o.rider = load_rider_profile(rider_profile, profiles_dir);
  } catch (const ConfigError& e) {
    throw ConfigError(config.where("rider_profile") + ": " + e.what());
  }
  if (o.rider.ax_brake_max > o.friction.ax_max || o.rider.ax_accel_max > o.friction.ax_max ||
      o.rider.ay_max > o.friction.ay_max) {
    throw ConfigError(config.where("rider_profile") + ": the rider envelope of '" + o.rider.name +
                      "' exceeds the friction limits");
  }
  return o;
}

}  // namespace aras::cw
