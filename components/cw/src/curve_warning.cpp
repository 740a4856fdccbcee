#include "aras/cw/curve_warning.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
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

// How much a slack must grow over its value at the plan's start (the measured state's), at the
// plan's times in [from, to] [-].
double growth(const PreviewManoeuvre& plan, const std::vector<double>& slack, double from,
              double to) {
  double most = 0.0;
  for (std::size_t i = 1; i < plan.size() && plan.t[i] <= to; ++i) {
    if (plan.t[i] >= from) most = std::max(most, slack[i] - slack[0]);
  }
  return most;
}

// The hardest constant deceleration the plan's speeds ask of a rider at `speed`: the most, over
// the plan's nodes at least `lookahead` metres ahead, of what takes `speed` down to the node's
// speed by the node. Nearer nodes are left out: there the shifted plan's speeds belong to the
// state it was planned from, not to the road [m/s^2].
double braking_needed(const PreviewManoeuvre& plan, double speed, double lookahead) {
  double most = 0.0;
  for (std::size_t k = 1; k < plan.size(); ++k) {
    const double distance = plan.s[k] - plan.s[0];
    if (distance < lookahead || distance <= 0.0 || plan.u[k] >= speed) continue;
    most = std::max(most, (speed * speed - plan.u[k] * plan.u[k]) / (2.0 * distance));
  }
  return most;
}

// Why a failed plan is no plan, with the solver's word when it gave one.
std::string no_plan_reason(const PreviewManoeuvre& plan) {
  return std::string("no valid preview manoeuvre") +
         (*plan.failure != '\0' ? std::string(": ") + plan.failure : "");
}

