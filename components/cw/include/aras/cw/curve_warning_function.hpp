// One planning step of the Curve Warning function, as the aras-cw node runs it at its planning
// rate, without DDS: decide whether the inputs can be planned on, place the vehicle on the plan's
// own s axis, move the road ahead to where the vehicle is now, plan the preview manoeuvre, update
// the warning and give the function's health verdict. The node only converts samples to these
// structs and publishes what comes out.
#pragma once

#include <cstdint>
#include <string>

#include "aras/cw/curve_warning.hpp"
#include "aras/cw/options.hpp"
#include "aras/cw/preview_planner.hpp"
#include "aras/cw/types.hpp"
#include "aras/runtime/health.hpp"

namespace aras::cw {

// One subscribed topic as the node runtime judges it.
struct InputFreshness {
  bool fresh = false;  // a sample arrived and the topic is not stale [-]
  std::string reason;  // why it is stale (deadline, start-up timeout, writer lost) [-]
};

// aras/state/vehicle, with the lane coordinates of the road ahead it was matched on.
struct StateInput {
  InputFreshness freshness;
  bool valid = false;          // fusion vouches for the state [-]
  std::uint64_t stamp_ns = 0;  // when the state was valid, the node's clock [ns]
  VehicleState state;          // the plan's initial state: offset and heading from the road
};

// aras/road/ahead as published. The step owns `ahead.s` (the distance ridden) and `ahead.offset`
// (how far the vehicle has moved on since the match): whatever the node puts there is replaced.
struct RoadInput {
  InputFreshness freshness;
  bool valid = false;          // the vehicle is on the map [-]
  std::uint64_t stamp_ns = 0;  // the stamp of the state the road ahead was matched from [ns]
  RoadAhead ahead;
};

struct StepOutput {
  // The plan of this step, nullptr when the inputs allowed none; valid until the next step().
  const PreviewManoeuvre* plan = nullptr;
  WarningDecision warning;
  runtime::HealthReport health;  // the function's verdict for the node's health [-]
  bool dropped = false;          // the road sample was malformed and ignored: count it [-]
};

// How long a solve may take. On the vehicle a plan that is not ready within most of a planning
// period is not a plan; in simulated time (lockstep) a step takes no time at all, and a cap on
// the wall clock would make the result depend on the machine's load.
enum class SolveBudget {
  kWallClock,  // min(planner.max_solve_time, 0.8 planning periods) of wall time
  kUntimed,    // to convergence within planner.max_iterations
};

// A step is prepare() and finish() on the node's loop with plan() between them, which may run on
// another thread (the node's worker): while it runs the loop must not touch the function, except
// through overrun(). step() does the three in a row.
class CurveWarningFunction {
 public:
  explicit CurveWarningFunction(const CwOptions& options,
                                SolveBudget budget = SolveBudget::kWallClock);

  // One step at time `now` (the node's clock) [s] on the latest sample of each input.
  StepOutput step(double now, const StateInput& state, const RoadInput& road);

  // The step's first part: false when the inputs allow no plan, with `out` the step's whole
  // result; true when plan() and then finish() are to follow.
  bool prepare(const StateInput& state, const RoadInput& road, StepOutput& out);
  // The solve on what prepare() took: touches nothing but the planner and the prepared inputs.
  void plan();
  // The step's last part at `now` [s]: the warning and the health verdict of the plan.
  // `state` and `road` are the inputs as they are now: one that went stale or invalid while the
  // solve ran makes the step UNAVAILABLE (the plan is kept for overrun()), as prepare() would.
  StepOutput finish(double now, const StateInput& state, const RoadInput& road);

  // A planning period came while plan() still runs: the rider is judged on the last plan
  // finish() saw, moved to where the vehicle is now (a degraded plan), so that a too-fast rider is
  // warned whatever the solver's delay; it ages out to UNAVAILABLE as any degraded plan does.
  StepOutput overrun(double now, const StateInput& state, const RoadInput& road);

 private:
  // Distance ridden at `state`'s stamp (see ridden_), advancing ridden_ [m].
  double ride_to(const StateInput& state);
  // Places `ahead` (road's samples, or none when only its distances are needed) on the plan's s
  // axis at `s`, moved on by the travel since the road's stamp.
  static void place_road(const StateInput& state, const RoadInput& road, double s,
                         RoadAhead& ahead);

  PreviewPlanner planner_;
  CurveWarning warning_;
  VehicleState state_;                      // the plan's initial state, as prepare() took it
  RoadAhead road_;                          // the road ahead planned on, on the plan's s axis
  const PreviewManoeuvre* plan_ = nullptr;  // plan()'s result, until the next plan()
  // What overrun() judges: the last plan finish() saw, and the same moved to the vehicle.
  PreviewManoeuvre last_plan_, moved_plan_;
  RoadAhead overrun_road_;  // the road ahead's distances for overrun(), without its samples
  // The plan's s axis: distance ridden since start (speed integrated over state stamps). The
  // road's own s restarts on every road and runs backwards on lanes driven against it, so it
  // cannot carry the warm start from one plan to the next.
  double ridden_ = 0.0;             // [m]
  std::uint64_t ridden_stamp_ = 0;  // state stamp `ridden_` is at, 0 before the first [ns]
};

}  // namespace aras::cw
