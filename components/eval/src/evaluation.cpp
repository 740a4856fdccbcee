#include "aras/eval/evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "aras/runtime/statistics.hpp"

namespace aras::eval {

namespace {

bool raised(WarningLevel level) {
  return level == WarningLevel::kCautionary || level == WarningLevel::kImminent;
}

// The speed at `at` of a rider at `distance` carrying on as it is: speed u and, when slowing,
// its deceleration a_x (a rider speeding up is taken as holding its speed: the definitions are
// for a rider holding it, and a rider already slowing is not to be warned for what it does).
double carrying_on(double distance, double u, double a_x, double at) {
  return std::sqrt(std::max(0.0, u * u + 2.0 * std::min(0.0, a_x) * std::max(0.0, at - distance)));
}

// The largest u^2 |kappa| / ay_max over what of `c` lies at or beyond `distance`, for a rider
// there carrying on as it is [-].
double demand(const RiddenCurve& c, double distance, double u, double a_x, double ay_max) {
  double most = 0.0;
  for (const CurvePoint& p : c.points) {
    if (p.distance < distance) continue;
    const double v = carrying_on(distance, u, a_x, p.distance);
    most = std::max(most, v * v * std::abs(p.curvature) / ay_max);
  }
  return most;
}

// What a curve-warning onset is about: of the curves not yet left behind that the rider enters
// within the warning window, the first it would ride beyond the envelope carrying on as at the
// onset; else the first that asks more of it than a false alarm's share; else the one it is in
// or the next; -1 when no curve is that near. `demand_of` gets that curve's demand.
int curve_warned_about(const std::vector<RiddenCurve>& curves, const WarningEpisode& w, double u,
                       double a_x, const EvalOptions& options, double& demand_of) {
  int first = -1, tolerated = -1;
  double first_demand = 0.0, tolerated_demand = 0.0;
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const RiddenCurve& c = curves[i];
    if (c.end < w.onset_distance) continue;
    if (c.entry_time - w.onset > options.truth.warn_window) break;
    const double d = demand(c, w.onset_distance, u, a_x, options.rider.ay_max);
    if (d > options.truth.envelope_limit) {
      demand_of = d;
      return static_cast<int>(i);
    }
    if (first < 0) {
      first = static_cast<int>(i);
      first_demand = d;
    }
    if (tolerated < 0 && d > options.truth.false_alarm_use) {
      tolerated = static_cast<int>(i);
      tolerated_demand = d;
    }
  }
  demand_of = tolerated >= 0 ? tolerated_demand : first_demand;
  return tolerated >= 0 ? tolerated : first;
}

// In time, early or late: where the onset falls before the last comfortable braking point.
Verdict timing(double lead, const TruthOptions& truth) {
  return lead < truth.reaction_time ? Verdict::kLate
         : lead > truth.max_lead    ? Verdict::kEarly
                                    : Verdict::kInTime;
}

void judge_episode(const Ride& ride, const EvalOptions& options, RideEvaluation& e,
                   WarningEpisode& w) {
  const TruthOptions& truth = options.truth;
  const double lateral_limit = truth.envelope_limit * options.rider.ay_max;
  double u = 0.0, a_x = 0.0;
  if (!interpolate(ride.truth, &TruthSample::distance, w.onset, w.onset_distance) ||
      !interpolate(ride.truth, &TruthSample::speed, w.onset, u) ||
      !interpolate(ride.truth, &TruthSample::accel_x, w.onset, a_x))
    return;
  w.curve = curve_warned_about(e.curves, w, u, a_x, options, w.demand);
  // The truth ends within the warning window: a curve it warned about may lie beyond it.
  const bool seen_through = ride.truth.back().time - w.onset >= truth.warn_window;
  if (w.curve < 0) {
    w.demand = -1.0;
    w.need = seen_through ? Need::kNotNeeded : Need::kNotJudged;
    w.verdict = seen_through ? Verdict::kFalse : Verdict::kNotJudged;
    return;
  }
  RiddenCurve& c = e.curves[static_cast<std::size_t>(w.curve)];
  const bool repeat = c.warnings++ > 0;
  w.lead_time = std::max(0.0, c.entry_time - w.onset);
  w.projected_speed = carrying_on(w.onset_distance, u, a_x, std::max(c.apex, w.onset_distance));
  if (const auto point = last_comfortable_braking_point(c.points, w.onset_distance, u,
                                                        lateral_limit, truth.comfortable_braking)) {
    w.braking_point = *point;
    w.braking_point_lead = (*point - w.onset_distance) / std::max(u, 0.1);
  }
  const bool needed = w.demand > truth.envelope_limit;
  w.need = needed ? Need::kNeeded : seen_through ? Need::kNotNeeded : Need::kNotJudged;
  w.verdict = repeat                             ? Verdict::kRepeat
              : needed                           ? timing(w.braking_point_lead, truth)
              : w.demand > truth.false_alarm_use ? Verdict::kTolerated
              : seen_through                     ? Verdict::kFalse
                                                 : Verdict::kNotJudged;
  if (repeat) return;
  c.needed = c.needed || needed;
  c.lead = w.braking_point_lead;
  c.verdict = w.verdict;
}

// When the rider, at the speed it had, first stood at or past the curve's last comfortable
// braking point: from then on, holding that speed, no comfortable braking keeps it inside the
// envelope. A rider slowing comfortably enough never does.
void find_braking_point_passed(const std::vector<TruthSample>& truth, const EvalOptions& options,
                               RiddenCurve& c) {
  const double lateral_limit = options.truth.envelope_limit * options.rider.ay_max;
  const auto from =
      std::lower_bound(truth.begin(), truth.end(), c.entry_time - options.truth.warn_window,
                       [](const TruthSample& t, double time) { return t.time < time; });
  for (auto t = from; t != truth.end() && t->distance <= c.end; ++t) {
    const auto point = last_comfortable_braking_point(
        c.points, t->distance, t->speed, lateral_limit, options.truth.comfortable_braking);
    if (point && t->distance >= *point) {
      c.braking_time = t->time;
      c.braking_point = t->distance;
      return;
    }
  }
}

void judge(const Ride& ride, const EvalOptions& options, RideEvaluation& e) {
  for (RiddenCurve& c : e.curves) find_braking_point_passed(ride.truth, options, c);
  for (WarningEpisode& w : e.episodes)
    if (w.function == ArasFunction::kCurveWarning) judge_episode(ride, options, e, w);
  for (RiddenCurve& c : e.curves) {
    c.needed = c.needed || c.braking_time >= 0.0;
    if (c.warnings == 0) c.verdict = c.needed ? Verdict::kMissed : Verdict::kNone;
    c.missed = c.needed && c.verdict != Verdict::kInTime && c.verdict != Verdict::kEarly;
  }
}

}  // namespace

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOk:
      return "ok";
    case PlanStatus::kDegraded:
      return "degraded";
    case PlanStatus::kFailed:
      break;
  }
  return "failed";
}

