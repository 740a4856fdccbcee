#include "aras/cw/curve_warning.hpp"

#include <algorithm>
#include <cmath>

namespace aras::cw {

namespace {

int rank(WarningLevel level) {
  switch (level) {
    case WarningLevel::kCautionary:
      return 1;
    case WarningLevel::kImminent:
      return 2;
    default:
      return 0;
  }
}

// Linear interpolation of `values` at time `t` of the plan, clamped to its span.
double at_time(const PreviewManoeuvre& plan, const std::vector<double>& values, double t) {
  if (plan.t.empty()) return 0.0;
  const auto upper = std::lower_bound(plan.t.begin(), plan.t.end(), t);
  if (upper == plan.t.begin()) return values.front();
  if (upper == plan.t.end()) return values.back();
  const auto i = static_cast<std::size_t>(upper - plan.t.begin());
  const double span = plan.t[i] - plan.t[i - 1];
  const double f = span > 0.0 ? (t - plan.t[i - 1]) / span : 0.0;
  return values[i - 1] + f * (values[i] - values[i - 1]);
}

}  // namespace

const char* to_string(WarningLevel level) {
  switch (level) {
    case WarningLevel::kNone:
      return "none";
    case WarningLevel::kCautionary:
      return "cautionary";
    case WarningLevel::kImminent:
      return "imminent";
    case WarningLevel::kUnavailable:
      return "unavailable";
  }
  return "unavailable";
}

double initial_jerk(const PreviewManoeuvre& plan, double window) {
  if (plan.size() == 0) return 0.0;
  if (window <= 0.0 || plan.size() < 2) return plan.j_x[0];
  // Time average of the piecewise-linear j_x(t) over [0, window].
  double area = 0.0;
  double covered = 0.0;
  for (std::size_t i = 0; i + 1 < plan.size() && covered < window; ++i) {
    const double dt = std::min(plan.t[i + 1] - plan.t[i], window - covered);
    if (dt <= 0.0) continue;
    const double slope = (plan.j_x[i + 1] - plan.j_x[i]) / (plan.t[i + 1] - plan.t[i]);
    area += dt * (plan.j_x[i] + 0.5 * slope * dt);
    covered += dt;
  }
  return covered > 0.0 ? area / covered : plan.j_x[0];
}

CurveWarning::CurveWarning(const WarningOptions& options) : options_(options) {}

WarningLevel CurveWarning::level_from(double jerk, double excess, WarningLevel level) const {
  // Each threshold is crossed downwards at its value and upwards only past the hysteresis.
  const int current = rank(level);
  const double imminent_clear = options_.imminent_jerk + options_.hysteresis;
  const double cautionary_clear = options_.cautionary_jerk + options_.hysteresis;
  if (excess > options_.imminent_excess) return WarningLevel::kImminent;
  if (jerk <= options_.imminent_jerk || (current == 2 && jerk < imminent_clear)) {
    return WarningLevel::kImminent;
  }
  if (jerk <= options_.cautionary_jerk || (current >= 1 && jerk < cautionary_clear)) {
    return WarningLevel::kCautionary;
  }
  return WarningLevel::kNone;
}

namespace {

double max_excess(const PreviewManoeuvre& plan, double horizon) {
  double excess = 0.0;
  for (std::size_t i = 0; i < plan.size() && plan.t[i] <= horizon; ++i) {
    excess = std::max(excess, plan.envelope_excess[i]);
  }
  return excess;
}

}  // namespace

WarningDecision CurveWarning::assess(const PreviewManoeuvre& plan, double speed,
                                     const RoadAhead& road) const {
  WarningDecision d;
  if (plan.status == PlanStatus::kFailed || plan.size() == 0) {
    d.level = WarningLevel::kUnavailable;
    d.reason = "no valid preview manoeuvre";
    return d;
  }
  d.initial_jerk = initial_jerk(plan, options_.jerk_window);
  const double excess = max_excess(plan, options_.excess_horizon);
  d.level = level_from(d.initial_jerk, excess, WarningLevel::kNone);
  d.risk_index = 100.0 * std::clamp(d.initial_jerk / options_.full_risk_jerk, 0.0, 1.0);
  if (excess > options_.imminent_excess) d.risk_index = 100.0;
  d.recommended_accel = at_time(plan, plan.a_x, options_.recommendation_time);
  d.distance_to_curve = road.distance_to_next_curve;
  if (d.distance_to_curve < 0.0) {
    for (std::size_t i = 0; i < plan.size(); ++i) {
      if (std::abs(plan.kappa[i]) >= options_.curve_curvature) {
        d.distance_to_curve = plan.s[i] - plan.s[0];
        break;
      }
    }
  }
  d.time_to_curve = d.distance_to_curve >= 0.0 ? d.distance_to_curve / std::max(speed, 0.1) : -1.0;
  if (excess > options_.imminent_excess) {
    d.reason = "the preview must leave the rider's envelope";
  } else if (d.level != WarningLevel::kNone) {
    d.reason = "initial preview jerk " + std::to_string(d.initial_jerk) + " m/s^3";
  }
  return d;
}

const WarningDecision& CurveWarning::update(double now, const PreviewManoeuvre& plan, double speed,
                                            const RoadAhead& road) {
  const WarningLevel previous =
      decision_.level == WarningLevel::kUnavailable ? WarningLevel::kNone : decision_.level;
  if (plan.status == PlanStatus::kFailed || plan.size() == 0) {
    if (first_failure_at_ < 0.0) first_failure_at_ = now;
    if (now - first_failure_at_ >= options_.unavailable_after) {
      return unavailable(
          now, "no valid preview manoeuvre for " + std::to_string(now - first_failure_at_) + " s");
    }
    decision_.reason = "preview failed: level held";
    return decision_;  // hold: a solver failure must not clear a warning
  }
  first_failure_at_ = -1.0;

  WarningDecision d = assess(plan, speed, road);
  WarningLevel level =
      level_from(d.initial_jerk, max_excess(plan, options_.excess_horizon), previous);
  // Escalate one step per plan, so IMMINENT is always preceded by CAUTIONARY.
  if (rank(level) > rank(previous) + 1) level = WarningLevel::kCautionary;
  // A shifted old plan may raise the level but never lower it.
  if (plan.status == PlanStatus::kDegraded && rank(level) < rank(previous)) level = previous;
  // A raised level holds for hold_time before it may drop.
  if (rank(level) < rank(previous) && now - raised_at_ < options_.hold_time) level = previous;
  if (rank(level) > rank(previous)) raised_at_ = now;
  d.level = level;
  if (level == WarningLevel::kNone) d.reason.clear();
  decision_ = std::move(d);
  return decision_;
}

const WarningDecision& CurveWarning::unavailable(double, const std::string& reason) {
  decision_ = WarningDecision{};
  decision_.level = WarningLevel::kUnavailable;
  decision_.reason = reason;
  return decision_;
}

}  // namespace aras::cw
