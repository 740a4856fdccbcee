#include "stage_derivatives.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <unsupported/Eigen/AutoDiff>

#include "second_order.hpp"

namespace aras::cw::detail {

namespace {

using Gradient = Eigen::Matrix<double, kNodeVariables, 1>;
using Ad1 = Eigen::AutoDiffScalar<Gradient>;

// The stage's share of the Lagrangian is L = dt/ds * h + P: every dynamics row and the cost are
// dt/ds times a rate in time (the vehicle's dx/dt, the running cost per second), weighted into
// h, and P weights the path constraints, which are not per metre. So its Hessian is, by parts,
//   dt/ds H(h) + h H(dt/ds) + grad(dt/ds) grad(h)^T + grad(h) grad(dt/ds)^T + H(P),
// and each piece is differentiated in the few variables it reads, not in all 13: the vehicle's
// rates, the running cost and the path constraints each in its own variables, the ones it is
// nonlinear in first (the rest enter it linearly and alone, so their Hessian rows are zero), and
// dt/ds in speed, offset and heading. A piece that read another variable would lose its
// derivatives: the derivative tests compare against the stage differentiated whole.
template <int N, int H>
struct Piece {
  using Number = SecondOrder<N, H>;
  std::array<int, N> variables;  // the curved ones first
};
constexpr Piece<9, 5> kRatesPiece{{kRollRate, kRoll, kYawRate, kSpeed, kHeading,  // curved
                                   kYawAccel, kYawJerk, kAccel, kJerk}};
constexpr Piece<8, 5> kCostPiece{{kAccel, kSpeed, kYawRate, kJerk, kYawJerk,  // curved
                                  kEnvelopeExcess, kAdherenceExcess, kLaneExcess}};
constexpr Piece<7, 3> kPathPiece{{kAccel, kSpeed, kYawRate,  // curved
                                  kOffset, kEnvelopeExcess, kAdherenceExcess, kLaneExcess}};
constexpr std::array<int, 3> kTimeVariables = {kSpeed, kOffset, kHeading};
using Time = SecondOrder<3>;
using Dense = Eigen::Matrix<double, kNodeVariables, kNodeVariables>;

// The node's variables as the piece's numbers: its own variables, the others constants.
template <int N, int H>
void load(const Piece<N, H>& piece, const double* z, SecondOrder<N, H>* numbers) {
  for (int j = 0; j < kNodeVariables; ++j) numbers[j] = SecondOrder<N, H>(z[j]);
  for (int s = 0; s < N; ++s) {
    const int j = piece.variables[static_cast<std::size_t>(s)];
    numbers[j] = SecondOrder<N, H>::variable(z[j], s);
  }
}

// hessian += scale * f's Hessian and, unless null, gradient += scale * f's gradient, in the
// node's variables.
template <int N, int H>
void accumulate(const Piece<N, H>& piece, const SecondOrder<N, H>& f, double scale, Dense& hessian,
                Gradient* gradient) {
  int k = 0;
  for (int a = 0; a < N; ++a) {
    const int i = piece.variables[static_cast<std::size_t>(a)];
    if (gradient) (*gradient)(i) += scale * f.gradient(a);
    if (a >= H) continue;
    for (int b = a; b < H; ++b) {
      const int j = piece.variables[static_cast<std::size_t>(b)];
      const double value = scale * f.hessian(k++);
      hessian(i, j) += value;
      if (i != j) hessian(j, i) += value;
    }
  }
}

}  // namespace

struct SecondOrderNode {
  decltype(kRatesPiece)::Number rates_in[kNodeVariables], rates[kNodeStates], weighted_rates;
  decltype(kCostPiece)::Number cost_in[kNodeVariables];
  decltype(kPathPiece)::Number path_in[kNodeVariables], path[kPathConstraints], weighted_path;
  Gradient h_gradient;
  Dense h_hessian, hessian;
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
  SecondOrderNode& w = *work_;
  w.h_gradient.setZero();
  w.h_hessian.setZero();
  w.hessian.setZero();

  load(kRatesPiece, z, w.rates_in);
  time_dynamics(stage.vehicle, w.rates_in, w.rates);
  w.weighted_rates = decltype(kRatesPiece)::Number(0.0);
  for (int i = 0; i < kNodeStates; ++i) {
    if (weights[kOutDynamics + i] != 0.0)
      w.weighted_rates += weights[kOutDynamics + i] * w.rates[i];
  }
  accumulate(kRatesPiece, w.weighted_rates, 1.0, w.h_hessian, &w.h_gradient);
  load(kCostPiece, z, w.cost_in);
  const auto cost_rate = running_cost_rate(stage, w.cost_in);
  accumulate(kCostPiece, cost_rate, weights[kOutCost], w.h_hessian, &w.h_gradient);
  const double h = w.weighted_rates.value + weights[kOutCost] * cost_rate.value;

  load(kPathPiece, z, w.path_in);
  path_outputs(stage, w.path_in, w.path);
  w.weighted_path = decltype(kPathPiece)::Number(0.0);
  for (int c = 0; c < kPathConstraints; ++c) {
    if (weights[kOutEnvelope + c] != 0.0) w.weighted_path += weights[kOutEnvelope + c] * w.path[c];
  }
  accumulate(kPathPiece, w.weighted_path, 1.0, w.hessian, nullptr);

  const Time dt_ds = time_per_metre(Time::variable(z[kSpeed], 0), Time::variable(z[kOffset], 1),
                                    Time::variable(z[kHeading], 2), kappa);
  w.hessian += dt_ds.value * w.h_hessian;
  int k = 0;
  for (int a = 0; a < 3; ++a) {
    const int t = kTimeVariables[static_cast<std::size_t>(a)];
    for (int b = a; b < 3; ++b) {
      const int u = kTimeVariables[static_cast<std::size_t>(b)];
      const double value = h * dt_ds.hessian(k++);
      w.hessian(t, u) += value;
      if (t != u) w.hessian(u, t) += value;
    }
    w.hessian.row(t) += dt_ds.gradient(a) * w.h_gradient.transpose();
    w.hessian.col(t) += dt_ds.gradient(a) * w.h_gradient;
  }
  Eigen::Map<Dense> out(hessian);
  out = w.hessian;  // symmetric: row- or column-major alike
}

}  // namespace aras::cw::detail
