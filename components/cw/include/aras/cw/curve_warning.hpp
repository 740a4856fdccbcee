// The warning logic of paper 2.2: when the rider goes faster than the preview manoeuvre allows,
// the plan's first seconds of longitudinal jerk turn sharply negative. The initial jerk is the risk
// measure of the shared warning-level filter (thresholds for CAUTIONARY and IMMINENT, hysteresis
// and hold time against chattering). The warning is about what the rider must change, never about
// where the rider already is: a rider already braking enough sees a positive initial jerk and no
// warning, and a plan that must leave the rider's envelope or the tyres' adherence is IMMINENT
// only for what it must add to the measured state, not for the state itself. A curve warning
// needs a curve: with none inside the plan's horizon it says NONE, with the reason when the rider
// is past the envelope on a straight.
//
// A plan that is only the last converged one shifted (the solver overran or failed) is judged by
// the speeds it asked for ahead against the rider's current speed, may raise the level but not
// lower it, and ages out: UNAVAILABLE once no plan has converged for unavailable_after, or once the
// vehicle has ridden past stale_plan_fraction of the last converged plan.
#pragma once

#include <string>

#include "aras/cw/types.hpp"
#include "aras/warning/level_filter.hpp"

namespace aras::cw {

// The curve warning speaks the levels every ARAS function shares.
using warning::WarningLevel;

struct WarningOptions {
  double jerk_window = 0.3;       // initial jerk = mean j_x over the plan's first [s] >= 0
  double cautionary_jerk = -3.0;  // initial jerk at or below: CAUTIONARY [m/s^3] < 0
  double imminent_jerk = -5.0;    // initial jerk at or below: IMMINENT [m/s^3] < cautionary
  double hysteresis = 1.0;        // a level clears this far above its threshold [m/s^3] > 0
  double hold_time = 0.5;         // a raised level lasts at least this long [s] >= 0
  // A plan whose envelope excess must grow by more than this (envelope units) over the measured
  // state's, between excess_recovery_time and excess_horizon into the plan, is IMMINENT [-] > 0.
  double imminent_excess = 0.05;
  double excess_recovery_time = 0.5;  // the plan's first seconds are its way out of the state [s]
  double excess_horizon = 3.0;        // how far ahead the excess is looked for [s] > recovery
  // A plan whose adherence excess (in the ellipse's squared norm: 0.02 is 1 % past the limit) must
  // grow by more than this anywhere past the recovery time is IMMINENT: it cannot stay inside the
  // friction ellipse [-] > 0.
  double imminent_adherence = 0.02;
  // The same for the lane: a plan that must go this far past its limits (the margin kept clear of
  // the lane's border included) is IMMINENT [m] > 0.
  double imminent_lane_excess = 0.1;
  double recommendation_time = 0.5;  // recommended acceleration: plan a_x this far ahead [s]
  double full_risk_jerk = -8.0;      // initial jerk of a 100 % risk index [m/s^3] < imminent
  double unavailable_after = 1.0;    // no converged plan for this long: UNAVAILABLE [s] >= 0
  // Once the vehicle is this far along the last converged plan (fraction of its length), a
  // shifted copy of it is no plan: UNAVAILABLE [-] in (0, 1].
  double stale_plan_fraction = 0.5;
  // Judging a shifted plan: the hardest constant deceleration that takes the current speed down
  // to the plan's speed at one of its nodes at least stale_lookahead_time of travel ahead, as a
  // fraction of the rider's comfortable braking, gives CAUTIONARY and IMMINENT. On converged plans
  // of constant-speed approaches it reaches 0.6 where the initial jerk gives CAUTIONARY and 0.75
  // where it gives IMMINENT [-], [s].
  double stale_cautionary_braking = 0.6;
  double stale_imminent_braking = 0.75;  // > stale_cautionary_braking
  double stale_lookahead_time = 0.5;
  // Below this speed a motorcycle is manoeuvring, not cornering: NONE with the reason [m/s] >= 0.
  double min_speed = 3.0;
};

struct WarningDecision {
  WarningLevel level = WarningLevel::kNone;
  double initial_jerk = 0.0;        // mean j_x over the jerk window [m/s^3]
  double risk_index = 0.0;          // 0..100 [%]
  double distance_to_curve = -1.0;  // to the next curve start, 0 inside one, -1 none ahead [m]
  double time_to_curve = -1.0;      // at the current speed, -1 none ahead [s]
  double recommended_accel = 0.0;   // plan a_x after recommendation_time [m/s^2]
  // What set the level; for NONE, why nothing is judged when that is the case (too slow, no
  // curve, a degraded plan) [-].
  std::string reason;
};

// Initial jerk of a plan: mean of j_x over its first `window` seconds (the first node for 0).
double initial_jerk(const PreviewManoeuvre& plan, double window);

class CurveWarning {
 public:
  // `comfortable_braking` is the rider's (RiderProfile::ax_brake_max) [m/s^2] > 0.
  CurveWarning(const WarningOptions& options, double comfortable_braking);

  // One plan on its own: its level straight from the thresholds, no history (for one-shot
  // tools). The distance to the next curve is the road ahead's: the digital road alone decides
  // what counts as a curve.
  WarningDecision assess(const PreviewManoeuvre& plan, double speed, const RoadAhead& road) const;

  // One plan of a sequence at monotonic time `now`: assess() plus hysteresis, hold time,
  // one-step escalation, judging degraded plans and ageing them out.
  const WarningDecision& update(double now, const PreviewManoeuvre& plan, double speed,
                                const RoadAhead& road);
  // Inputs stale or invalid, or no plan to judge: UNAVAILABLE until the next update with a plan.
  const WarningDecision& unavailable(const std::string& reason);

  const WarningDecision& decision() const { return decision_; }
  const WarningOptions& options() const { return options_; }

 private:
  // The level a plan calls for before hysteresis and hold, with `current` as the held level.
  WarningDecision judge(const PreviewManoeuvre& plan, double speed, const RoadAhead& road,
                        WarningLevel current) const;

  WarningOptions options_;
  double comfortable_braking_;  // [m/s^2]
  warning::LevelFilter filter_;
  WarningDecision decision_;
  // The last converged plan: when, and the stretch of lane it covered.
  double last_good_at_ = -1.0;                          // [s], -1 none yet
  double last_good_start_ = 0.0, last_good_end_ = 0.0;  // [m]
};

}  // namespace aras::cw
