#include "aras/fcw/collision_warning.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace aras::fcw {

using runtime::HealthState;

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kMinPathSpeed = 1.0;  // the yaw rate's path below it is no path [m/s]
// The first samples of a new target: its relative acceleration is not known yet [m/s^2].
constexpr double kInitialAccelSigma = 5.0;

warning::LevelFilterOptions level_filter_options(const FcwOptions& o) {
  warning::LevelFilterOptions f;
  f.cautionary = o.cautionary_decel;
  f.imminent = o.imminent_decel;
  f.hysteresis = o.hysteresis;
  f.hold_time = o.hold_time;
  // No failed assessments: inputs it cannot judge on make it UNAVAILABLE at once.
  f.unavailable_after = 0.0;
  return f;
}

bool usable(const runtime::InputStatus& status) { return status.received && !status.stale; }

std::string why_unusable(const Inputs& in) {
  if (!usable(in.radar.status)) return "aras/sensor/radar: " + in.radar.status.reason;
  if (!in.radar.sensor_ok) return "aras/sensor/radar: the radar reports a fault";
  if (!usable(in.state.status)) return "aras/state/vehicle: " + in.state.status.reason;
  if (!in.state.valid) return "aras/state/vehicle: fusion reports an invalid state";
  return "";
}

bool road_usable(const RoadInput& road) {
  return usable(road.status) && road.valid && road.spacing > 0.0 && !road.kappa.empty() &&
         road.b_left.size() == road.kappa.size() && road.b_right.size() == road.kappa.size();
}

}  // namespace

LanePosition lane_position(const RoadInput& road, double path_curvature, double x, double y,
                           double margin, double fallback_lane_width) {
  LanePosition out;
  if (!road.valid || road.kappa.empty()) {
    // A circle tangent to the heading: its lateral position at x, and its direction there.
    const double k = path_curvature;
    const double centre = 0.5 * k * x * x;
    out.offset = (y - centre) * std::cos(k * x);
    out.inside = std::abs(out.offset) <= 0.5 * fallback_lane_width + margin;
    return out;
  }
  // The lane centre marched out from the vehicle, in the vehicle's frame: it starts n to the
  // vehicle's right along the lane normal and heads -alpha.
  double theta = -road.alpha;
  double cx = -road.n * std::sin(road.alpha), cy = -road.n * std::cos(road.alpha);
  const std::size_t count = road.kappa.size();
  for (std::size_t i = 0; i < count; ++i) {
    // Each sample interval an arc: its chord along the mid-interval heading.
    const double mid = theta + 0.5 * road.kappa[i] * road.spacing;
    const double along = (x - cx) * std::cos(mid) + (y - cy) * std::sin(mid);
    if (along <= road.spacing || i + 1 == count) {
      const double foot = theta + road.kappa[i] * std::clamp(along, 0.0, road.spacing);
      out.offset = -(x - cx) * std::sin(foot) + (y - cy) * std::cos(foot);
      out.inside = out.offset <= road.b_left[i] + margin && out.offset >= road.b_right[i] - margin;
      return out;
    }
    cx += road.spacing * std::cos(mid);
    cy += road.spacing * std::sin(mid);
    theta += road.kappa[i] * road.spacing;
  }
  return out;
}

double required_deceleration(double range, double v, double target_speed, double target_accel,
                             double reaction_time) {
  const double a = std::min(target_accel, 0.0);  // an accelerating target is not counted on
  const double vt = std::max(target_speed, 0.0);
  const double tr = reaction_time;
  // During the reaction the rider holds v; the target slows, and may stop.
  double travel = vt * tr + 0.5 * a * tr * tr, vt1 = vt + a * tr;
  if (vt1 < 0.0) {
    travel = vt * vt / (-2.0 * a);
    vt1 = 0.0;
  }
  const double gap = range + travel - v * tr;
  if (gap <= 0.0) return kInfinity;
  if (a == 0.0) return v > vt1 ? (v - vt1) * (v - vt1) / (2.0 * gap) : 0.0;
  // The target brakes to a stop: the rider must stop short of where it stops ...
  double d = v * v / (2.0 * (gap + vt1 * vt1 / (-2.0 * a)));
  // ... and, if it closes in while the target still moves, not reach it then either.
  if (v > vt1) {
    const double closing = -a + (v - vt1) * (v - vt1) / (2.0 * gap);
    const double closest = (v - vt1) / (closing + a);  // when the relative speed is zero [s]
    if (closest <= vt1 / -a) d = std::max(d, closing);
  }
  return d;
}

