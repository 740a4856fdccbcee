// The NLP's derivatives: exact Jacobian and Hessian against central finite differences at random
// points, and the stage's Hessian by parts against the stage differentiated whole.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "preview_nlp.hpp"
#include "second_order.hpp"
#include "stage_derivatives.hpp"

namespace aras::cw {
namespace {

using detail::NlpDimensions;
using detail::PreviewNlp;
using detail::StageParameters;

StageParameters stage_parameters() {
  StageParameters p;
  p.weights.envelope = 0.1;
  p.weights.jerk = 0.05;
  p.weights.excess = 100.0;
  p.weights.adherence = 1000.0;
  p.weights.lane = 1000.0;
  return p;
}

// A random, physically plausible point of a small NLP.
std::vector<double> random_point(std::mt19937& rng, int nodes) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<double> x(static_cast<std::size_t>(nodes * kNodeVariables));
  for (int k = 0; k < nodes; ++k) {
    double* z = x.data() + k * kNodeVariables;
    z[kRollRate] = 0.3 * unit(rng);
    z[kRoll] = 0.5 * unit(rng);
    z[kYawRate] = 0.3 * unit(rng);
    z[kYawAccel] = 0.2 * unit(rng);
    z[kSpeed] = 20.0 + 5.0 * unit(rng);
    z[kAccel] = 2.0 * unit(rng);
    z[kOffset] = 1.0 * unit(rng);
    z[kHeading] = 0.2 * unit(rng);
    z[kJerk] = 3.0 * unit(rng);
    z[kYawJerk] = 0.5 * unit(rng);
    z[kEnvelopeExcess] = 0.5 + 0.4 * unit(rng);
    z[kAdherenceExcess] = 0.5 + 0.4 * unit(rng);
    z[kLaneExcess] = 0.5 + 0.4 * unit(rng);
  }
  return x;
}

class NlpDerivatives : public ::testing::Test {
 protected:
  static constexpr int kNodes = 6;
  void SetUp() override {
    nlp_ = new PreviewNlp(kNodes, stage_);
    nlp_->data().stage = &stage_;
    nlp_->data().ds = 1.7;
    for (int k = 0; k < kNodes; ++k) nlp_->data().kappa[static_cast<std::size_t>(k)] = 0.01 * k;
    // The soft initial roll enters the objective's derivatives too.
    nlp_->data().roll = 0.1;
    nlp_->data().roll_rate = -0.2;
    nlp_->data().roll_weight = 3.0;
    nlp_->data().roll_rate_weight = 0.7;
  }
  StageParameters stage_ = stage_parameters();
  Ipopt::SmartPtr<PreviewNlp> nlp_;
};

TEST_F(NlpDerivatives, JacobianMatchesFiniteDifferences) {
  const NlpDimensions& dims = nlp_->dims();
  std::mt19937 rng(7);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<double> x = random_point(rng, kNodes);
    std::vector<Ipopt::Index> rows(static_cast<std::size_t>(dims.jacobian_nonzeros));
    std::vector<Ipopt::Index> cols(rows.size());
    std::vector<double> values(rows.size());
    nlp_->eval_jac_g(dims.variables, x.data(), true, dims.constraints, dims.jacobian_nonzeros,
                     rows.data(), cols.data(), nullptr);
    nlp_->eval_jac_g(dims.variables, x.data(), true, dims.constraints, dims.jacobian_nonzeros,
                     nullptr, nullptr, values.data());
    // Dense finite-difference Jacobian, then every entry: listed ones match, others are zero.
    std::vector<double> dense(static_cast<std::size_t>(dims.constraints * dims.variables), 0.0);
    for (std::size_t e = 0; e < values.size(); ++e) {
      dense[static_cast<std::size_t>(rows[e] * dims.variables + cols[e])] += values[e];
    }
    std::vector<double> gp(static_cast<std::size_t>(dims.constraints));
    std::vector<double> gm(gp.size());
    for (int j = 0; j < dims.variables; ++j) {
      const double h = 1e-6 * std::max(1.0, std::abs(x[static_cast<std::size_t>(j)]));
      std::vector<double> xp = x, xm = x;
      xp[static_cast<std::size_t>(j)] += h;
      xm[static_cast<std::size_t>(j)] -= h;
      nlp_->eval_g(dims.variables, xp.data(), true, dims.constraints, gp.data());
      nlp_->eval_g(dims.variables, xm.data(), true, dims.constraints, gm.data());
      for (int i = 0; i < dims.constraints; ++i) {
        const double fd =
            (gp[static_cast<std::size_t>(i)] - gm[static_cast<std::size_t>(i)]) / (2 * h);
        const double exact = dense[static_cast<std::size_t>(i * dims.variables + j)];
        ASSERT_NEAR(exact, fd, 1e-5 * std::max(1.0, std::abs(fd))) << "row " << i << " col " << j;
      }
    }
  }
}