const char* to_string(Need need) {
  switch (need) {
    case Need::kNeeded:
      return "needed";
    case Need::kNotNeeded:
      return "not needed";
    case Need::kNotJudged:
      break;
  }
  return "not judged";
}

const char* to_string(Verdict verdict) {
  switch (verdict) {
    case Verdict::kInTime:
      return "in time";
    case Verdict::kEarly:
      return "early";
    case Verdict::kLate:
      return "late";
    case Verdict::kMissed:
      return "missed";
    case Verdict::kFalse:
      return "false";
    case Verdict::kTolerated:
      return "tolerated";
    case Verdict::kRepeat:
      return "repeat";
    case Verdict::kNone:
      return "none";
    case Verdict::kNotJudged:
      break;
  }
  return "not judged";
}

std::optional<double> last_comfortable_braking_point(const std::vector<CurvePoint>& curve,
                                                     double from, double speed,
                                                     double lateral_limit, double deceleration) {
  std::optional<double> latest;
  for (const CurvePoint& p : curve) {
    if (p.distance < from || p.curvature == 0.0) continue;
    const double allowed_squared = lateral_limit / std::abs(p.curvature);  // [m^2/s^2]
    if (speed * speed <= allowed_squared) continue;
    // Braking from b reaches p at allowed speed: speed^2 - 2 deceleration (p - b) = allowed^2.
    const double b = p.distance - (speed * speed - allowed_squared) / (2.0 * deceleration);
    if (!latest || b < *latest) latest = b;
  }
  return latest;
}

VerdictCounts verdict_counts(const RideEvaluation& evaluation) {
  VerdictCounts n;
  for (const WarningEpisode& w : evaluation.episodes) {
    if (w.function != ArasFunction::kCurveWarning) continue;
    ++n.warnings;
    n.in_time += w.verdict == Verdict::kInTime;
    n.early += w.verdict == Verdict::kEarly;
    n.late += w.verdict == Verdict::kLate;
    n.false_alarms += w.verdict == Verdict::kFalse;
    n.tolerated += w.verdict == Verdict::kTolerated;
    n.repeats += w.verdict == Verdict::kRepeat;
    n.not_judged += w.verdict == Verdict::kNotJudged;
  }
  for (const RiddenCurve& c : evaluation.curves) {
    n.needed += c.needed;
    n.missed += c.missed;
  }
  return n;
}

