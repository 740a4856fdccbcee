#include "aras/cw/curve_warning_function.hpp"

#include <algorithm>

#include "aras/runtime/clock.hpp"

namespace aras::cw {

using runtime::HealthState;

namespace {

// Why the inputs cannot be planned on, empty when they can; sets `dropped` for a malformed road.
std::string unusable(const StateInput& state, const RoadInput& road, bool& dropped) {
  if (!state.freshness.fresh) return "aras/state/vehicle: " + state.freshness.reason;
  if (!road.freshness.fresh) return "aras/road/ahead: " + road.freshness.reason;
  if (!state.valid) return "aras/state/vehicle: fusion reports an invalid state";
  if (!road.valid) return "aras/road/ahead: off the map";
  const RoadAhead& ahead = road.ahead;
  const std::size_t samples = ahead.kappa.size();
  if (samples < 2 || ahead.b_left.size() != samples || ahead.b_right.size() != samples ||
      !(ahead.spacing > 0.0)) {
    dropped = true;
    return "aras/road/ahead: inconsistent sample arrays or spacing";
  }
  return "";
}

}  // namespace

CurveWarningFunction::CurveWarningFunction(const CwOptions& options, SolveBudget budget)
    : planner_(options.planner, options.vehicle, options.rider, options.friction),
      warning_(options.warning) {
  if (budget == SolveBudget::kUntimed) {
    planner_.remove_time_caps();
  } else {
    // A solve may use most of a planning period, never more than configured.
    planner_.set_max_solve_time(
        std::min(options.planner.max_solve_time, 0.8 * (1.0 / options.plan_rate)));
  }
}

StepOutput CurveWarningFunction::step(double now, const StateInput& state, const RoadInput& road) {
  StepOutput out;
  const std::string why = unusable(state, road, out.dropped);
  if (!why.empty()) {
    out.warning = warning_.unavailable(why);
    out.health = {HealthState::kDegraded, why};
    return out;
  }

  const double speed = state.state.speed;
  if (ridden_stamp_ != 0 && state.stamp_ns > ridden_stamp_) {
    ridden_ += speed * runtime::ns_to_s(static_cast<std::int64_t>(state.stamp_ns - ridden_stamp_));
  }
  ridden_stamp_ = state.stamp_ns;
  road_ = road.ahead;
  road_.s = ridden_;
  road_.offset = 0.0;
  // The road ahead was matched from the state of its stamp; the vehicle has moved on since (by at
  // most half the road ahead, so that enough is left to plan on).
  if (road.stamp_ns != 0 && state.stamp_ns > road.stamp_ns) {
    road_.offset = std::clamp(
        speed * runtime::ns_to_s(static_cast<std::int64_t>(state.stamp_ns - road.stamp_ns)), 0.0,
        0.5 * road_.length());
    if (road_.distance_to_next_curve > 0.0) {
      road_.distance_to_next_curve = std::max(0.0, road_.distance_to_next_curve - road_.offset);
    }
  }

  const PreviewManoeuvre& plan = planner_.plan(state.state, road_);
  out.plan = &plan;
  out.warning = warning_.update(now, plan, speed, road_);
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

}  // namespace aras::cw