TEST_F(NlpDerivatives, HessianMatchesFiniteDifferencesOfTheGradient) {
  const NlpDimensions& dims = nlp_->dims();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 3; ++trial) {
    const std::vector<double> x = random_point(rng, kNodes);
    std::vector<double> lambda(static_cast<std::size_t>(dims.constraints));
    for (auto& l : lambda) l = unit(rng);
    const double sigma = 0.7;
    std::vector<Ipopt::Index> rows(static_cast<std::size_t>(dims.hessian_nonzeros));
    std::vector<Ipopt::Index> cols(rows.size());
    std::vector<double> values(rows.size());
    nlp_->eval_h(dims.variables, x.data(), true, sigma, dims.constraints, lambda.data(), true,
                 dims.hessian_nonzeros, rows.data(), cols.data(), nullptr);
    nlp_->eval_h(dims.variables, x.data(), true, sigma, dims.constraints, lambda.data(), true,
                 dims.hessian_nonzeros, nullptr, nullptr, values.data());
    std::vector<double> dense(static_cast<std::size_t>(dims.variables * dims.variables), 0.0);
    for (std::size_t e = 0; e < values.size(); ++e) {
      ASSERT_GE(rows[e], cols[e]) << "lower triangle only";
      dense[static_cast<std::size_t>(rows[e] * dims.variables + cols[e])] = values[e];
      dense[static_cast<std::size_t>(cols[e] * dims.variables + rows[e])] = values[e];
    }
    // Gradient of the Lagrangian sigma f + lambda' g from the exact first derivatives.
    auto lagrangian_gradient = [&](const std::vector<double>& at) {
      std::vector<double> grad(static_cast<std::size_t>(dims.variables));
      nlp_->eval_grad_f(dims.variables, at.data(), true, grad.data());
      for (auto& g : grad) g *= sigma;
      std::vector<Ipopt::Index> r(static_cast<std::size_t>(dims.jacobian_nonzeros));
      std::vector<Ipopt::Index> c(r.size());
      std::vector<double> v(r.size());
      nlp_->eval_jac_g(dims.variables, at.data(), true, dims.constraints, dims.jacobian_nonzeros,
                       r.data(), c.data(), nullptr);
      nlp_->eval_jac_g(dims.variables, at.data(), false, dims.constraints, dims.jacobian_nonzeros,
                       nullptr, nullptr, v.data());
      for (std::size_t e = 0; e < v.size(); ++e) {
        grad[static_cast<std::size_t>(c[e])] += lambda[static_cast<std::size_t>(r[e])] * v[e];
      }
      return grad;
    };
    for (int j = 0; j < dims.variables; ++j) {
      const double h = 1e-6 * std::max(1.0, std::abs(x[static_cast<std::size_t>(j)]));
      std::vector<double> xp = x, xm = x;
      xp[static_cast<std::size_t>(j)] += h;
      xm[static_cast<std::size_t>(j)] -= h;
      const auto gp = lagrangian_gradient(xp);
      const auto gm = lagrangian_gradient(xm);
      for (int i = 0; i < dims.variables; ++i) {
        const double fd =
            (gp[static_cast<std::size_t>(i)] - gm[static_cast<std::size_t>(i)]) / (2 * h);
        const double exact = dense[static_cast<std::size_t>(i * dims.variables + j)];
        ASSERT_NEAR(exact, fd, 2e-5 * std::max(1.0, std::abs(fd))) << "H(" << i << "," << j << ")";
      }
    }
  }
}

// The Hessian by parts differentiates each piece of the stage in the variables it reads; the
// stage in second-order numbers of all 13 variables is the reference, to rounding: a piece that
// came to read another variable, or to be nonlinear in one it takes as linear, fails here.
TEST(StageHessian, MatchesTheStageDifferentiatedWhole) {
  using Whole = detail::SecondOrder<kNodeVariables>;
  const StageParameters stage = stage_parameters();
  detail::StageHessian by_parts;
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const std::vector<double> z = random_point(rng, 1);
    const double kappa = 0.02 * unit(rng);
    double weights[detail::kStageOutputs];
    for (double& w : weights) w = unit(rng);
    if (trial % 5 == 0) weights[trial % detail::kStageOutputs] = 0.0;  // skipped outputs
    Whole numbers[kNodeVariables];
    Whole outputs[detail::kStageOutputs];
    for (int j = 0; j < kNodeVariables; ++j) numbers[j] = Whole::variable(z[j], j);
    detail::stage_outputs(stage, numbers, kappa, outputs);
    Whole::Packed reference = Whole::Packed::Zero();
    for (int o = 0; o < detail::kStageOutputs; ++o) reference += weights[o] * outputs[o].hessian;
    double hessian[kNodeVariables * kNodeVariables];
    by_parts.evaluate(stage, z.data(), kappa, weights, hessian);
    int k = 0;
    for (int i = 0; i < kNodeVariables; ++i) {
      for (int j = i; j < kNodeVariables; ++j, ++k) {
        const double expected = reference(k);
        ASSERT_NEAR(hessian[i * kNodeVariables + j], expected,
                    1e-10 * std::max(1.0, std::abs(expected)))
            << "trial " << trial << " H(" << i << "," << j << ")";
        ASSERT_EQ(hessian[i * kNodeVariables + j], hessian[j * kNodeVariables + i]);
      }
    }
  }
}

}  // namespace
}  // namespace aras::cw