std::string Ride::setup() const {
  const auto it = metadata.find("hmi_setup");
  return it == metadata.end() || it->second.empty() ? "unknown" : it->second;
}

std::vector<WarningEpisode> warning_episodes(const std::vector<WarningSample>& samples,
                                             ArasFunction function) {
  std::vector<WarningEpisode> episodes;
  bool open = false;
  double last = 0.0;
  for (const WarningSample& s : samples) {
    if (s.function != function) continue;
    last = s.time;
    if (raised(s.level)) {
      if (!open) {
        WarningEpisode w;
        w.function = function;
        w.onset = s.time;
        w.onset_level = w.max_level = s.level;
        w.distance_to_event = s.distance_to_event;
        w.time_to_event = s.time_to_event;
        w.reason = s.reason;
        episodes.push_back(w);
        open = true;
      }
      if (s.level == WarningLevel::kImminent) episodes.back().max_level = s.level;
      episodes.back().end = s.time;
    } else if (open) {
      episodes.back().end = s.time;
      open = false;
    }
  }
  if (open) episodes.back().end = last;
  return episodes;
}

std::vector<RiddenCurve> ridden_curves(const std::vector<TruthSample>& truth,
                                       const EvalOptions& options) {
  std::vector<RiddenCurve> curves;
  int sign = 0;  // of the curve being ridden, 0: none
  const double limit = options.truth.envelope_limit;
  for (const TruthSample& t : truth) {
    const int here = std::abs(t.curvature) < options.truth.curve_curvature ? 0
                     : t.curvature > 0.0                                   ? 1
                                                                           : -1;
    if (here != sign) {
      sign = here;
      if (here != 0) {
        RiddenCurve c;
        c.start = c.apex = t.distance;
        c.entry_time = t.time;
        c.entry_speed = t.speed;
        curves.push_back(c);
      }
    }
    if (here == 0) continue;
    RiddenCurve& c = curves.back();
    c.points.push_back({t.distance, t.curvature});
    c.end = t.distance;
    c.exit_time = t.time;
    if (std::abs(t.curvature) > std::abs(c.peak_curvature)) {
      c.peak_curvature = t.curvature;
      c.apex = t.distance;
    }
    const double a_y = t.speed * t.speed * std::abs(t.curvature);
    c.max_envelope_use =
        std::max(c.max_envelope_use, cw::envelope_use(options.rider, t.accel_x, a_y));
    const double lateral = a_y / options.rider.ay_max;
    c.max_lateral_use = std::max(c.max_lateral_use, lateral);
    c.beyond_envelope = c.beyond_envelope || lateral > limit;
  }
  for (RiddenCurve& c : curves)
    c.envelope_speed = std::sqrt(limit * options.rider.ay_max / std::abs(c.peak_curvature));
  return curves;
}

SolverStatistics solver_statistics(const std::vector<PreviewPlan>& plans) {
  SolverStatistics s;
  s.plans = plans.size();
  if (plans.empty()) return s;
  std::vector<double> times;
  double iterations = 0.0;
  for (const PreviewPlan& p : plans) {
    s.ok += p.status == PlanStatus::kOk;
    s.degraded += p.status == PlanStatus::kDegraded;
    s.failed += p.status == PlanStatus::kFailed;
    times.push_back(p.solve_time);
    iterations += p.iterations;
    s.iterations_max = std::max(s.iterations_max, p.iterations);
  }
  std::vector<double> gaps;
  for (std::size_t i = 1; i < plans.size(); ++i) gaps.push_back(plans[i].time - plans[i - 1].time);
  if (!gaps.empty()) {
    s.period = runtime::percentile(gaps, 0.50);
    for (const PreviewPlan& p : plans) s.over_period += p.solve_time > s.period;
  }
  const double span = plans.back().time - plans.front().time;
  s.rate = span > 0.0 ? static_cast<double>(plans.size() - 1) / span : 0.0;
  for (const double t : times) s.solve_mean += t / static_cast<double>(times.size());
  s.solve_p50 = runtime::percentile(times, 0.50);
  s.solve_p95 = runtime::percentile(times, 0.95);
  s.solve_p99 = runtime::percentile(times, 0.99);
  s.solve_max = *std::max_element(times.begin(), times.end());
  s.iterations_mean = iterations / static_cast<double>(plans.size());
  return s;
}

