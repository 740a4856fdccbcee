#include "aras/cw/curve_warning.hpp"

#include <algorithm>
#include <utility>

namespace aras::cw {

namespace {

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

double max_excess(const PreviewManoeuvre& plan, double horizon) {
  double excess = 0.0;
  for (std::size_t i = 0; i < plan.size() && plan.t[i] <= horizon; ++i) {
    excess = std::max(excess, plan.envelope_excess[i]);
  }
  return excess;
}

// The initial jerk falls as the risk grows: its thresholds, in m/s^3, are the filter's.
warning::LevelFilterOptions level_filter_options(const WarningOptions& o) {
  warning::LevelFilterOptions f;
  f.cautionary = o.cautionary_jerk;
  f.imminent = o.imminent_jerk;
  f.hysteresis = o.hysteresis;
  f.hold_time = o.hold_time;
  f.unavailable_after = o.unavailable_after;
  return f;
}

}  // namespace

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

CurveWarning::CurveWarning(const WarningOptions& options)
    : options_(options), filter_(level_filter_options(options)) {}

WarningLevel CurveWarning::proposal(double jerk, double excess, WarningLevel current) const {
  if (excess > options_.imminent_excess) return WarningLevel::kImminent;
  return filter_.classify(jerk, current);
}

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
  d.level = proposal(d.initial_jerk, excess, WarningLevel::kNone);
  d.risk_index = 100.0 * std::clamp(d.initial_jerk / options_.full_risk_jerk, 0.0, 1.0);
  if (excess > options_.imminent_excess) d.risk_index = 100.0;
  d.recommended_accel = at_time(plan, plan.a_x, options_.recommendation_time);
  d.distance_to_curve = road.distance_to_next_curve;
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
  if (plan.status == PlanStatus::kFailed || plan.size() == 0) {
    if (filter_.fail(now)) {
      return unavailable("no valid preview manoeuvre for " +
                         std::to_string(filter_.failing_for(now)) + " s");
    }
    decision_.reason = "preview failed: level held";
    return decision_;  // hold: a solver failure must not clear a warning
  }
  WarningDecision d = assess(plan, speed, road);
  // A shifted old plan may raise the level but never lower it.
  d.level = filter_.update(
      now, proposal(d.initial_jerk, max_excess(plan, options_.excess_horizon), filter_.level()),
      plan.status == PlanStatus::kDegraded);
  if (d.level == WarningLevel::kNone) d.reason.clear();
  decision_ = std::move(d);
  return decision_;
}

const WarningDecision& CurveWarning::unavailable(const std::string& reason) {
  filter_.set_unavailable();
  decision_ = WarningDecision{};
  decision_.level = WarningLevel::kUnavailable;
  decision_.reason = reason;
  return decision_;
}

}  // namespace aras::cw
