// The warning logic of paper 2.2: when the rider goes faster than the preview manoeuvre allows,
// the plan's first seconds of longitudinal jerk after the rider's response (the delayed-response
// preview, PlannerOptions::response_time) turn sharply negative. The initial jerk is the risk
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

#include <limits>
#include <string>

#include "aras/cw/types.hpp"
#include "aras/warning/level_filter.hpp"

namespace aras::cw {

// The curve warning speaks the levels every ARAS function shares.
using warning::WarningLevel;

struct WarningOptions {
  // Initial jerk = mean j_x over this long from the plan's response time: the jerk the rider is
  // asked for once it has reacted [s] >= 0.
  double jerk_window = 0.3;
  double cautionary_jerk = -3.0;  // initial jerk at or below: CAUTIONARY [m/s^3] < 0
  double imminent_jerk = -5.0;    // initial jerk at or below: IMMINENT [m/s^3] < cautionary
  double hysteresis = 1.0;        // a level clears this far above its threshold [m/s^3] > 0
  double hold_time = 0.5;         // a raised level lasts at least this long [s] >= 0
  // A plan whose envelope excess must grow by more than this (envelope units) over the state's
  // held to the plan's response time, between excess_recovery_time and excess_horizon after it,
  // is IMMINENT [-] > 0.
  double imminent_excess = 0.05;
  // The plan's first seconds after the response are its way out of the state [s] >= 0.
  double excess_recovery_time = 0.5;
  double excess_horizon = 3.0;  // how far after the response the excess is looked for [s]
  // A plan whose adherence excess (in the ellipse's squared norm: 0.02 is 1 % past the limit) must
  // grow by more than this anywhere past the recovery time is IMMINENT: it cannot stay inside the
  // friction ellipse [-] > 0.
  double imminent_adherence = 0.02;
  // The same for the lane: a plan that must go this far past its limits (the margin kept clear of
  // the lane's border included) is IMMINENT [m] > 0.
  double imminent_lane_excess = 0.1;
  // Recommended acceleration: plan a_x this long after the plan's response time [s].
  double recommendation_time = 0.5;
  // The jerk warns only when the plan slows the rider below its present speed by more than
  // min_slowing after the response time, braking at least min_braking by recommendation_time
  // after it (later by the time a held acceleration takes to close at the cautionary jerk): a
  // plan that only eases the throttle asks for no braking [m/s], [m/s^2] >= 0.
  double min_slowing = 0.5;
  double min_braking = 0.5;
  double full_risk_jerk = -8.0;    // initial jerk of a 100 % risk index [m/s^3] < imminent
  double unavailable_after = 1.0;  // no converged plan for this long: UNAVAILABLE [s] >= 0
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

// Initial jerk of a plan: mean of j_x over `window` seconds from its response time, the rider's
// first action (at the response time itself for 0) [m/s^3].
double initial_jerk(const PreviewManoeuvre& plan, double window);

// The node of the plan's lowest speed from its response time on (the last of equals), for a
// plan of at least one node [-].
std::size_t slowest_after_response(const PreviewManoeuvre& plan);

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
  // The plan brakes at min_braking or more soon after its response (see the definition).
  bool brakes_soon(const PreviewManoeuvre& plan) const;
  // One warning per curve: a raised warning that the plan alone would clear stays CAUTIONARY
  // while the curve it was raised for is ahead and the rider is neither down to the speed its
  // plans asked there nor slowing enough to be by its end.
  void hold_episode(const PreviewManoeuvre& plan, double speed, WarningDecision& d) const;
  // Where the raised warning's curve ends and the speed asked there, from the decision made and
  // whether the plan raised the level itself.
  void track_episode(const PreviewManoeuvre& plan, WarningLevel level, bool plan_raised);
  void end_episode();

  WarningOptions options_;
  double comfortable_braking_;  // [m/s^2]
  warning::LevelFilter filter_;
  WarningDecision decision_;
  // The last converged plan: when, and the stretch of lane it covered.
  double last_good_at_ = -1.0;                          // [s], -1 none yet
  double last_good_start_ = 0.0, last_good_end_ = 0.0;  // [m]
  // The raised warning's curve lies up to here, the farthest slowest point of the plans since it
  // was raised, -inf with none raised [m]; the lowest speed they asked there, inf none [m/s].
  double episode_until_ = -std::numeric_limits<double>::infinity();
  double episode_speed_ = std::numeric_limits<double>::infinity();
};

}  // namespace aras::cw
