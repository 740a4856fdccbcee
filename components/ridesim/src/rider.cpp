#include "aras/ridesim/rider.hpp"

#include <algorithm>
#include <cmath>

namespace aras::ridesim {

namespace {
constexpr double kProfileSpacing = 2.0;  // between the speed profile's points [m]
}

const char* to_string(RiderModel model) {
  switch (model) {
    case RiderModel::kConstantSpeed:
      return "constant_speed";
    case RiderModel::kComfortable:
      return "comfortable";
    case RiderModel::kLateBraker:
      return "late_braker";
    case RiderModel::kReactive:
      return "reactive";
  }
  return "?";
}

const char* to_string(RiderIntent intent) {
  switch (intent) {
    case RiderIntent::kCruising:
      return "cruising";
    case RiderIntent::kBrakingForCurve:
      return "braking for curve";
    case RiderIntent::kReactingToHmi:
      return "reacting to HMI";
  }
  return "?";
}

RiderOptions load_rider(const runtime::ConfigNode& file, const runtime::ConfigNode* overrides,
                        double start_speed) {
  RiderOptions o;
  // A key of the scenario's rider map wins over the rider file's.
  const auto number = [&](const char* key, double fallback, double min, double max) {
    const double from_file = file.number_or(key, fallback, min, max);
    return overrides != nullptr ? overrides->number_or(key, from_file, min, max) : from_file;
  };
  const std::vector<std::string> models = {"constant_speed", "comfortable", "late_braker",
                                           "reactive"};
  const std::string in_file = file.choice("model", models);
  const std::string model = overrides != nullptr && overrides->has("model")
                                ? overrides->choice("model", models)
                                : in_file;
  o.model = model == "constant_speed" ? RiderModel::kConstantSpeed
            : model == "comfortable"  ? RiderModel::kComfortable
            : model == "late_braker"  ? RiderModel::kLateBraker
                                      : RiderModel::kReactive;
  o.set_speed = number("set_speed", start_speed, 1.0, 80.0);
  o.preview_time = number("preview_time", o.preview_time, 0.0, 3.0);
  o.steering.offset_tolerance = number("offset_tolerance", o.steering.offset_tolerance, 0.01, 5.0);
  o.steering.heading_tolerance =
      number("heading_tolerance", o.steering.heading_tolerance, 0.001, 1.0);
  o.max_lean = number("max_lean", o.max_lean, 0.1, 1.1);
  o.speed_gain = number("speed_gain", o.speed_gain, 0.05, 10.0);
  o.max_braking = number("max_braking", o.max_braking, 0.5, 12.0);
  o.front_brake_share = number("front_brake_share", o.front_brake_share, 0.0, 1.0);
  o.lateral_accel = number("lateral_accel", o.lateral_accel, 0.5, 12.0);
  o.braking = number("braking", o.braking, 0.2, 12.0);
  o.accel = number("accel", o.accel, 0.1, 8.0);
  o.profile_length = number("profile_length", o.profile_length, 20.0, 2000.0);
  o.speed_limit_factor = number("speed_limit_factor", o.speed_limit_factor, 0.0, 2.0);
  o.reaction_time = number("reaction_time", o.reaction_time, 0.0, 10.0);
  o.reaction_braking = number("reaction_braking", o.reaction_braking, 0.1, 12.0);
  const bool hmi_file = file.flag_or("hmi", o.hmi);
  o.hmi = overrides != nullptr ? overrides->flag_or("hmi", hmi_file) : hmi_file;
  return o;
}

Rider::Rider(const RiderOptions& options, const Plant& plant, const Route& route)
    : options_(options), plant_(plant), route_(route), steering_(plant, options.steering) {}

void Rider::update_profile(double from, double speed) {
  const std::size_t count = static_cast<std::size_t>(options_.profile_length / kProfileSpacing) + 1;
  profile_.resize(count);
  curvature_.resize(count);
  // What each point allows by itself: the set speed, the curve, the legal limit.
  for (std::size_t i = 0; i < count; ++i) {
    const road::AheadSample sample = route_.at(from + static_cast<double>(i) * kProfileSpacing);
    curvature_[i] = std::abs(sample.kappa);
    double limit = options_.set_speed;
    if (curvature_[i] > 1e-6)
      limit = std::min(limit, std::sqrt(options_.lateral_accel / curvature_[i]));
    if (options_.speed_limit_factor > 0.0 && std::isfinite(sample.speed_limit))
      limit = std::min(limit, options_.speed_limit_factor * sample.speed_limit);
    profile_[i] = limit;
  }
  // The share of the envelope a speed leaves for braking or driving where the curvature is k.
  const auto longitudinal_share = [&](double v, double k) {
    const double used = std::min(1.0, v * v * k / options_.lateral_accel);
    return std::max(0.3, std::sqrt(1.0 - used * used));
  };
  // Backward: no point faster than braking within the envelope leaves from the one after it.
  for (std::size_t i = count - 1; i-- > 0;) {
    const double next = profile_[i + 1];
    const double braking = options_.braking * longitudinal_share(next, curvature_[i + 1]);
    profile_[i] = std::min(profile_[i], std::sqrt(next * next + 2.0 * braking * kProfileSpacing));
  }
  // Forward from the speed ridden now: no more acceleration than the envelope leaves.
  profile_[0] = std::min(profile_[0], speed);
  for (std::size_t i = 0; i + 1 < count; ++i) {
    const double v = profile_[i];
    const double accel = options_.accel * longitudinal_share(v, curvature_[i]);
    profile_[i + 1] = std::min(profile_[i + 1], std::sqrt(v * v + 2.0 * accel * kProfileSpacing));
  }
}

double Rider::profile_at(double ahead) const {
  const std::size_t count = profile_.size();
  const double at = std::clamp(ahead / kProfileSpacing, 0.0, static_cast<double>(count - 1));
  const std::size_t i = std::min(static_cast<std::size_t>(at), count - 2);
  return profile_[i] + (at - static_cast<double>(i)) * (profile_[i + 1] - profile_[i]);
}

void Rider::speed_to_controls(const PlantState& state, double accel,
                              RiderControls& controls) const {
  const PlantParameters& p = plant_.parameters();
  const auto& v = p.vehicle;
  const double u = state.x[kSpeed];
  const double resistance = 0.5 * p.air_density * p.drag_area * u * u +
                            p.rolling_resistance * v.m * v.g * std::min(1.0, u / 0.5);
  const double force = (v.m + v.I_W / (v.R * v.R)) * accel + resistance;
  const double engine_braking = plant_.engine_braking(state);
  if (force >= engine_braking) {
    controls.throttle = plant_.throttle_for(state, force);
    controls.front_brake_pressure = controls.rear_brake_pressure = 0.0;
  } else {
    controls.throttle = 0.0;
    const double brake = engine_braking - force;  // > 0
    controls.front_brake_pressure = brake * options_.front_brake_share / p.front_brake_gain;
    controls.rear_brake_pressure = brake * (1.0 - options_.front_brake_share) / p.rear_brake_gain;
  }
}

RiderControls Rider::control(double time, const PlantState& state, const RoutePosition& position,
                             bool warning_shown, double dt) {
  RiderControls controls;
  const double u = state.x[kSpeed];

  // Lateral: the steady turn of the lane's curvature a little ahead (the rider anticipates the
  // lean's lag), never leaning past max_lean, with the regulator's correction of the offset.
  const double speed = std::max(u, 3.0);
  const double lane_curvature = route_.at(position.distance + speed * options_.preview_time).kappa;
  const double max_curvature =
      plant_.parameters().vehicle.g * std::tan(options_.max_lean) / (speed * speed);
  const double curvature = std::clamp(lane_curvature, -max_curvature, max_curvature);
  lean_command_ = plant_.steady_lean(speed, curvature);
  controls.steer = steering_.steer(state, position.n, position.alpha, curvature);

  // Longitudinal.
  if (!warning_shown) {
    warning_since_ = -1.0;
  } else if (warning_since_ < 0.0) {
    warning_since_ = time;
  }
  double wanted = options_.set_speed;
  double feedforward = 0.0;
  intent_ = RiderIntent::kCruising;
  const bool profiled =
      options_.model == RiderModel::kComfortable || options_.model == RiderModel::kLateBraker;
  if (profiled) {
    // Aim a little ahead so that the brakes' lag does not put the rider behind the profile.
    const double lead = u * 0.3;
    update_profile(position.distance, std::max(u, 1.0));
    wanted = profile_at(lead);
    const double later = profile_at(lead + std::max(u, 1.0) * 0.2);
    feedforward = (later * later - wanted * wanted) / (2.0 * std::max(u, 1.0) * 0.2);
    if (wanted < options_.set_speed - 0.5 && feedforward < 0.0)
      intent_ = RiderIntent::kBrakingForCurve;
  }
  double accel = feedforward + options_.speed_gain * (wanted - u);
  if (options_.model == RiderModel::kReactive && options_.hmi) {
    if (warning_since_ >= 0.0 && time - warning_since_ >= options_.reaction_time) {
      reacted_ = true;
      intent_ = RiderIntent::kReactingToHmi;
      accel = -options_.reaction_braking;
    } else if (reacted_ && warning_since_ < 0.0) {
      // The warning cleared: hold what the rider slowed to, do not ride on into the curve.
      options_.set_speed = u;
      reacted_ = false;
      speed_integral_ = 0.0;
    }
  }
  if (intent_ != RiderIntent::kReactingToHmi) {
    speed_integral_ = std::clamp(speed_integral_ + (wanted - u) * dt, -2.0, 2.0);
    accel += 0.3 * speed_integral_;
  }
  accel = std::clamp(accel, -options_.max_braking, options_.accel);
  speed_to_controls(state, accel, controls);
  return controls;
}

}  // namespace aras::ridesim