std::string format(const char* pattern, double a, double b = 0.0) {
  char text[160];
  std::snprintf(text, sizeof text, pattern, a, b);
  return text;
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

CurveWarning::CurveWarning(const WarningOptions& options, double comfortable_braking)
    : options_(options),
      comfortable_braking_(comfortable_braking),
      filter_(level_filter_options(options)) {
  if (!(comfortable_braking > 0.0)) {
    throw std::invalid_argument("curve warning: the comfortable braking must be > 0");
  }
}

WarningDecision CurveWarning::judge(const PreviewManoeuvre& plan, double speed,
                                    const RoadAhead& road, WarningLevel current) const {
  WarningDecision d;
  if (plan.status == PlanStatus::kFailed || plan.size() < 2) {
    d.level = WarningLevel::kUnavailable;
    d.reason = no_plan_reason(plan);
    return d;
  }
  d.initial_jerk = initial_jerk(plan, options_.jerk_window);
  d.recommended_accel = at_time(plan, plan.a_x, options_.recommendation_time);
  d.distance_to_curve = road.distance_to_next_curve;
  d.time_to_curve = d.distance_to_curve >= 0.0 ? d.distance_to_curve / std::max(speed, 0.1) : -1.0;

  if (speed < options_.min_speed) {
    d.reason = format("below %.1f m/s the curve warning does not judge", options_.min_speed);
    return d;
  }
  const double span = plan.s.back() - plan.s.front();
  if (d.distance_to_curve < 0.0 || d.distance_to_curve > span) {
    if (plan.envelope_excess[0] > options_.imminent_excess) {
      d.reason = format("past the rider's envelope by %.2f with no curve in the %.0f m horizon",
                        plan.envelope_excess[0], span);
    }
    return d;
  }

  if (plan.status == PlanStatus::kDegraded) {
    // The shifted plan's jerk belongs to the state it was planned from; its speeds ahead still
    // say what the curve allows.
    const double braking =
        braking_needed(plan, speed, options_.stale_lookahead_time * speed) / comfortable_braking_;
    d.risk_index = 100.0 * std::clamp(braking, 0.0, 1.0);
    const char* what =
        "preview degraded (%s): slowing to the last plan's speeds needs %.0f %% of comfortable "
        "braking";
    char text[256];
    std::snprintf(text, sizeof text, what, *plan.failure != '\0' ? plan.failure : "no new plan",
                  100.0 * braking);
    d.reason = text;
    if (braking >= options_.stale_imminent_braking) {
      d.level = WarningLevel::kImminent;
    } else if (braking >= options_.stale_cautionary_braking) {
      d.level = WarningLevel::kCautionary;
    }
    return d;
  }

  d.risk_index = 100.0 * std::clamp(d.initial_jerk / options_.full_risk_jerk, 0.0, 1.0);
  const double adherence =
      growth(plan, plan.adherence_excess, options_.excess_recovery_time, plan.t.back());
  const double excess =
      growth(plan, plan.envelope_excess, options_.excess_recovery_time, options_.excess_horizon);
  const double lane = growth(plan, plan.lane_excess, options_.excess_recovery_time, plan.t.back());
  if (adherence > options_.imminent_adherence) {
    d.level = WarningLevel::kImminent;
    d.risk_index = 100.0;
    // The ellipse's left side is the squared norm of the accelerations over their limits.
    d.reason = format("the preview cannot stay inside tyre adherence (%.0f %% of its limit)",
                      100.0 * std::sqrt(1.0 + adherence + plan.adherence_excess[0]));
  } else if (lane > options_.imminent_lane_excess) {
    d.level = WarningLevel::kImminent;
    d.risk_index = 100.0;
    d.reason = format(
        "the preview cannot keep to the lane: %.2f m past its limit (the border less "
        "the lane margin)",
        lane + plan.lane_excess[0]);
  } else if (excess > options_.imminent_excess) {
    d.level = WarningLevel::kImminent;
    d.risk_index = 100.0;
    d.reason = format("the preview must leave the rider's envelope by %.2f within %.1f s", excess,
                      options_.excess_horizon);
  } else if (d.recommended_accel >= 0.0) {
    // The preview only eases the throttle (a rider accelerating out of one bend into the next):
    // the warning is to slow down, and there is nothing to slow down for.
  } else {
    d.level = filter_.classify(d.initial_jerk, current);
    if (d.level != WarningLevel::kNone) {
      d.reason = format("initial preview jerk %.2f m/s^3", d.initial_jerk);
    }
  }
  return d;
}

WarningDecision CurveWarning::assess(const PreviewManoeuvre& plan, double speed,
                                     const RoadAhead& road) const {
  return judge(plan, speed, road, WarningLevel::kNone);
}

const WarningDecision& CurveWarning::update(double now, const PreviewManoeuvre& plan, double speed,
                                            const RoadAhead& road) {
  const bool failed = plan.status == PlanStatus::kFailed || plan.size() < 2;
  const double since_good = last_good_at_ < 0.0 ? 0.0 : now - last_good_at_;
  if (failed) {
    const bool warning_held =
        filter_.level() == WarningLevel::kCautionary || filter_.level() == WarningLevel::kImminent;
    if (filter_.fail(now) || since_good >= options_.unavailable_after || !warning_held) {
      // Nothing to hold: a NONE that means "no plan" would be silently wrong.
      return unavailable(warning_held ? format("no valid preview manoeuvre for %.1f s",
                                               std::max(filter_.failing_for(now), since_good))
                                      : no_plan_reason(plan));
    }
    decision_.reason = std::string(to_string(decision_.level)) + " held: the preview failed (" +
                       plan.failure + ")";
    return decision_;  // hold: a solver failure must not clear a warning at once
  }
  const bool degraded = plan.status == PlanStatus::kDegraded;
  if (!degraded) {
    last_good_at_ = now;
    last_good_start_ = plan.s.front();
    last_good_end_ = plan.s.back();
  } else if (last_good_at_ < 0.0) {
    return unavailable("no converged preview manoeuvre yet");
  } else if (since_good >= options_.unavailable_after) {
    return unavailable(format("no converged preview manoeuvre for %.1f s", since_good));
  } else if (plan.s.front() - last_good_start_ >=
             options_.stale_plan_fraction * (last_good_end_ - last_good_start_)) {
    return unavailable(format("the vehicle has ridden past %.0f %% of the last converged preview",
                              100.0 * options_.stale_plan_fraction));
  }
  WarningDecision d = judge(plan, speed, road, filter_.level());
  const WarningLevel judged = d.level;
  // A shifted old plan may raise the level but never lower it.
  d.level = filter_.update(now, judged, degraded);
  if (d.level == WarningLevel::kCautionary && judged == WarningLevel::kImminent) {
    d.reason = "cautionary first (one level per step); " + d.reason;
  } else if (d.level != judged) {
    d.reason = std::string(to_string(d.level)) + " held" +
               (degraded ? " through a degraded preview" : " for the hold time") +
               (d.reason.empty() ? "" : "; " + d.reason);
  }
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
