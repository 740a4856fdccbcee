// One collocation node's stage (stage.hpp) with its exact derivatives: the values and Jacobian
// of its outputs (Eigen AutoDiff), and the Hessian of a weighted sum of them, a node's share of
// the Lagrangian (second-order forward mode, second_order.hpp). Both OCP solvers evaluate the
// stage through these.
#pragma once

#include <memory>

#include "stage.hpp"

namespace aras::cw::detail {

// The outputs at z (kStageOutputs values) and their Jacobian (row-major, kStageOutputs x
// kNodeVariables).
void stage_first_order(const StageParameters& stage, const double* z, double kappa, double* values,
                       double* jacobian);

// One node's pieces in second-order AD (about 12 KB): kept on the heap, made once, so that a
// small stack (ulimit -s 64, a thread's) still solves and no Hessian allocates.
struct SecondOrderNode;

class StageHessian {
 public:
  StageHessian();
  ~StageHessian();
  StageHessian(const StageHessian&) = delete;
  StageHessian& operator=(const StageHessian&) = delete;

  // The Hessian of sum over o of weights[o] * output_o at z, full and symmetric (row-major,
  // kNodeVariables x kNodeVariables); outputs of weight 0 are skipped.
  void evaluate(const StageParameters& stage, const double* z, double kappa, const double* weights,
                double* hessian);

 private:
  std::unique_ptr<SecondOrderNode> work_;
};

}  // namespace aras::cw::detail
