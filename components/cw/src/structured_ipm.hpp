// A primal-dual interior point method for the preview-manoeuvre OCP (ocp.hpp) that exploits its
// stage structure, beside Ipopt: the same problem, the same primal-dual point layout (so either
// solver warm-starts the other), a cost per iteration linear in the node count.
//
// Each Newton step condenses the bound and path-constraint barriers into the node's own 13 x 13
// block (the Lagrangian's Hessian is block diagonal in the collocation: every stage term belongs
// to one node). The KKT matrix is then block tridiagonal in (node, its interval's multipliers)
// and is factored node after node, as a Riccati recursion does: each node's block plus the
// curvature the defects to the nodes before add, and the interval's 10 x 10 multiplier block
// (8 defects, the last interval with the 2 terminal rows). Each block is factored by two
// Choleskys where it can be, by Bunch-Kaufman where not (kkt_block_factor.hpp); the blocks'
// inertias add up to the KKT matrix's (Sylvester), and when that is not the inertia of a
// minimum, delta_w I is added to the nodes' blocks as Ipopt does. As in Ipopt, the line search is a
// filter with the fraction-to-boundary rule and the barrier parameter decreases monotonically.
// Every matrix is a fixed-size Eigen block sized at construction: a solve allocates nothing.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <chrono>
#include <utility>
#include <vector>

#include "kkt_block_factor.hpp"
#include "ocp.hpp"
#include "stage_derivatives.hpp"

namespace aras::cw::detail {

struct IpmSettings {
  double tolerance = 1e-3;  // scaled KKT error of convergence (Ipopt's tol) [-] > 0
  // And, unscaled, Ipopt's defaults, so that a solve from a large barrier ends as close to the
  // optimum as one from a small barrier does; the objective is in seconds.
  // Largest Lagrangian gradient (dual_inf_tol) [s per unit of the variable] > 0
  double dual_tolerance = 1.0;
  // Largest constraint residual (constr_viol_tol) [the constraint's unit] > 0
  double violation_tolerance = 1e-4;
  // Largest slack times its multiplier (compl_inf_tol) [s] > 0
  double complementarity_tolerance = 1e-4;
  int max_iterations = 100;  // [-] >= 1
  // Barrier parameter at the start: small from a warm start (the point is near the optimum),
  // large from a guess [-] > 0.
  double mu_init = 0.1;
  // Relative distance of the starting point from its bounds (Ipopt's bound_push) [-] > 0.
  double bound_push = 1e-2;
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
};

enum class IpmOutcome {
  kConverged,  // point holds the solution
  kCapped,     // iteration or time cap: point holds the last, finite iterate
  kFailed      // no step could be found: point unchanged
};

struct IpmReport {
  IpmOutcome outcome = IpmOutcome::kFailed;
  int iterations = 0;        // [-]
  double kkt_error = 0.0;    // scaled, at the end [-]
  const char* failure = "";  // why, unless converged
};

class StructuredIpm {
 public:
  StructuredIpm(const NlpDimensions& dims, const StageParameters& stage);

  // Solves the OCP of `data` from `point` (its multipliers when it has them); on convergence or
  // a cap, `point` receives the iterate with its multipliers and objective.
  IpmReport solve(const NlpData& data, NlpPoint& point, const IpmSettings& settings);

 private:
  using Vec13 = Eigen::Matrix<double, kNodeVariables, 1>;
  using Mat13 = Eigen::Matrix<double, kNodeVariables, kNodeVariables>;
  using Vec7 = Eigen::Matrix<double, kPathConstraints, 1>;
  using Jac7 = Eigen::Matrix<double, kPathConstraints, kNodeVariables>;
  using Values = Eigen::Matrix<double, kStageOutputs, 1>;
  using Jacobian = Eigen::Matrix<double, kStageOutputs, kNodeVariables, Eigen::RowMajor>;
  static constexpr int kRows = kNodeStates + kTerminalConstraints;  // of one row block
  using Vec10 = Eigen::Matrix<double, kRows, 1>;
  using Mat10 = Eigen::Matrix<double, kRows, kRows>;
  using Mat10x13 = Eigen::Matrix<double, kRows, kNodeVariables>;
  using Mat13x10 = Eigen::Matrix<double, kNodeVariables, kRows>;

  static constexpr int kBlockMax = kNodeVariables + kRows;  // the last block's size
  using BlockMatrix = KktBlockFactor::Matrix;
  using BlockVector = Eigen::Matrix<double, kBlockMax, 1>;

  // One node: its variables, bounds, path slacks and multipliers, and its block of the step.
  struct Node {
    Vec13 x, lower, upper, zl, zu, dx, dzl, dzu, x_trial;
    Eigen::Matrix<bool, kNodeVariables, 1> fixed;
    double weight = 0.0;  // trapezoidal quadrature weight of its cost [m]
    double kappa = 0.0;   // [1/m]
    Values values, values_trial;
    Jacobian jacobian;
    Vec7 s, nu, ds, dnu, s_trial, path_upper;
    Mat13 w;          // condensed Hessian block
    Vec13 rhs;        // its right-hand side
    int size = 0;     // of its KKT block: 13, 21, or 23 for the last [-]
    BlockMatrix kkt;  // (z_k, y_k-1[, terminal rows]) after eliminating the blocks before
    KktBlockFactor factor;
    BlockVector solution;  // right-hand side, then the block's step
    Eigen::Matrix<double, kNodeStates, kNodeStates> elimination;  // A_k (block^-1)_zz A_k^T
  };
  // The defects of interval j (and, for the last, the terminal rows): A on node j, B on j + 1.
  struct RowBlock {
    Mat10x13 a, b;
    Vec10 g, y, dy;
  };

  void load(const NlpData& data, const NlpPoint& point, const IpmSettings& settings);
  void evaluate_first_order(const NlpData& data);
  double objective(const NlpData& data, bool trial) const;
  double constraint_violation(const NlpData& data, bool trial) const;  // l1 [-]
  double barrier(bool trial) const;
  void residuals(const NlpData& data, double mu, double& dual, double& primal,
                 double& complementarity) const;
  // The step with at least min_delta_w on the nodes' blocks; false: none could be computed.
  bool newton_step(const NlpData& data, double mu, double min_delta_w);
  // The filter line search along the step: the trial point in x_trial, s_trial when true.
  bool line_search(const NlpData& data, double mu, bool first, double& alpha, double& alpha_dual);
  // The KKT matrix with delta_w on the free variables, node by node; false: wrong inertia.
  bool factor(double delta_w);
  void build_row_blocks(const NlpData& data);
  void store(const NlpData& data, NlpPoint& point) const;

  NlpDimensions dims_;
  const StageParameters& stage_;
  std::vector<Node> nodes_;
  std::vector<RowBlock> blocks_;
  StageHessian hessian_;
  double last_delta_w_ = 0.0;                 // the last inertia correction used [-]
  double theta_max_ = 0.0, theta_min_ = 0.0;  // the filter's violation bounds of this solve [-]
  std::vector<std::pair<double, double>> filter_;  // (violation, barrier objective) pairs
};

}  // namespace aras::cw::detail
