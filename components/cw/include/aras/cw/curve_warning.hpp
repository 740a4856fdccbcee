// The warning logic of paper 2.2: the rider is faster than the safe-optimal preview when the
// plan's first values of longitudinal jerk turn sharply negative. The initial jerk is the risk
// measure of the shared warning-level filter (thresholds for CAUTIONARY and IMMINENT, hysteresis
// and hold time against chattering); a plan that must leave the rider's envelope is IMMINENT
// whatever its jerk. A rider already slowing as the plan does sees a gentle initial jerk, so gets
// no warning.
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
  // A plan that must leave the rider's envelope by more than this (envelope units) within the
  // jerk window's horizon is IMMINENT whatever its jerk [-] > 0.
  double imminent_excess = 0.05;
  double excess_horizon = 3.0;       // how far ahead the excess is looked for [s] > 0
  double recommendation_time = 0.5;  // recommended acceleration: plan a_x this far ahead [s]
  double full_risk_jerk = -8.0;      // initial jerk of a 100 % risk index [m/s^3] < imminent
  double unavailable_after = 1.0;    // failed plans for this long make the warning UNAVAILABLE [s]
};

struct WarningDecision {
  WarningLevel level = WarningLevel::kNone;
  double initial_jerk = 0.0;        // mean j_x over the jerk window [m/s^3]
  double risk_index = 0.0;          // 0..100 [%]
  double distance_to_curve = -1.0;  // to the next curve start, 0 inside one, -1 none ahead [m]
  double time_to_curve = -1.0;      // at the current speed, -1 none ahead [s]
  double recommended_accel = 0.0;   // plan a_x after recommendation_time [m/s^2]
  std::string reason;               // what set the level [-]
};

// Initial jerk of a plan: mean of j_x over its first `window` seconds (the first node for 0).
double initial_jerk(const PreviewManoeuvre& plan, double window);

class CurveWarning {
 public:
  explicit CurveWarning(const WarningOptions& options);

  // One plan on its own: its level straight from the thresholds, no history (for one-shot
  // tools). The distance to the next curve is the road ahead's: the digital road alone decides
  // what counts as a curve.
  WarningDecision assess(const PreviewManoeuvre& plan, double speed, const RoadAhead& road) const;

  // One plan of a sequence at monotonic time `now`: assess() plus hysteresis, hold time,
  // one-step escalation and holding the level through failed or degraded plans.
  const WarningDecision& update(double now, const PreviewManoeuvre& plan, double speed,
                                const RoadAhead& road);
  // Inputs stale or invalid: UNAVAILABLE until the next update with a plan.
  const WarningDecision& unavailable(const std::string& reason);

  const WarningDecision& decision() const { return decision_; }
  const WarningOptions& options() const { return options_; }

 private:
  WarningLevel proposal(double jerk, double excess, WarningLevel current) const;

  WarningOptions options_;
  warning::LevelFilter filter_;
  WarningDecision decision_;
};

}  // namespace aras::cw
