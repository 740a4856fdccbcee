// Riding a synthetic road in steps of the planning period: the rider either holds an
// acceleration or does what the current preview manoeuvre says. Used by the warning tests and
// the benchmark to replay an approach exactly as the node plans it (warm-started, in order).
#pragma once

#include <algorithm>
#include <functional>
#include <vector>

#include "aras/cw/curve_warning.hpp"
#include "aras/cw/preview_planner.hpp"
#include "synthetic_road.hpp"

namespace aras::cw::testing {

struct ApproachStep {
  double time = 0.0;  // since the approach started [s]
  double s = 0.0;     // [m]
  VehicleState state;
  PreviewManoeuvre plan;
  WarningDecision warning;
};

enum class Rider {
  kHoldsAcceleration,  // keeps the initial acceleration (0: constant speed)
  // Slows as the preview asks: along the lane, at the hardest constant deceleration that the
  // plan's speeds (from its response time on) ask of it, holding its speed when they ask for
  // none lower; a rider already slowing enough, as the paper's rider who has seen the curve. A plan
  // without a response time (the paper's preview) is followed whole, across the lane as it goes.
  kFollowsPreview,
};

// Plans every `period` from s_start until s_end; `switch_to_preview` (if set) decides, from the
// step just planned, when a kHoldsAcceleration rider starts following the preview instead.
inline std::vector<ApproachStep> ride(
    PreviewPlanner& planner, CurveWarning& warning, const SyntheticRoad& road, double s_start,
    double s_end, double speed, double accel, Rider rider, double period = 0.1,
    const std::function<bool(const ApproachStep&)>& switch_to_preview = nullptr) {
  std::vector<ApproachStep> steps;
  const vehicle::VehicleParameters vehicle;
  double s = s_start;
  double time = 0.0;
  VehicleState state;
  state.speed = speed;
  state.accel_x = accel;
  bool on_plan = false;  // the state came from the last plan, lateral motion included
  while (s < s_end) {
    if (!on_plan) {
      // Holding the lane centre: yaw and roll of a steady turn on the lane's curvature.
      const double kappa = road.followed_curvature(s, state.speed);
      state.yaw_rate = state.speed * kappa;
      state.yaw_accel = state.roll_rate = state.offset = state.heading = 0.0;
      state.roll = steady_turn_roll(vehicle, state.speed, state.yaw_rate);
    }
    const RoadAhead ahead = road.ahead(s);
    ApproachStep step;
    step.time = time;
    step.s = s;
    step.state = state;
    step.plan = planner.plan(state, ahead);
    step.warning = warning.update(time, step.plan, state.speed, ahead);
    steps.push_back(step);
    if (switch_to_preview && rider == Rider::kHoldsAcceleration && switch_to_preview(step)) {
      rider = Rider::kFollowsPreview;
    }

    const bool follows = rider == Rider::kFollowsPreview && step.plan.status != PlanStatus::kFailed;
    on_plan = follows && step.plan.response_time <= 0.0;
    if (follows && !on_plan) {
      // The hardest constant deceleration that the plan's speeds from its response on ask.
      const auto& p = step.plan;
      double braking = 0.0;
      for (std::size_t k = 1; k < p.size(); ++k) {
        const double distance = p.s[k] - p.s.front();
        if (p.t[k] < p.response_time || p.u[k] >= state.speed || distance <= 0.0) continue;
        braking =
            std::max(braking, (state.speed * state.speed - p.u[k] * p.u[k]) / (2.0 * distance));
      }
      state.accel_x = -braking;
    }
    if (on_plan) {
      // Where the plan is `period` from now: its whole state, the path across the lane too.
      const auto& p = step.plan;
      std::size_t i = 1;
      while (i + 1 < p.size() && p.t[i] < period) ++i;
      const double f = (period - p.t[i - 1]) / (p.t[i] - p.t[i - 1]);
      auto at = [&](const std::vector<double>& v) { return v[i - 1] + f * (v[i] - v[i - 1]); };
      s = at(p.s);
      state.speed = at(p.u);
      state.accel_x = at(p.a_x);
      state.yaw_rate = at(p.omega_psi);
      state.yaw_accel = at(p.a_psi);
      state.roll = at(p.phi);
      state.roll_rate = at(p.omega_phi);
      state.offset = at(p.n);
      state.heading = at(p.alpha);
    } else {
      s += state.speed * period + 0.5 * state.accel_x * period * period;
      state.speed = std::max(0.5, state.speed + state.accel_x * period);
    }
    time += period;
  }
  return steps;
}

}  // namespace aras::cw::testing
