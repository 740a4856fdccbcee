// The preview-manoeuvre OCP transcribed by trapezoidal collocation in the space domain: its
// dimensions, data and primal-dual points, shared by its solvers (Ipopt's TNLP, preview_nlp.hpp;
// the structured interior point, structured_ipm.hpp).
//
// Variables: z_k (13 values, see kNodeVariables) for nodes k = 0..N, stacked node after node.
// Constraints: the 8 trapezoidal defects of each interval k = 0..N-1, then the 7 path
// constraints (4 envelope sides <= 1 + envelope excess, friction ellipse <= 1 + adherence
// excess, the lane's two limits + lane excess) of each node, then the terminal rows: at node N the
// roll acceleration and the heading's change along the lane are 0, so the plan ends in a steady
// turn on the road's own curvature (Eq. 11), not merely with zero rates.
#pragma once

#include <vector>

#include "stage.hpp"

namespace aras::cw::detail {

// Which stage outputs depend on which node variables, and which variable pairs have a second
// derivative: found once by evaluating the stage at random points, so that the NLP's Jacobian
// and Hessian carry only structural nonzeros (a third of the dense blocks' size).
struct StageSparsity {
  bool jacobian[kStageOutputs][kNodeVariables] = {};
  bool hessian[kNodeVariables][kNodeVariables] = {};  // lower triangle used
  int defect_row_nonzeros[kNodeStates] = {};          // per defect row, for one of its two nodes
  int path_row_nonzeros[kPathConstraints] = {};
  int hessian_nonzeros = 0;   // per node
  int terminal_nonzeros = 0;  // of the terminal rows, all at the last node

  explicit StageSparsity(const StageParameters& stage);

  // A defect row depends on its own state through the identity term as well.
  bool in_defect_row(int state, int variable) const {
    return state == variable || jacobian[kOutDynamics + state][variable];
  }
};

// The dynamics rows held at 0 at the last node (see above).
inline constexpr int kTerminalRows[] = {kRollRate, kHeading};
inline constexpr int kTerminalConstraints = 2;

struct NlpDimensions {
  int nodes = 0;        // N + 1
  int variables = 0;    // 13 (N + 1)
  int constraints = 0;  // 8 N + 7 (N + 1) + 2
  int jacobian_nonzeros = 0;
  int hessian_nonzeros = 0;

  NlpDimensions(int node_count, const StageSparsity& sparsity);
};

// Everything one solve needs besides the starting point.
struct NlpData {
  const StageParameters* stage = nullptr;
  double ds = 1.0;                   // node spacing [m]
  std::vector<double> kappa;         // per node [1/m]
  std::vector<double> lower, upper;  // variable bounds, per variable
  // Lane limits of the offset n, per node, before the lane excess [m].
  std::vector<double> lane_left, lane_right;
  // The measured roll and roll rate are soft at node 0 (noisy and biased: hang-off, IMU
  // mounting, fusion): cost = roll_weight (phi_0 - roll)^2 + roll_rate_weight (omega_0 - ...)^2.
  double roll = 0.0;              // measured [rad]
  double roll_rate = 0.0;         // measured [rad/s]
  double roll_weight = 0.0;       // [1/rad^2]
  double roll_rate_weight = 0.0;  // [s^2/rad^2]
};

// Primal-dual point: the starting point before a solve, the solution after it.
struct NlpPoint {
  std::vector<double> x, z_lower, z_upper, lambda;
  double objective = 0.0;
  bool has_multipliers = false;  // false: Ipopt initialises the multipliers itself
};

}  // namespace aras::cw::detail
