#include "aras/cw/curve_warning_function.hpp"

#include <algorithm>
#include <cstddef>
#include <utility>

#include "aras/runtime/clock.hpp"

namespace aras::cw {

using runtime::HealthState;

namespace {

// Why the inputs cannot be planned on, empty when they can; sets `dropped` for a malformed road.
std::string unusable(const StateInput& state, const RoadInput& road, bool& dropped) {
  if (!state.freshness.fresh) return "aras/state/vehicle: " + state.freshness.reason;
  if (!road.freshness.fresh) return "aras/road/ahead: " + road.freshness.reason;
  if (!state.valid) return "aras/state/vehicle: fusion reports an invalid state";
  if (!road.valid) return "aras/road/ahead: invalid (off the map or no vehicle state)";
  const RoadAhead& ahead = road.ahead;
  const std::size_t samples = ahead.kappa.size();
  if (samples < 2 || ahead.b_left.size() != samples || ahead.b_right.size() != samples ||
      !(ahead.spacing > 0.0)) {
    dropped = true;
    return "aras/road/ahead: inconsistent sample arrays or spacing";
  }
  return "";
}

// `from` from arc length `s` on, as a degraded plan starting there (times from there).
void move_plan(const PreviewManoeuvre& from, double s, PreviewManoeuvre& to) {
  to.status = PlanStatus::kDegraded;
  to.failure = "the solve overran the planning period";
  std::size_t first = 0;
  while (first + 2 < from.size() && from.s[first + 1] <= s) ++first;
  const std::size_t count = from.size() - first;
  to.resize(count);  // within the capacity of a full plan: no allocation
  const auto source = from.series();
  const auto target = to.series();
  for (std::size_t i = 0; i < PreviewManoeuvre::kSeries; ++i) {
    std::copy(source[i]->begin() + static_cast<std::ptrdiff_t>(first), source[i]->end(),
              target[i]->begin());
  }
  const double t0 = to.t[0];
  for (double& t : to.t) t -= t0;
  to.response_time = std::max(0.0, from.response_time - t0);  // what is left of the hold
  to.s[0] = std::max(to.s[0], std::min(s, to.s[1]));
}

}  // namespace

CurveWarningFunction::CurveWarningFunction(const CwOptions& options, SolveBudget budget)
    : planner_(options.planner, options.vehicle, options.rider, options.friction),
      warning_(options.warning, options.rider.ax_brake_max) {
  if (budget == SolveBudget::kUntimed) {
    planner_.remove_time_caps();
  } else {
    // A solve may use most of a planning period, never more than configured.
    planner_.set_max_solve_time(
        std::min(options.planner.max_solve_time, 0.8 * (1.0 / options.plan_rate)));
  }
  last_plan_.resize(static_cast<std::size_t>(options.planner.nodes));
  moved_plan_.resize(static_cast<std::size_t>(options.planner.nodes));
  last_plan_.status = PlanStatus::kFailed;
}

StepOutput CurveWarningFunction::step(double now, const StateInput& state, const RoadInput& road) {
  StepOutput out;
  if (!prepare(state, road, out)) return out;
  plan();
  return finish(now, state, road);
}

double CurveWarningFunction::ride_to(const StateInput& state) {
  if (ridden_stamp_ != 0 && state.stamp_ns > ridden_stamp_) {
    ridden_ += state.state.speed *
               runtime::ns_to_s(static_cast<std::int64_t>(state.stamp_ns - ridden_stamp_));
  }
  ridden_stamp_ = std::max(ridden_stamp_, state.stamp_ns);
  return ridden_;
}

void CurveWarningFunction::place_road(const StateInput& state, const RoadInput& road, double s,
                                      RoadAhead& ahead) {
  ahead.s = s;
  ahead.offset = 0.0;
  ahead.spacing = road.ahead.spacing;
  ahead.distance_to_next_curve = road.ahead.distance_to_next_curve;
  // The road ahead was matched from the state of its stamp; the vehicle has moved on since (by at
  // most half the road ahead, so that enough is left to plan on).
  if (road.stamp_ns != 0 && state.stamp_ns > road.stamp_ns) {
    const double travelled =
        state.state.speed *
        runtime::ns_to_s(static_cast<std::int64_t>(state.stamp_ns - road.stamp_ns));
    ahead.offset = std::clamp(travelled, 0.0, 0.5 * road.ahead.length());
    if (ahead.distance_to_next_curve > 0.0) {
      ahead.distance_to_next_curve = std::max(0.0, ahead.distance_to_next_curve - ahead.offset);
    }
  }
}

bool CurveWarningFunction::prepare(const StateInput& state, const RoadInput& road,
                                   StepOutput& out) {
  out = StepOutput{};
  const std::string why = unusable(state, road, out.dropped);
  if (!why.empty()) {
    out.warning = warning_.unavailable(why);
    out.health = {HealthState::kDegraded, why};
    return false;
  }
  // Copy-assigned: the samples reuse road_'s capacity, no allocation per plan.
  road_.kappa = road.ahead.kappa;
  road_.b_left = road.ahead.b_left;
  road_.b_right = road.ahead.b_right;
  place_road(state, road, ride_to(state), road_);
  state_ = state.state;
  return true;
}

void CurveWarningFunction::plan() { plan_ = &planner_.plan(state_, road_); }

StepOutput CurveWarningFunction::finish(double now, const StateInput& state,
                                        const RoadInput& road) {
  StepOutput out;
  const PreviewManoeuvre& plan = *plan_;
  out.plan = &plan;
  if (plan.status != PlanStatus::kFailed) last_plan_ = plan;  // same size: no allocation
  // An input lost while the solve ran: the plan judges the moment it started from, not now.
  bool dropped = false;  // counted when the next step prepares on it
  if (const std::string why = unusable(state, road, dropped); !why.empty()) {
    out.warning = warning_.unavailable(why);
    out.health = {HealthState::kDegraded, why};
    return out;
  }
  out.warning = warning_.update(now, plan, state_.speed, road_);
  switch (plan.status) {
    case PlanStatus::kOk:
      out.health = {HealthState::kOk, ""};
      break;
    case PlanStatus::kDegraded:
      out.health = {HealthState::kDegraded, "solver overran or failed: last plan shifted"};
      break;
    case PlanStatus::kFailed:
      out.health = {HealthState::kDegraded, "no valid preview manoeuvre"};
      break;
  }
  return out;
}

StepOutput CurveWarningFunction::overrun(double now, const StateInput& state,
                                         const RoadInput& road) {
  StepOutput out;
  const std::string why = unusable(state, road, out.dropped);
  if (!why.empty()) {
    out.warning = warning_.unavailable(why);
    out.health = {HealthState::kDegraded, why};
    return out;
  }
  const double s = ride_to(state);
  if (last_plan_.status == PlanStatus::kFailed) {
    out.warning = warning_.update(now, last_plan_, state.state.speed, road_);
  } else {
    move_plan(last_plan_, s, moved_plan_);
    place_road(state, road, s, overrun_road_);
    out.warning = warning_.update(now, moved_plan_, state.state.speed, overrun_road_);
  }
  out.health = {HealthState::kDegraded, "planning overran its period: judged on the last plan"};
  return out;
}

}  // namespace aras::cw
