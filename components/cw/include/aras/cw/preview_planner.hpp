// The safe-optimal preview manoeuvre (paper 2.1): the fastest plan through the road ahead that
// is consistent with the rolling-wheel dynamics, stays inside the friction ellipse, the lane and
// the rider's capability envelope, and ends in steady motion at the lane centre (Eq. 11).
// Transcribed in the space domain by trapezoidal collocation and solved by Ipopt with exact
// derivatives; each plan is warm-started from the previous one shifted to the new s.
#pragma once

#include <memory>

#include "aras/cw/capability_envelope.hpp"
#include "aras/cw/types.hpp"
#include "aras/vehicle/vehicle_model.hpp"

namespace aras::cw {

// The yaw rate bound of every node [rad/s].
inline constexpr double kMaxYawRate = 1.5;

// Which solver plans. Ipopt is the reference; the structured interior point (`fast`) solves the
// same OCP with a cost per iteration linear in the node count; `rti` runs its real-time
// iterations: rti_iterations Newton steps per plan, continuing from the previous plan shifted to
// the new s with the measured state embedded, not iterated to convergence (the first plan, and
// any after a reset, converges). Both fall back to Ipopt when their solver fails.
enum class OcpSolverKind { kIpopt, kFast, kRti };

struct PlannerOptions {
  OcpSolverKind solver = OcpSolverKind::kIpopt;  // [-]
  int rti_iterations = 1;                        // Newton steps of one real-time plan [-] >= 1
  // A fast or real-time solve that fails is solved again by Ipopt in the time left; false: the
  // plan is degraded instead (tests and benchmarks that judge the fast solver alone) [-].
  bool ipopt_fallback = true;
  int nodes = 101;  // collocation nodes, N + 1, >= 101 [-]
  // The horizon: max(min_horizon, horizon_time of travel), long enough that a comfortable stop
  // and the entry of a curve beyond it fit, but no longer than max_step_time of travel per step
  // (the roll mode is unstable, and its collocation oscillates on longer steps), and no longer
  // than the road ahead.
  double min_horizon = 250.0;  // [m] > 0
  double horizon_time = 8.0;   // [s] > 0
  double max_step_time = 0.1;  // travel time per collocation step at the current speed [s] > 0
  // The delayed-response preview: the manoeuvre's first response_time keeps the rider's present
  // longitudinal acceleration (j_x = 0 at those nodes), as a rider does until it has seen a
  // warning and reacted, so that the plan asks whether a rider who starts acting only after
  // reacting can still ride the road ahead comfortably. 0: the paper's preview, acting at once.
  // A braking rider's hold is shortened to a quarter of its stopping distance [s] >= 0.
  double response_time = 1.0;
  // The plan ends in a steady turn on the lane's mean curvature over this much travel before the
  // horizon's end, so that a jump in the road's curvature there does not ask for a jump in roll
  // [s] > 0.
  double terminal_curvature_time = 1.0;
  // Envelope use (0..1, 1 = on the border) at which, in a steady turn, the comfort penalty's
  // growth balances the gain in travel time: sets the weight of W_a (see stage.hpp). The hard
  // envelope constraint stays at 1.
  double envelope_use = 0.95;  // [-] in (0.5, 0.995)
  double jerk_weight = 0.05;   // cost of one second at comfortable jerk, per second of travel [-]
  // Cost of one second spent one envelope unit beyond the capability envelope, per second of
  // travel: large, so a plan leaves the envelope only when the rider is already too fast [-].
  double excess_weight = 100.0;
  // The same beyond the friction ellipse: far above excess_weight, so a plan leaves adherence
  // only when nothing else is left [-] > excess_weight.
  double adherence_weight = 1000.0;
  // The same per metre past the lane limits; a plan may go at most max_lane_excess past them
  // (into the margin and beyond) rather than fail [1/m] > 0, [m] > 0.
  double lane_weight = 1000.0;
  double max_lane_excess = 2.0;
  // The measured roll and roll rate are soft at the plan's start: a deviation of one standard
  // deviation costs this, as seconds of travel. The roll's deviation is the state's roll_std (at
  // least min_roll_std); the roll rate's is roll_rate_std.
  double initial_roll_weight = 0.05;  // [-] > 0
  double min_roll_std = 0.05;         // [rad] > 0
  double roll_rate_std = 0.1;         // [rad/s] > 0
  double jerk_bound_factor = 3.0;     // hard jerk bounds, multiples of the comfortable jerk [-] > 1
  double lane_margin = 0.75;          // kept clear of each usable lane border [m] >= 0
  double min_speed = 1.0;             // lowest speed a plan may reach [m/s] > 0
  double max_speed = 80.0;            // highest speed a plan may reach [m/s]
  double max_roll = 1.0;              // roll bound [rad]
  double max_heading = 0.6;           // bound on the heading relative to the lane [rad]
  // An initial offset outside the lane margin is brought back inside over the distance
  // travelled in this time instead of making the plan infeasible [s] > 0.
  double recovery_time = 1.0;
  double max_solve_time = 0.08;  // wall-time cap of a warm-started solve [s] > 0
  // Wall-time cap of a cold solve (the first plan, or after reset()): several times the warm
  // cap, as it starts from a guess instead of the previous plan [s] > 0.
  double max_cold_solve_time = 1.0;
  // After this many solves in a row without convergence the next one starts cold: warm starts
  // from a plan that has fallen behind the vehicle only fall further behind [-] >= 1.
  int restart_after = 2;
  int max_iterations = 100;  // iteration cap of one solve [-]
  double tolerance = 1e-3;   // Ipopt convergence tolerance [-]
};

namespace detail {
class OwnStackWorker;
}  // namespace detail

class PreviewPlanner {
 public:
  PreviewPlanner(const PlannerOptions& options, const vehicle::VehicleParameters& vehicle,
                 const RiderProfile& rider, const FrictionLimits& friction);
  ~PreviewPlanner();
  PreviewPlanner(const PreviewPlanner&) = delete;
  PreviewPlanner& operator=(const PreviewPlanner&) = delete;

  // Plans from `state` at road.s. On solver failure or overrun the previous valid plan, shifted to
  // road.s, is returned with status kDegraded; with no previous plan, kFailed. The reference stays
  // valid until the next call.
  const PreviewManoeuvre& plan(const VehicleState& state, const RoadAhead& road);

  // Forgets the warm start: the next plan is a cold solve.
  void reset();

  // Changes the wall-time cap of the following warm-started solves (the node fits it to its
  // planning period).
  void set_max_solve_time(double seconds);
  // Solves run to convergence within the iteration cap, however long they take (simulated time,
  // where a step takes none, and behaviour tests that judge decisions, not speed).
  void remove_time_caps();

  const PlannerOptions& options() const;
  const RiderProfile& rider() const;

 private:
  struct Impl;
  // The solver runs here, on a stack of its own size, whatever the caller's (own_stack_worker.hpp).
  std::unique_ptr<detail::OwnStackWorker> worker_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aras::cw