RideEvaluation evaluate(const Ride& ride, const EvalOptions& options) {
  RideEvaluation e;
  for (std::size_t f = 0; f < hmi::kFunctionCount; ++f) {
    for (const WarningEpisode& w : warning_episodes(ride.warnings, static_cast<ArasFunction>(f)))
      e.episodes.push_back(w);
  }
  std::stable_sort(
      e.episodes.begin(), e.episodes.end(),
      [](const WarningEpisode& a, const WarningEpisode& b) { return a.onset < b.onset; });
  e.solver = solver_statistics(ride.plans);
  if (!ride.motion.empty()) e.duration = ride.motion.back().time - ride.motion.front().time;
  if (!ride.truth.empty()) {
    e.curves = ridden_curves(ride.truth, options);
    judge(ride, options, e);
  }
  return e;
}

std::vector<double> response_onsets(const RideEvaluation& evaluation,
                                    const ResponseOptions& options) {
  std::vector<double> onsets;
  for (const WarningEpisode& w : evaluation.episodes) {
    if (std::find(options.functions.begin(), options.functions.end(), w.function) ==
        options.functions.end())
      continue;
    if (!onsets.empty() && w.onset - onsets.back() < options.min_separation) continue;
    onsets.push_back(w.onset);
  }
  return onsets;
}

std::vector<RiderResponse> rider_responses(const std::vector<Ride>& rides,
                                           const std::vector<RideEvaluation>& evaluations,
                                           const ResponseOptions& options) {
  const auto first = static_cast<long>(std::lround(-options.before / options.step));
  const auto last = static_cast<long>(std::lround(options.after / options.step));
  const std::size_t points = static_cast<std::size_t>(last - first + 1);

  struct Windows {
    std::vector<std::vector<double>> throttle, accel;  // one per event
    std::size_t incomplete = 0;
  };
  std::map<std::string, Windows> by_setup;
  for (std::size_t r = 0; r < rides.size(); ++r) {
    Windows& windows = by_setup[rides[r].setup()];
    for (const double onset : response_onsets(evaluations[r], options)) {
      std::vector<double> throttle(points), accel(points);
      bool covered = true;
      for (std::size_t k = 0; k < points && covered; ++k) {
        const double t = onset + static_cast<double>(first + static_cast<long>(k)) * options.step;
        covered = interpolate(rides[r].rider_inputs, &RiderInputSample::throttle, t, throttle[k]) &&
                  interpolate(rides[r].motion, &MotionSample::accel_x, t, accel[k]);
      }
      if (!covered) {
        ++windows.incomplete;
        continue;
      }
      windows.throttle.push_back(std::move(throttle));
      windows.accel.push_back(std::move(accel));
    }
  }

  const auto mean_std = [points](const std::vector<std::vector<double>>& events,
                                 std::vector<double>& mean, std::vector<double>& std_dev) {
    mean.assign(points, 0.0);
    std_dev.assign(points, 0.0);
    const double n = static_cast<double>(events.size());
    if (events.empty()) return;
    for (std::size_t k = 0; k < points; ++k) {
      for (const auto& e : events) mean[k] += e[k] / n;
      if (events.size() < 2) continue;
      double squares = 0.0;
      for (const auto& e : events) squares += (e[k] - mean[k]) * (e[k] - mean[k]);
      std_dev[k] = std::sqrt(squares / (n - 1.0));
    }
  };

  const std::vector<std::string> known{"off", "acceptance", "effective"};
  std::vector<std::string> order;
  for (const std::string& s : known)
    if (by_setup.count(s) != 0) order.push_back(s);
  for (const auto& [setup, windows] : by_setup)
    if (std::find(known.begin(), known.end(), setup) == known.end()) order.push_back(setup);

  std::vector<RiderResponse> responses;
  for (const std::string& setup : order) {
    const Windows& windows = by_setup[setup];
    RiderResponse r;
    r.setup = setup;
    r.events = windows.throttle.size();
    r.incomplete = windows.incomplete;
    for (std::size_t k = 0; k < points; ++k)
      r.time.push_back(static_cast<double>(first + static_cast<long>(k)) * options.step);
    mean_std(windows.throttle, r.throttle_mean, r.throttle_std);
    mean_std(windows.accel, r.accel_mean, r.accel_std);
    std::size_t after = 0;
    for (std::size_t k = 0; k < points; ++k) {
      if (r.time[k] < options.response_from - 1e-9) continue;
      r.throttle_after += r.throttle_mean[k];
      r.accel_after += r.accel_mean[k];
      ++after;
    }
    if (after > 0) {
      r.throttle_after /= static_cast<double>(after);
      r.accel_after /= static_cast<double>(after);
    }
    responses.push_back(std::move(r));
  }
  return responses;
}

}  // namespace aras::eval
