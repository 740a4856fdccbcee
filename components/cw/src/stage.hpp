// One collocation node of the preview-manoeuvre OCP as a single templated function of the node's
// 13 variables: space-domain dynamics, running cost and path constraints. The solvers evaluate it
// with doubles, with first-order Eigen AutoDiff and with second-order forward-mode numbers
// (stage_derivatives.hpp): exact Jacobian and Hessian without finite differences.
#pragma once

#include <cmath>

#include "aras/cw/capability_envelope.hpp"
#include "aras/vehicle/vehicle_model.hpp"

namespace aras::cw {

// The OCP's variables at one node: the vehicle model's states and inputs, then the planner's own;
// its dynamics are the model's.
using vehicle::kAccel;
using vehicle::kHeading;
using vehicle::kJerk;
using vehicle::kNodeStates;
using vehicle::kOffset;
using vehicle::kRoll;
using vehicle::kRollRate;
using vehicle::kSpeed;
using vehicle::kYawAccel;
using vehicle::kYawJerk;
using vehicle::kYawRate;
using vehicle::space_dynamics;
using vehicle::time_per_metre;
using vehicle::VehicleParameters;
// Slack: how far the node's accelerations exceed the capability envelope, in envelope units
// (0 inside). Heavily penalised, so it is 0 whenever the rider can still be comfortable; it keeps
// the OCP feasible when the rider is already too fast for the curve [-] >= 0.
inline constexpr int kEnvelopeExcess = vehicle::kModelVariables;
// Slack of the friction ellipse (Eq. 9), its own: leaving the envelope must not buy the right to
// leave adherence. Penalised far above the envelope's excess, so it is 0 unless the measured state
// is already beyond adherence or no plan within it exists at all [-] >= 0.
inline constexpr int kAdherenceExcess = kEnvelopeExcess + 1;
// Slack of the lane limits (Eq. 10): how far the plan must go past the lane margin [m] >= 0.
// Penalised as adherence is: 0 unless the lane cannot be kept (an arc that starts too close to
// follow, a rider already outside it), so that such a plan is a warning, not a failed solve.
inline constexpr int kLaneExcess = kAdherenceExcess + 1;
inline constexpr int kNodeVariables = kLaneExcess + 1;

}  // namespace aras::cw

namespace aras::cw::detail {

// Layout of the stage outputs.
inline constexpr int kOutDynamics = 0;                              // 8 values: dx/ds
inline constexpr int kOutCost = kNodeStates;                        // running cost per metre [s/m]
inline constexpr int kOutEnvelope = kOutCost + 1;                   // 4 diamond sides, <= 1
inline constexpr int kOutFriction = kOutEnvelope + kEnvelopeSides;  // ellipse, <= 1
// n - lane excess <= the left limit, -n - lane excess <= minus the right limit (per node).
inline constexpr int kOutLane = kOutFriction + 1;
inline constexpr int kStageOutputs = kOutLane + 2;
inline constexpr int kPathConstraints = kEnvelopeSides + 3;

// Weights of the cost J = integral over time of (1 + W_a + W_j(j_x) + W_j(j_psi)) dt, with the
// time term standing for the paper's -u (over a horizon of fixed length, maximising speed is
// minimising time), so every weight is relative to one second of travel.
struct StageWeights {
  double envelope = 0.0;   // W_a = envelope * sum over sides of max(side, 0)^4 [-]
  double jerk = 0.0;       // W_j(j) = jerk * ((j/j_c)^2 + (j/j_c)^6) / 2 [-]
  double excess = 0.0;     // per second and envelope unit beyond the envelope (exact penalty) [-]
  double adherence = 0.0;  // per second and unit beyond the friction ellipse (exact penalty) [-]
  double lane = 0.0;       // per second and metre past the lane limits (exact penalty) [1/m]
};

struct StageParameters {
  VehicleParameters vehicle;
  RiderProfile rider;
  FrictionLimits friction;
  StageWeights weights;
};

template <class T>
T positive_quartic(const T& side) {
  if (side > 0.0) {
    const T squared = side * side;
    return squared * squared;
  }
  return T(0.0);
}

template <class T>
T jerk_penalty(const T& jerk, double comfort) {
  const T ratio = jerk / comfort;
  const T squared = ratio * ratio;
  return 0.5 * (squared + squared * squared * squared);
}

// The running cost per second of travel, the integrand of J in time.
template <class T>
T running_cost_rate(const StageParameters& p, const T* z) {
  const T a_y = z[kSpeed] * z[kYawRate];
  T sides[kEnvelopeSides];
  envelope_sides(p.rider, z[kAccel], a_y, sides);
  T envelope_cost(0.0);
  for (int i = 0; i < kEnvelopeSides; ++i) envelope_cost += positive_quartic(sides[i]);
  return 1.0 + p.weights.envelope * envelope_cost +
         p.weights.jerk * (jerk_penalty(z[kJerk], p.rider.jx_comfort) +
                           jerk_penalty(z[kYawJerk], p.rider.jpsi_comfort)) +
         p.weights.excess * z[kEnvelopeExcess] + p.weights.adherence * z[kAdherenceExcess] +
         p.weights.lane * z[kLaneExcess];
}

// The path constraints' left-hand sides (kPathConstraints values, from kOutEnvelope on).
template <class T>
void path_outputs(const StageParameters& p, const T* z, T* path) {
  const T a_y = z[kSpeed] * z[kYawRate];
  T sides[kEnvelopeSides];
  envelope_sides(p.rider, z[kAccel], a_y, sides);
  for (int i = 0; i < kEnvelopeSides; ++i) path[i] = sides[i] - z[kEnvelopeExcess];
  // A plan that must exceed adherence says so through its own slack instead of an infeasible
  // solve: the warning calls it IMMINENT with that reason.
  const T ax_ratio = z[kAccel] / p.friction.ax_max;
  const T ay_ratio = a_y / p.friction.ay_max;
  path[kOutFriction - kOutEnvelope] =
      ax_ratio * ax_ratio + ay_ratio * ay_ratio - z[kAdherenceExcess];
  path[kOutLane - kOutEnvelope] = z[kOffset] - z[kLaneExcess];
  path[kOutLane - kOutEnvelope + 1] = -z[kOffset] - z[kLaneExcess];
}

template <class T>
void stage_outputs(const StageParameters& p, const T* z, double kappa, T* out) {
  space_dynamics(p.vehicle, z, kappa, out + kOutDynamics);
  out[kOutCost] =
      time_per_metre(z[kSpeed], z[kOffset], z[kHeading], kappa) * running_cost_rate(p, z);
  path_outputs(p, z, out + kOutEnvelope);
}

}  // namespace aras::cw::detail
