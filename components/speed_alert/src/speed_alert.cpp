#include "aras/speed_alert/speed_alert.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "aras/runtime/clock.hpp"

namespace aras::speed_alert {

using runtime::HealthState;

namespace {

constexpr double kNoRisk = -std::numeric_limits<double>::infinity();

// The filter's two thresholds belong to the two rules, each judged on its own overspeed [m/s]:
// IMMINENT from `tolerance` over the current limit, CAUTIONARY from 0 over the approach speed of
// a lower limit ahead. One filter, so that hysteresis, hold time and escalation act on the one
// level the rider sees.
warning::LevelFilterOptions level_filter_options(const SpeedAlertOptions& o) {
  warning::LevelFilterOptions f;
  f.cautionary = 0.0;
  f.imminent = o.tolerance;
  f.hysteresis = o.hysteresis;
  f.hold_time = o.hold_time;
  // Never reached: the alert has no failed assessments, only inputs it cannot judge on, and those
  // make it UNAVAILABLE at once.
  f.unavailable_after = 0.0;
  return f;
}

// Limits are signposted in km/h: the reasons give both.
std::string speed_text(double speed) {
  char text[48];
  std::snprintf(text, sizeof text, "%.1f m/s (%.0f km/h)", speed, speed * 3.6);
  return text;
}

std::string metres(double distance) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f m", distance);
  return text;
}

bool usable(const runtime::InputStatus& status) { return status.received && !status.stale; }

// Why the inputs cannot be judged on, empty when they can; sets `dropped` for a malformed road.
std::string unusable(const Inputs& in, bool& dropped) {
  if (!usable(in.state.status)) return "aras/state/vehicle: " + in.state.status.reason;
  if (!usable(in.road.status)) return "aras/road/ahead: " + in.road.status.reason;
  if (!in.state.valid) return "aras/state/vehicle: fusion reports an invalid state";
  if (!in.road.valid) return "aras/road/ahead: invalid (off the map or no vehicle state)";
  const auto& limits = in.road.speed_limit;
  const bool malformed =
      std::any_of(limits.begin(), limits.end(), [](double limit) { return !(limit >= 0.0); });
  if (limits.empty() || !(in.road.spacing > 0.0) || malformed) {
    dropped = true;
    return "aras/road/ahead: malformed speed limits or sample spacing";
  }
  return "";
}

// What the rules see at this instant.
struct Judgement {
  double limit = 0.0;              // where the vehicle is now [m/s]
  double over_current = kNoRisk;   // fused speed over `limit` [m/s]
  double over_approach = kNoRisk;  // over the approach speed of the binding lower limit [m/s]
  double lower_limit = 0.0;        // that lower limit [m/s]
  double lower_distance = -1.0;    // to its start, -1 none within the look-ahead [m]
  double distance_to_slow = 0.0;   // reaction margin plus comfortable braking to it [m]
};

// The rules' view at this instant, on the latest samples.
Judgement judge(const Inputs& in, const SpeedAlertOptions& o) {
  const auto& limits = in.road.speed_limit;
  const double speed = in.state.speed;
  const double spacing = in.road.spacing;
  // The road ahead was matched from the state of its stamp; the vehicle has moved on since.
  double offset = 0.0;
  if (in.road.stamp_ns != 0 && in.state.stamp_ns > in.road.stamp_ns) {
    const double elapsed =
        runtime::ns_to_s(static_cast<std::int64_t>(in.state.stamp_ns - in.road.stamp_ns));
    offset = std::clamp(speed * elapsed, 0.0, spacing * static_cast<double>(limits.size() - 1));
  }
  const auto here = static_cast<std::size_t>(offset / spacing);
  Judgement j;
  j.limit = limits[here];
  j.over_current = speed - j.limit;  // -inf where there is no limit
  const double a = o.comfortable_decel;
  const double margin = a * o.reaction_time;  // [m/s]
  for (std::size_t i = here + 1; i < limits.size(); ++i) {
    const double distance = spacing * static_cast<double>(i) - offset;
    if (distance > o.look_ahead) break;
    // Unknown stretches ahead cannot be warned of; the limit here still can.
    if (!(limits[i] > 0.0 && limits[i] < j.limit)) continue;
    // The highest speed from which reaction margin plus comfortable braking to limit + tolerance
    // fits in `distance`: v t_r + (v^2 - w^2) / (2 a) = distance, never below w itself.
    const double w = limits[i] + o.tolerance;
    const double approach =
        std::max(w, -margin + std::sqrt(margin * margin + w * w + 2.0 * a * distance));
    if (speed - approach > j.over_approach) {
      j.over_approach = speed - approach;
      j.lower_limit = limits[i];
      j.lower_distance = distance;
      j.distance_to_slow = speed * o.reaction_time + (speed * speed - w * w) / (2.0 * a);
    }
  }
  return j;
}

}  // namespace

SpeedAlert::SpeedAlert(const SpeedAlertOptions& options)
    : options_(options), filter_(level_filter_options(options)) {}

StepOutput SpeedAlert::step(double now, const Inputs& in) {
  StepOutput out;
  std::string why = unusable(in, out.dropped);
  Judgement j;
  if (why.empty()) {
    j = judge(in, options_);
    if (j.limit == 0.0) why = "aras/road/ahead: no speed limit known here";
  }
  if (!why.empty()) {
    filter_.set_unavailable();
    reason_.clear();
    out.decision.reason = why;
    out.health = {HealthState::kDegraded, why};
    return out;
  }

  const WarningLevel held = filter_.level();
  const bool imminent = filter_.classify(j.over_current, held) == WarningLevel::kImminent;
  const bool cautionary = filter_.classify(j.over_approach, held) != WarningLevel::kNone;
  Decision& d = out.decision;
  d.level = filter_.update(now,
                           imminent     ? WarningLevel::kImminent
                           : cautionary ? WarningLevel::kCautionary
                                        : WarningLevel::kNone,
                           false);
  const double speed = in.state.speed;
  if (imminent) {
    reason_ = speed_text(speed) + " where the limit is " + speed_text(j.limit);
  } else if (cautionary) {
    reason_ = speed_text(j.lower_limit) + " limit in " + metres(j.lower_distance) +
              ": slowing from " + speed_text(speed) + " comfortably needs " +
              metres(j.distance_to_slow);
  }
  // A level only held (hold time) keeps the reason that raised it.
  if (d.level == WarningLevel::kNone) reason_.clear();
  d.reason = reason_;
  d.risk_index = 100.0 * std::clamp(std::max(j.over_current - options_.tolerance, j.over_approach) /
                                        options_.full_risk_overspeed,
                                    0.0, 1.0);
  if (imminent) {
    d.distance_to_event = 0.0;
    d.time_to_event = 0.0;
  } else if (j.lower_distance >= 0.0) {
    d.distance_to_event = j.lower_distance;
    d.time_to_event = j.lower_distance / std::max(speed, 0.1);
  }
  d.recommended_accel = d.level == WarningLevel::kNone ? 0.0 : -options_.comfortable_decel;
  out.health = {HealthState::kOk, ""};
  return out;
}

}  // namespace aras::speed_alert
