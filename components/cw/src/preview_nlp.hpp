// The preview-manoeuvre OCP (ocp.hpp) as an Ipopt TNLP, the reference solver. Sized once for a
// node count; every solve only rewrites the problem data and the starting point held in its
// workspace, so a solve allocates nothing of its own.
#pragma once

#include <IpTNLP.hpp>
#include <chrono>
#include <memory>
#include <vector>

#include "ocp.hpp"
#include "stage_derivatives.hpp"

namespace aras::cw::detail {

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
  StageHessian stage_hessian_;
};

}  // namespace aras::cw::detail
