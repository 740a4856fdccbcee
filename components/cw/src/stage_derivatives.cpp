#include "stage_derivatives.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <unsupported/Eigen/AutoDiff>

#include "second_order.hpp"

namespace aras::cw::detail {

namespace {

using Gradient = Eigen::Matrix<double, kNodeVariables, 1>;
using Ad1 = Eigen::AutoDiffScalar<Gradient>;
using Ad2 = SecondOrder<kNodeVariables>;

}  // namespace

struct SecondOrderNode {
  Ad2 z[kNodeVariables];
  Ad2 out[kStageOutputs];
  Ad2::Packed weighted;
};

void stage_first_order(const StageParameters& stage, const double* z, double kappa, double* values,
                       double* jacobian) {
  Ad1 zad[kNodeVariables];
  Ad1 out[kStageOutputs];
  for (int j = 0; j < kNodeVariables; ++j) zad[j] = Ad1(z[j], kNodeVariables, j);
  stage_outputs(stage, zad, kappa, out);
  for (int o = 0; o < kStageOutputs; ++o) {
    values[o] = out[o].value();
    for (int j = 0; j < kNodeVariables; ++j)
      jacobian[o * kNodeVariables + j] = out[o].derivatives()(j);
  }
}

StageHessian::StageHessian() : work_(std::make_unique<SecondOrderNode>()) {}
StageHessian::~StageHessian() = default;

void StageHessian::evaluate(const StageParameters& stage, const double* z, double kappa,
                            const double* weights, double* hessian) {
  Ad2* zad = work_->z;
  Ad2* out = work_->out;
  for (int j = 0; j < kNodeVariables; ++j) zad[j] = Ad2::variable(z[j], j);
  stage_outputs(stage, zad, kappa, out);
  Ad2::Packed& sum = work_->weighted;
  sum.setZero();
  for (int o = 0; o < kStageOutputs; ++o) {
    if (weights[o] != 0.0) sum += weights[o] * out[o].hessian;
  }
  int k = 0;
  for (int i = 0; i < kNodeVariables; ++i) {
    for (int j = i; j < kNodeVariables; ++j)
      hessian[i * kNodeVariables + j] = hessian[j * kNodeVariables + i] = sum(k++);
  }
}

}  // namespace aras::cw::detail
