// The preview-manoeuvre OCP transcribed by trapezoidal collocation in the space domain, as an
// Ipopt TNLP. Sized once for a node count; every solve only rewrites the problem data and the
// starting point held in its workspace, so a solve allocates nothing of its own.
//
// Variables: z_k (13 values, see kNodeVariables) for nodes k = 0..N, stacked node after node.
// Constraints: the 8 trapezoidal defects of each interval k = 0..N-1, then the 7 path
// constraints (4 envelope sides <= 1 + envelope excess, friction ellipse <= 1 + adherence
// excess, the lane's two limits + lane excess) of each node, then the terminal rows: at node N the
// roll acceleration and the heading's change along the lane are 0, so the plan ends in a steady
// turn on the road's own curvature (Eq. 11), not merely with zero rates.
#pragma once

#include <IpTNLP.hpp>
#include <chrono>
#include <memory>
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

// One node's variables and stage outputs in second-order AD (about 1.2 KB each, 25 KB in all).
// Kept on the heap, not the stack, so that a small stack (ulimit -s 64, a thread's) still
// solves: on the stack they made the planner's construction crash there.
struct SecondOrderNode;

class PreviewNlp : public Ipopt::TNLP {
 public:
  PreviewNlp(int node_count, const StageParameters& stage);
  ~PreviewNlp() override;

  const NlpDimensions& dims() const { return dims_; }
  NlpData& data() { return data_; }
  NlpPoint& point() { return point_; }
  // The solve converged: point() holds the solution.
  bool solution_valid() const { return solution_valid_; }
  // The solve stopped early (time or iteration cap) with a finite iterate, now in point(): not a
  // plan to publish, but a better start for the next solve than the one it started from.
  bool iterate_usable() const { return iterate_usable_; }
  void reset_solution() { solution_valid_ = iterate_usable_ = false; }
  // Wall-clock instant after which the solve stops (Ipopt 3.11's max_cpu_time does not restart
  // its clock on ReOptimizeTNLP, so the cap is enforced here).
  void set_deadline(std::chrono::steady_clock::time_point deadline) { deadline_ = deadline; }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda,
                          Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
              Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                   Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
              Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
                  Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                  Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor,
              Ipopt::Index m, const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess,
              Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;

  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu,
                             Ipopt::Number d_norm, Ipopt::Number regularization_size,
                             Ipopt::Number alpha_du, Ipopt::Number alpha_pr, Ipopt::Index ls_trials,
                             const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;

  // Stage values and their Jacobian at every node for x (cached per x).
  void evaluate_stages(const double* x);

 private:
  double trapezoid_weight(int node) const;
  int path_offset() const { return kNodeStates * (dims_.nodes - 1); }
  int terminal_offset() const { return path_offset() + kPathConstraints * dims_.nodes; }

  StageSparsity sparsity_;
  NlpDimensions dims_;
  NlpData data_;
  NlpPoint point_;
  bool solution_valid_ = false;
  bool iterate_usable_ = false;
  std::chrono::steady_clock::time_point deadline_ = std::chrono::steady_clock::time_point::max();
  // Workspace: per node, the 14 stage outputs and their 14 x 10 Jacobian (row-major).
  std::vector<double> stage_values_;
  std::vector<double> stage_jacobians_;
  std::unique_ptr<SecondOrderNode> second_order_;  // made once: no allocation per Hessian
};

}  // namespace aras::cw::detail
