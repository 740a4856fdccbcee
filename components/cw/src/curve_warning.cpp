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

// How much a slack must grow over its value where the rider responds (the plan's response
// time: what the state, held until then, already has), at the plan's times from `from` to `to`
// after that point [-].
double growth(const PreviewManoeuvre& plan, const std::vector<double>& slack, double from,
              double to) {
  const double respond = plan.response_time;
  const double base = at_time(plan, slack, respond);
  double most = 0.0;
  for (std::size_t i = 1; i < plan.size() && plan.t[i] <= respond + to; ++i) {
    if (plan.t[i] >= respond + from) most = std::max(most, slack[i] - base);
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
  const double from = plan.response_time;
  if (plan.size() < 2) return plan.j_x[0];
  if (window <= 0.0) return at_time(plan, plan.j_x, from);
  // Time average of the piecewise-linear j_x(t) over [from, from + window].
  const double to = std::min(from + window, plan.t.back());
  double area = 0.0;
  for (std::size_t i = 0; i + 1 < plan.size(); ++i) {
    const double a = std::max(plan.t[i], from), b = std::min(plan.t[i + 1], to);
    if (b <= a) continue;
    area += 0.5 * (at_time(plan, plan.j_x, a) + at_time(plan, plan.j_x, b)) * (b - a);
  }
  return to > from ? area / (to - from) : at_time(plan, plan.j_x, from);
}

std::size_t slowest_after_response(const PreviewManoeuvre& plan) {
  std::size_t slowest = plan.size() - 1;
  bool found = false;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    if (plan.t[i] < plan.response_time || (found && plan.u[i] > plan.u[slowest])) continue;
    slowest = i;
    found = true;
  }
  return slowest;
}

CurveWarning::CurveWarning(const WarningOptions& options, double comfortable_braking)
    : options_(options),
      comfortable_braking_(comfortable_braking),
      filter_(level_filter_options(options)) {
  if (!(comfortable_braking > 0.0)) {
    throw std::invalid_argument("curve warning: the comfortable braking must be > 0");
  }
}

bool CurveWarning::brakes_soon(const PreviewManoeuvre& plan) const {
  // Soon: recommendation_time after the response, and after the time an accelerating rider
  // takes to close the throttle at the cautionary jerk, so that a rider gaining speed is not
  // let off for the acceleration it must first take back.
  const double held = std::max(0.0, at_time(plan, plan.a_x, plan.response_time));
  const double by =
      plan.response_time + options_.recommendation_time + held / -options_.cautionary_jerk;
  return at_time(plan, plan.a_x, by) <= -options_.min_braking;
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
  d.recommended_accel = at_time(plan, plan.a_x, plan.response_time + options_.recommendation_time);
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
    // On the initial jerk's scale: the braking that gives CAUTIONARY has the cautionary jerk's
    // risk, the one that gives IMMINENT the imminent jerk's, so that the HMI's intensities mean
    // the same for a degraded plan.
    const double equivalent_jerk =
        options_.cautionary_jerk +
        (braking - options_.stale_cautionary_braking) /
            (options_.stale_imminent_braking - options_.stale_cautionary_braking) *
            (options_.imminent_jerk - options_.cautionary_jerk);
    d.risk_index = 100.0 * std::clamp(equivalent_jerk / options_.full_risk_jerk, 0.0, 1.0);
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
                      100.0 * std::sqrt(1.0 + adherence +
                                        at_time(plan, plan.adherence_excess, plan.response_time)));
  } else if (lane > options_.imminent_lane_excess) {
    d.level = WarningLevel::kImminent;
    d.risk_index = 100.0;
    d.reason = format(
        "the preview cannot keep to the lane: %.2f m past its limit (the border less "
        "the lane margin)",
        lane + at_time(plan, plan.lane_excess, plan.response_time));
  } else if (excess > options_.imminent_excess) {
    d.level = WarningLevel::kImminent;
    d.risk_index = 100.0;
    d.reason = format("the preview must leave the rider's envelope by %.2f within %.1f s", excess,
                      options_.excess_horizon);
  } else if (plan.u[slowest_after_response(plan)] >= speed - options_.min_slowing ||
             !brakes_soon(plan)) {
    // The jerk warns of braking: the plan must slow the rider below its present speed and brake
    // at min_braking or more soon after the rider's response. A plan that only eases the
    // throttle (out of one bend into a gentle next one, or back inside the envelope while
    // accelerating in a bend, a curve still seconds away) asks for no braking, however sharp
    // its jerk. A rider holding or gaining speed towards a curve that needs braking now is
    // warned (paper 2.2): the plan held its acceleration through the response, and brakes after
    // it.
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
  // Only a plan that raises the level itself says where the curve it is about ends.
  const bool plan_raised =
      d.level == WarningLevel::kCautionary || d.level == WarningLevel::kImminent;
  if (d.level == WarningLevel::kNone) hold_episode(plan, speed, d);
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
  track_episode(plan, d.level, plan_raised);
  decision_ = std::move(d);
  return decision_;
}

void CurveWarning::hold_episode(const PreviewManoeuvre& plan, double speed,
                                WarningDecision& d) const {
  const bool raised =
      filter_.level() == WarningLevel::kCautionary || filter_.level() == WarningLevel::kImminent;
  if (speed < options_.min_speed) return;  // manoeuvring: NONE, "does not judge"
  const double distance = episode_until_ - plan.s.front();
  const double target = episode_speed_ + options_.min_slowing;
  if (!raised || distance <= 0.0 || speed <= target) return;
  // The deceleration that takes the present speed down to the episode's by the end of its
  // curve, against what the rider does now (the plan's first node is the measured state).
  const double needed = (speed * speed - target * target) / (2.0 * distance);
  if (-plan.a_x.front() >= needed) return;
  d.level = WarningLevel::kCautionary;
  d.reason = format(
      "the curve it was raised for ends %.0f m ahead and the rider is not yet slowing for it "
      "(%.1f m/s^2 needed)",
      distance, needed);
}

void CurveWarning::track_episode(const PreviewManoeuvre& plan, WarningLevel level,
                                 bool plan_raised) {
  if (level != WarningLevel::kCautionary && level != WarningLevel::kImminent) {
    end_episode();
    return;
  }
  // The curve a raised warning is about lies up to where the plan is slowest, at the speed it
  // asks there; while the plans raise it, up to the farthest such point (an S-bend's second
  // half) and down to the lowest such speed. A level only held (the episode, the hold time) does
  // not move it on: else a rider who never slows would be warned for every bend after as one.
  if (!plan_raised) return;
  // Past the curve it was about, a warning the plans go on raising is about the next one.
  if (plan.s.front() > episode_until_) end_episode();
  const std::size_t slowest = slowest_after_response(plan);
  episode_until_ = std::max(episode_until_, plan.s[slowest]);
  episode_speed_ = std::min(episode_speed_, plan.u[slowest]);
}

void CurveWarning::end_episode() {
  episode_until_ = -std::numeric_limits<double>::infinity();
  episode_speed_ = std::numeric_limits<double>::infinity();
}

const WarningDecision& CurveWarning::unavailable(const std::string& reason) {
  filter_.set_unavailable();
  end_episode();
  decision_ = WarningDecision{};
  decision_.level = WarningLevel::kUnavailable;
  decision_.reason = reason;
  return decision_;
}

}  // namespace aras::cw