CollisionWarning::CollisionWarning(const FcwOptions& options)
    : options_(options), filter_(level_filter_options(options)) {}

void CollisionWarning::track_target(const RadarInput& radar) {
  if (!radar.target) {
    last_radar_time_ = -1.0;
    return;
  }
  const double r = options_.range_rate_noise * options_.range_rate_noise;
  if (last_radar_time_ < 0.0) {
    range_rate_ = radar.range_rate;
    relative_accel_ = 0.0;
    p_[0][0] = r;
    p_[0][1] = p_[1][0] = 0.0;
    p_[1][1] = kInitialAccelSigma * kInitialAccelSigma;
    last_radar_time_ = radar.time;
    return;
  }
  const double dt = radar.time - last_radar_time_;
  if (dt <= 0.0) return;  // the same sample again
  last_radar_time_ = radar.time;
  // Predict: the range rate integrates the relative acceleration, driven by white jerk.
  const double q = options_.relative_jerk_noise * options_.relative_jerk_noise;
  range_rate_ += relative_accel_ * dt;
  const double p00 =
      p_[0][0] + dt * (p_[0][1] + p_[1][0]) + dt * dt * p_[1][1] + q * dt * dt * dt / 3;
  const double p01 = p_[0][1] + dt * p_[1][1] + q * dt * dt / 2;
  const double p11 = p_[1][1] + q * dt;
  // Update with the measured range rate.
  const double s = p00 + r;
  const double k0 = p00 / s, k1 = p01 / s;
  const double innovation = radar.range_rate - range_rate_;
  range_rate_ += k0 * innovation;
  relative_accel_ += k1 * innovation;
  p_[0][0] = (1 - k0) * p00;
  p_[0][1] = p_[1][0] = (1 - k0) * p01;
  p_[1][1] = p11 - k1 * p01;
}

StepOutput CollisionWarning::step(double now, const Inputs& in) {
  StepOutput out;
  const std::string why = why_unusable(in);
  if (!why.empty()) {
    filter_.set_unavailable();
    reason_.clear();
    last_radar_time_ = -1.0;
    out.decision.reason = why;
    out.health = {HealthState::kDegraded, why};
    return out;
  }
  track_target(in.radar);

  Assessment& a = out.assessment;
  Decision& d = out.decision;
  WarningLevel proposal = WarningLevel::kNone;
  a.path_from_road = road_usable(in.road);
  if (in.radar.target) {
    const double v = in.state.speed;
    const double path_curvature = v > kMinPathSpeed ? in.state.yaw_rate / v : 0.0;
    RoadInput none;
    const RoadInput& road = a.path_from_road ? in.road : none;
    const double x = in.radar.range * std::cos(in.radar.azimuth);
    const double y = in.radar.range * std::sin(in.radar.azimuth);
    const LanePosition lane = lane_position(road, path_curvature, x, y, options_.lane_margin,
                                            options_.fallback_lane_width);
    a.in_lane = lane.inside;
    a.lateral_offset = lane.offset;
    a.target_accel = in.state.accel_x + relative_accel_;
    if (a.in_lane) {
      a.required_decel = required_deceleration(in.radar.range, v, v + range_rate_, a.target_accel,
                                               options_.reaction_time);
      proposal = filter_.classify(a.required_decel, filter_.level());
      d.distance_to_event = in.radar.range;
      d.time_to_event = range_rate_ < 0.0 ? in.radar.range / -range_rate_ : -1.0;
    }
  }
  d.level = filter_.update(now, proposal, false);
  if (proposal != WarningLevel::kNone) {
    char text[128];
    std::snprintf(text, sizeof text,
                  "target %.0f m ahead closing at %.1f m/s: %.1f m/s^2 needed after %.1f s",
                  in.radar.range, -range_rate_, a.required_decel, options_.reaction_time);
    reason_ = text;
  }
  if (d.level == WarningLevel::kNone) reason_.clear();
  d.reason = reason_;
  const double risk =
      std::isfinite(a.required_decel) ? a.required_decel / options_.full_risk_decel : 1.0;
  d.risk_index = 100.0 * std::clamp(risk, 0.0, 1.0);
  d.recommended_accel =
      d.level == WarningLevel::kNone
          ? 0.0
          : -std::min(std::isfinite(a.required_decel) ? a.required_decel : options_.imminent_decel,
                      options_.full_risk_decel);
  out.health =
      a.path_from_road
          ? runtime::HealthReport{HealthState::kOk, ""}
          : runtime::HealthReport{HealthState::kDegraded,
                                  "aras/road/ahead unusable: the lane predicted from the yaw rate"};
  return out;
}

}  // namespace aras::fcw
