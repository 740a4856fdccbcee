#include "structured_ipm.hpp"

#include <algorithm>
#include <cmath>

namespace aras::cw::detail {

namespace {

constexpr double kTau = 0.995;              // fraction to the boundary kept [-]
constexpr double kArmijo = 1e-4;            // sufficient decrease of the barrier objective [-]
constexpr double kMuFactor = 0.2;           // barrier decrease, linear part (Ipopt's kappa_mu) [-]
constexpr double kMuPower = 1.5;            // and superlinear part (Ipopt's theta_mu) [-]
constexpr double kMuMin = 1e-9;             // [-]
constexpr double kBarrierTolerance = 10.0;  // a barrier problem is solved at kappa_eps * mu [-]
constexpr double kMultiplierSafeguard = 1e10;  // bound multipliers within this of mu / slack [-]
constexpr double kGammaTheta = 1e-5;  // filter margins (Ipopt's gamma_theta, gamma_phi) [-]
constexpr double kGammaPhi = 1e-8;
constexpr double kSwitchTheta = 1.1;  // switching condition exponents (s_theta, s_phi) [-]
constexpr double kSwitchPhi = 2.3;
constexpr std::size_t kFilterCapacity = 256;  // entries; a full filter starts afresh [-]
constexpr double kMinStep = 1e-8;             // a shorter step is no progress [-]
constexpr double kMaxForcedDeltaW = 1e4;      // the most a retried step is regularised [-]

}  // namespace

StructuredIpm::StructuredIpm(const NlpDimensions& dims, const StageParameters& stage)
    : dims_(dims),
      stage_(stage),
      nodes_(static_cast<std::size_t>(dims.nodes)),
      blocks_(static_cast<std::size_t>(dims.nodes - 1)) {
  filter_.reserve(kFilterCapacity);
}

void StructuredIpm::load(const NlpData& data, const NlpPoint& point, const IpmSettings& settings) {
  const int last = dims_.nodes - 1;
  const double mu = settings.mu_init;
  for (int k = 0; k <= last; ++k) {
    Node& n = nodes_[static_cast<std::size_t>(k)];
    const auto at = static_cast<std::size_t>(k * kNodeVariables);
    n.weight = (k == 0 || k == last) ? 0.5 * data.ds : data.ds;
    n.kappa = data.kappa[static_cast<std::size_t>(k)];
    for (int i = 0; i < kNodeVariables; ++i) {
      const double lo = data.lower[at + i], hi = data.upper[at + i];
      n.lower(i) = lo;
      n.upper(i) = hi;
      n.fixed(i) = hi - lo <= 1e-12;
      if (n.fixed(i)) {
        n.x(i) = lo;
        continue;
      }
      const double push_lo = std::min(settings.bound_push * std::max(1.0, std::abs(lo)),
                                      settings.bound_push * (hi - lo));
      const double push_hi = std::min(settings.bound_push * std::max(1.0, std::abs(hi)),
                                      settings.bound_push * (hi - lo));
      n.x(i) = std::clamp(point.x[at + i], lo + push_lo, hi - push_hi);
    }
    n.path_upper.head<kEnvelopeSides + 1>().setOnes();
    n.path_upper(kOutLane - kOutEnvelope) = data.lane_left[static_cast<std::size_t>(k)];
    n.path_upper(kOutLane - kOutEnvelope + 1) = -data.lane_right[static_cast<std::size_t>(k)];
  }
  evaluate_first_order(data);
  const int path_at = kNodeStates * last;
  for (int k = 0; k <= last; ++k) {
    Node& n = nodes_[static_cast<std::size_t>(k)];
    const auto at = static_cast<std::size_t>(k * kNodeVariables);
    for (int c = 0; c < kPathConstraints; ++c) {
      const double room = n.path_upper(c) - n.values(kOutEnvelope + c);
      n.s(c) = std::max(room, settings.bound_push * std::max(1.0, std::abs(n.path_upper(c))));
    }
    for (int i = 0; i < kNodeVariables; ++i) {
      if (n.fixed(i)) {
        n.zl(i) = n.zu(i) = 0.0;
      } else if (point.has_multipliers) {
        n.zl(i) = std::max(point.z_lower[at + i], settings.bound_push * mu);
        n.zu(i) = std::max(point.z_upper[at + i], settings.bound_push * mu);
      } else {
        n.zl(i) = mu / (n.x(i) - n.lower(i));
        n.zu(i) = mu / (n.upper(i) - n.x(i));
      }
    }
    for (int c = 0; c < kPathConstraints; ++c) {
      n.nu(c) =
          point.has_multipliers
              ? std::max(point.lambda[static_cast<std::size_t>(path_at + k * kPathConstraints + c)],
                         settings.bound_push * mu)
              : mu / n.s(c);
    }
  }
  const int terminal_at = path_at + kPathConstraints * dims_.nodes;
  for (int j = 0; j < last; ++j) {
    RowBlock& b = blocks_[static_cast<std::size_t>(j)];
    b.y.setZero();
    if (!point.has_multipliers) continue;
    for (int i = 0; i < kNodeStates; ++i)
      b.y(i) = point.lambda[static_cast<std::size_t>(j * kNodeStates + i)];
    if (j + 1 == last) {
      for (int r = 0; r < kTerminalConstraints; ++r)
        b.y(kNodeStates + r) = point.lambda[static_cast<std::size_t>(terminal_at + r)];
    }
  }
}

void StructuredIpm::evaluate_first_order(const NlpData& data) {
  for (Node& n : nodes_) {
    stage_first_order(*data.stage, n.x.data(), n.kappa, n.values.data(), n.jacobian.data());
  }
  build_row_blocks(data);
}

void StructuredIpm::build_row_blocks(const NlpData& data) {
  const double half = 0.5 * data.ds;
  const int last = dims_.nodes - 1;
  for (int j = 0; j < last; ++j) {
    RowBlock& b = blocks_[static_cast<std::size_t>(j)];
    const Node& n0 = nodes_[static_cast<std::size_t>(j)];
    const Node& n1 = nodes_[static_cast<std::size_t>(j + 1)];
    b.a.setZero();
    b.b.setZero();
    b.g.setZero();
    for (int i = 0; i < kNodeStates; ++i) {
      b.a.row(i) = -half * n0.jacobian.row(kOutDynamics + i);
      b.b.row(i) = -half * n1.jacobian.row(kOutDynamics + i);
      b.a(i, i) -= 1.0;
      b.b(i, i) += 1.0;
      b.g(i) =
          n1.x(i) - n0.x(i) - half * (n0.values(kOutDynamics + i) + n1.values(kOutDynamics + i));
    }
    if (j + 1 == last) {
      for (int r = 0; r < kTerminalConstraints; ++r) {
        b.b.row(kNodeStates + r) = n1.jacobian.row(kOutDynamics + kTerminalRows[r]);
        b.g(kNodeStates + r) = n1.values(kOutDynamics + kTerminalRows[r]);
      }
    }
    for (int i = 0; i < kNodeVariables; ++i) {
      if (n0.fixed(i)) b.a.col(i).setZero();
      if (n1.fixed(i)) b.b.col(i).setZero();
    }
  }
}

double StructuredIpm::objective(const NlpData& data, bool trial) const {
  double f = 0.0;
  for (const Node& n : nodes_) f += n.weight * (trial ? n.values_trial : n.values)(kOutCost);
  const Vec13& x0 = trial ? nodes_[0].x_trial : nodes_[0].x;
  const double roll = x0(kRoll) - data.roll, rate = x0(kRollRate) - data.roll_rate;
  return f + data.roll_weight * roll * roll + data.roll_rate_weight * rate * rate;
}

double StructuredIpm::constraint_violation(const NlpData& data, bool trial) const {
  const double half = 0.5 * data.ds;
  double violation = 0.0;
  const int last = dims_.nodes - 1;
  for (int k = 0; k <= last; ++k) {
    const Node& n = nodes_[static_cast<std::size_t>(k)];
    const Vec13& x = trial ? n.x_trial : n.x;
    const Values& f = trial ? n.values_trial : n.values;
    const Vec7& s = trial ? n.s_trial : n.s;
    violation += (f.segment<kPathConstraints>(kOutEnvelope) + s - n.path_upper).lpNorm<1>();
    if (k == last) {
      for (const int row : kTerminalRows) violation += std::abs(f(kOutDynamics + row));
      continue;
    }
    const Node& m = nodes_[static_cast<std::size_t>(k + 1)];
    const Vec13& x1 = trial ? m.x_trial : m.x;
    const Values& f1 = trial ? m.values_trial : m.values;
    for (int i = 0; i < kNodeStates; ++i)
      violation += std::abs(x1(i) - x(i) - half * (f(kOutDynamics + i) + f1(kOutDynamics + i)));
  }
  return violation;
}

double StructuredIpm::barrier(bool trial) const {
  double sum = 0.0;
  for (const Node& n : nodes_) {
    const Vec13& x = trial ? n.x_trial : n.x;
    for (int i = 0; i < kNodeVariables; ++i) {
      if (!n.fixed(i)) sum -= std::log(x(i) - n.lower(i)) + std::log(n.upper(i) - x(i));
    }
    sum -= (trial ? n.s_trial : n.s).array().log().sum();
  }
  return sum;
}

void StructuredIpm::residuals(const NlpData& data, double mu, double& dual, double& primal,
                              double& complementarity) const {
  dual = primal = complementarity = 0.0;
  const int last = dims_.nodes - 1;
  for (int k = 0; k <= last; ++k) {
    const Node& n = nodes_[static_cast<std::size_t>(k)];
    Vec13 r = n.weight * n.jacobian.row(kOutCost).transpose() - n.zl + n.zu +
              n.jacobian.middleRows<kPathConstraints>(kOutEnvelope).transpose() * n.nu;
    if (k == 0) {
      r(kRoll) += 2.0 * data.roll_weight * (n.x(kRoll) - data.roll);
      r(kRollRate) += 2.0 * data.roll_rate_weight * (n.x(kRollRate) - data.roll_rate);
    }
    if (k > 0) {
      const RowBlock& b = blocks_[static_cast<std::size_t>(k - 1)];
      r += b.b.transpose() * b.y;
    }
    if (k < last) {
      const RowBlock& b = blocks_[static_cast<std::size_t>(k)];
      r += b.a.transpose() * b.y;
    }
    for (int i = 0; i < kNodeVariables; ++i) {
      if (n.fixed(i)) continue;
      dual = std::max(dual, std::abs(r(i)));
      complementarity = std::max({complementarity, std::abs((n.x(i) - n.lower(i)) * n.zl(i) - mu),
                                  std::abs((n.upper(i) - n.x(i)) * n.zu(i) - mu)});
    }
    primal =
        std::max(primal, (n.values.segment<kPathConstraints>(kOutEnvelope) + n.s - n.path_upper)
                             .lpNorm<Eigen::Infinity>());
    complementarity =
        std::max(complementarity, (n.s.cwiseProduct(n.nu).array() - mu).abs().maxCoeff());
    if (k < last)
      primal = std::max(primal, blocks_[static_cast<std::size_t>(k)].g.lpNorm<Eigen::Infinity>());
  }
}

bool StructuredIpm::factor(double delta_w) {
  const int last = dims_.nodes - 1;
  int positive = 0, negative = 0;
  for (int k = 0; k <= last; ++k) {
    Node& n = nodes_[static_cast<std::size_t>(k)];
    // The block of (z_k, y_k-1[, the terminal rows]): the node's Hessian block, the defects to
    // the node before (their B) and what eliminating that node left on those defects.
    n.size = k == 0 ? kNodeVariables : k == last ? kBlockMax : kNodeVariables + kNodeStates;
    n.kkt.setZero();
    n.kkt.topLeftCorner<kNodeVariables, kNodeVariables>() = n.w;
    for (int i = 0; i < kNodeVariables; ++i) {
      if (!n.fixed(i)) n.kkt(i, i) += delta_w;
    }
    if (k > 0) {
      const RowBlock& before = blocks_[static_cast<std::size_t>(k - 1)];
      const int rows = k == last ? kRows : kNodeStates;
      n.kkt.block(kNodeVariables, 0, rows, kNodeVariables) = before.b.topRows(rows);
      n.kkt.block(0, kNodeVariables, kNodeVariables, rows) = before.b.topRows(rows).transpose();
      n.kkt.block<kNodeStates, kNodeStates>(kNodeVariables, kNodeVariables) =
          -nodes_[static_cast<std::size_t>(k - 1)].elimination;
    }
    if (!n.factor.compute(n.kkt, n.size)) return false;
    positive += n.factor.positive();
    negative += n.factor.negative();
    if (k == last) break;
    // Eliminating this block: it couples to the next through A_k^T on (z_k, y_k).
    n.factor.primal_inverse_congruence(
        blocks_[static_cast<std::size_t>(k)].a.topRows<kNodeStates>(), n.elimination);
  }
  // A minimum's inertia: one positive eigenvalue per variable, one negative per constraint.
  return positive == dims_.variables && negative == kNodeStates * last + kTerminalConstraints;
}

bool StructuredIpm::newton_step(const NlpData& data, double mu, double min_delta_w) {
  const double half = 0.5 * data.ds;
  const int last = dims_.nodes - 1;
  double weights[kStageOutputs];
  Mat13 hessian, barrier;
  for (int k = 0; k <= last; ++k) {
    Node& n = nodes_[static_cast<std::size_t>(k)];
    const RowBlock* before = k > 0 ? &blocks_[static_cast<std::size_t>(k - 1)] : nullptr;
    const RowBlock* after = k < last ? &blocks_[static_cast<std::size_t>(k)] : nullptr;
    // The node's share of the Lagrangian: its cost, the two defects it enters, its path rows.
    for (int i = 0; i < kNodeStates; ++i) {
      const double y = (before ? before->y(i) : 0.0) + (after ? after->y(i) : 0.0);
      weights[kOutDynamics + i] = -half * y;
    }
    weights[kOutCost] = n.weight;
    for (int c = 0; c < kPathConstraints; ++c) weights[kOutEnvelope + c] = n.nu(c);
    if (k == last) {
      for (int r = 0; r < kTerminalConstraints; ++r)
        weights[kOutDynamics + kTerminalRows[r]] += before->y(kNodeStates + r);
    }
    // Eigen's default storage is column-major; the Hessian is symmetric, so either reads it.
    hessian_.evaluate(stage_, n.x.data(), n.kappa, weights, hessian.data());
    if (k == 0) {
      hessian(kRoll, kRoll) += 2.0 * data.roll_weight;
      hessian(kRollRate, kRollRate) += 2.0 * data.roll_rate_weight;
    }
    const Jac7 path = n.jacobian.middleRows<kPathConstraints>(kOutEnvelope);
    const Vec7 sigma = n.nu.cwiseQuotient(n.s);
    const Vec7 r_c = n.values.segment<kPathConstraints>(kOutEnvelope) + n.s - n.path_upper;
    // The barriers' curvature: positive definite on the free variables. A small fixed product,
    // coefficient by coefficient (lazyProduct): Eigen's blocked product would pack it first.
    barrier.noalias() = path.transpose().lazyProduct(sigma.asDiagonal() * path);

    Vec13 gradient = n.weight * n.jacobian.row(kOutCost).transpose() +
                     path.transpose() * (mu * n.s.cwiseInverse() + sigma.cwiseProduct(r_c));
    if (k == 0) {
      gradient(kRoll) += 2.0 * data.roll_weight * (n.x(kRoll) - data.roll);
      gradient(kRollRate) += 2.0 * data.roll_rate_weight * (n.x(kRollRate) - data.roll_rate);
    }
    if (before) gradient.noalias() += before->b.transpose() * before->y;
    if (after) gradient.noalias() += after->a.transpose() * after->y;
    for (int i = 0; i < kNodeVariables; ++i) {
      if (n.fixed(i)) continue;
      const double lo = n.x(i) - n.lower(i), hi = n.upper(i) - n.x(i);
      barrier(i, i) += n.zl(i) / lo + n.zu(i) / hi;
      gradient(i) += -mu / lo + mu / hi;
    }
    n.rhs = -gradient;
    for (int i = 0; i < kNodeVariables; ++i) {
      if (!n.fixed(i)) continue;
      hessian.row(i).setZero();
      hessian.col(i).setZero();
      barrier.row(i).setZero();
      barrier.col(i).setZero();
      barrier(i, i) = 1.0;
      n.rhs(i) = 0.0;
    }
    n.w = hessian + barrier;
  }

  // Ipopt's inertia correction: the factorization succeeds exactly when the KKT matrix has as
  // many positive eigenvalues as free variables; when it does not, delta_w I is added to every
  // node's block, as small as works (from a third of the last one used).
  double delta_w = min_delta_w;
  if (!factor(delta_w)) {
    delta_w =
        std::max(min_delta_w, last_delta_w_ == 0.0 ? 1e-4 : std::max(1e-20, last_delta_w_ / 3.0));
    while (!factor(delta_w)) {
      delta_w *= last_delta_w_ == 0.0 ? 100.0 : 8.0;
      if (delta_w > 1e40) return false;
    }
    last_delta_w_ = delta_w;
  }

  // Forward: each block's right-hand side as eliminating the blocks before leaves it.
  for (int k = 0; k <= last; ++k) {
    Node& n = nodes_[static_cast<std::size_t>(k)];
    n.solution.setZero();
    n.solution.head<kNodeVariables>() = n.rhs;
    if (k > 0) {
      const RowBlock& before = blocks_[static_cast<std::size_t>(k - 1)];
      const Node& previous = nodes_[static_cast<std::size_t>(k - 1)];
      n.solution.segment<kNodeStates>(kNodeVariables) =
          -before.g.head<kNodeStates>() -
          before.a.topRows<kNodeStates>() * previous.solution.head<kNodeVariables>();
      if (k == last)
        n.solution.segment<kTerminalConstraints>(kNodeVariables + kNodeStates) =
            -before.g.tail<kTerminalConstraints>();
    }
    n.factor.solve(n.solution);
  }
  // Backward: each block's step, given the next one's multipliers of its defects.
  for (int k = last; k >= 0; --k) {
    Node& n = nodes_[static_cast<std::size_t>(k)];
    if (k < last) {
      // less block^-1 (A_k^T dy_k; 0), the next block's multipliers through the coupling
      const RowBlock& after = blocks_[static_cast<std::size_t>(k)];
      BlockVector coupled = BlockVector::Zero();
      coupled.head<kNodeVariables>().noalias() =
          after.a.topRows<kNodeStates>().transpose() * after.dy.head<kNodeStates>();
      n.factor.solve(coupled);
      n.solution -= coupled;
    }
    n.dx = n.solution.head<kNodeVariables>();
    if (k > 0) {
      RowBlock& before = blocks_[static_cast<std::size_t>(k - 1)];
      before.dy.setZero();
      before.dy.head<kNodeStates>() = n.solution.segment<kNodeStates>(kNodeVariables);
      if (k == last)
        before.dy.tail<kTerminalConstraints>() =
            n.solution.segment<kTerminalConstraints>(kNodeVariables + kNodeStates);
    }
  }

  for (int k = 0; k <= last; ++k) {
    Node& n = nodes_[static_cast<std::size_t>(k)];
    const Vec7 r_c = n.values.segment<kPathConstraints>(kOutEnvelope) + n.s - n.path_upper;
    n.ds = -r_c - n.jacobian.middleRows<kPathConstraints>(kOutEnvelope) * n.dx;
    n.dnu = (mu - n.s.cwiseProduct(n.nu).array() - n.nu.cwiseProduct(n.ds).array())
                .matrix()
                .cwiseQuotient(n.s);
    for (int i = 0; i < kNodeVariables; ++i) {
      if (n.fixed(i)) {
        n.dx(i) = n.dzl(i) = n.dzu(i) = 0.0;
        continue;
      }
      const double lo = n.x(i) - n.lower(i), hi = n.upper(i) - n.x(i);
      n.dzl(i) = (mu - lo * n.zl(i) - n.zl(i) * n.dx(i)) / lo;
      n.dzu(i) = (mu - hi * n.zu(i) + n.zu(i) * n.dx(i)) / hi;
    }
  }
  for (const Node& n : nodes_) {
    if (!n.dx.allFinite() || !n.ds.allFinite() || !n.dnu.allFinite()) return false;
  }
  return true;
}

void StructuredIpm::store(const NlpData& data, NlpPoint& point) const {
  const int last = dims_.nodes - 1;
  const int path_at = kNodeStates * last;
  const int terminal_at = path_at + kPathConstraints * dims_.nodes;
  for (int k = 0; k <= last; ++k) {
    const Node& n = nodes_[static_cast<std::size_t>(k)];
    const auto at = static_cast<std::size_t>(k * kNodeVariables);
    for (int i = 0; i < kNodeVariables; ++i) {
      point.x[at + i] = n.x(i);
      point.z_lower[at + i] = n.zl(i);
      point.z_upper[at + i] = n.zu(i);
    }
    for (int c = 0; c < kPathConstraints; ++c)
      point.lambda[static_cast<std::size_t>(path_at + k * kPathConstraints + c)] = n.nu(c);
  }
  for (int j = 0; j < last; ++j) {
    const RowBlock& b = blocks_[static_cast<std::size_t>(j)];
    for (int i = 0; i < kNodeStates; ++i)
      point.lambda[static_cast<std::size_t>(j * kNodeStates + i)] = b.y(i);
  }
  for (int r = 0; r < kTerminalConstraints; ++r)
    point.lambda[static_cast<std::size_t>(terminal_at + r)] = blocks_.back().y(kNodeStates + r);
  point.objective = objective(data, false);
  point.has_multipliers = true;
}

bool StructuredIpm::line_search(const NlpData& data, double mu, bool first, double& alpha,
                                double& alpha_dual) {
  // The longest steps that keep every slack and multiplier inside its bounds.
  const double tau = std::max(kTau, 1.0 - mu);
  double alpha_primal = 1.0;
  alpha_dual = 1.0;
  const auto limit = [tau](double value, double step, double& longest) {
    if (step < 0.0) longest = std::min(longest, -tau * value / step);
  };
  double directional = 0.0;  // of the barrier objective along the step
  for (int k = 0; k < dims_.nodes; ++k) {
    const Node& n = nodes_[static_cast<std::size_t>(k)];
    for (int i = 0; i < kNodeVariables; ++i) {
      if (n.fixed(i)) continue;
      const double lo = n.x(i) - n.lower(i), hi = n.upper(i) - n.x(i);
      limit(lo, n.dx(i), alpha_primal);
      limit(hi, -n.dx(i), alpha_primal);
      limit(n.zl(i), n.dzl(i), alpha_dual);
      limit(n.zu(i), n.dzu(i), alpha_dual);
      directional -= mu * (n.dx(i) / lo - n.dx(i) / hi);
    }
    for (int c = 0; c < kPathConstraints; ++c) {
      limit(n.s(c), n.ds(c), alpha_primal);
      limit(n.nu(c), n.dnu(c), alpha_dual);
      directional -= mu * n.ds(c) / n.s(c);
    }
    directional += n.weight * n.jacobian.row(kOutCost).dot(n.dx);
  }
  directional += 2.0 * data.roll_weight * (nodes_[0].x(kRoll) - data.roll) * nodes_[0].dx(kRoll) +
                 2.0 * data.roll_rate_weight * (nodes_[0].x(kRollRate) - data.roll_rate) *
                     nodes_[0].dx(kRollRate);
  // Ipopt's filter line search: a step is taken when it reduces the constraint violation or
  // the barrier objective enough and no earlier iterate is better in both; close to
  // feasibility, with a descent direction, the barrier objective must decrease (Armijo).
  const double theta = constraint_violation(data, false);
  const double phi = objective(data, false) + mu * barrier(false);
  if (first) {
    theta_max_ = 1e4 * std::max(1.0, theta);
    theta_min_ = 1e-4 * std::max(1.0, theta);
  }
  alpha = alpha_primal;
  bool armijo_step = false;
  for (;;) {
    for (Node& n : nodes_) {
      n.x_trial = n.x + alpha * n.dx;
      n.s_trial = n.s + alpha * n.ds;
      stage_outputs(*data.stage, n.x_trial.data(), n.kappa, n.values_trial.data());
    }
    const double theta_trial = constraint_violation(data, true);
    const double phi_trial = objective(data, true) + mu * barrier(true);
    const bool switching = directional < 0.0 && alpha * std::pow(-directional, kSwitchPhi) >
                                                    std::pow(theta, kSwitchTheta);
    bool accept = false;
    if (std::isfinite(phi_trial) && theta_trial <= theta_max_) {
      if (switching && theta <= theta_min_) {
        armijo_step = true;
        accept = phi_trial <= phi + kArmijo * alpha * directional;
      } else {
        armijo_step = false;
        accept = theta_trial <= (1.0 - kGammaTheta) * theta || phi_trial <= phi - kGammaPhi * theta;
      }
      for (const auto& [f_theta, f_phi] : filter_) {
        if (theta_trial >= f_theta && phi_trial >= f_phi) accept = false;
      }
    }
    if (accept) break;
    alpha *= 0.5;
    if (alpha < kMinStep) return false;
  }
  if (!armijo_step) {
    if (filter_.size() == filter_.capacity()) filter_.clear();
    filter_.emplace_back((1.0 - kGammaTheta) * theta, phi - kGammaPhi * theta);
  }
  return true;
}

IpmReport StructuredIpm::solve(const NlpData& data, NlpPoint& point, const IpmSettings& settings) {
  IpmReport report;
  load(data, point, settings);
  double mu = settings.mu_init;
  filter_.clear();
  const double n_total = static_cast<double>(dims_.variables + dims_.constraints);
  for (;;) {
    // Ipopt's scaled optimality error: duals and complementarity relative to the multipliers'
    // size, so that large multipliers (exact penalties) do not stall convergence.
    double multipliers = 0.0;
    for (const Node& n : nodes_)
      multipliers += n.zl.lpNorm<1>() + n.zu.lpNorm<1>() + n.nu.lpNorm<1>();
    for (const RowBlock& b : blocks_) multipliers += b.y.lpNorm<1>();
    const double scale = std::max(100.0, multipliers / n_total) / 100.0;
    double dual = 0.0, primal = 0.0, complementarity = 0.0;
    residuals(data, 0.0, dual, primal, complementarity);
    report.kkt_error = std::max({dual / scale, primal, complementarity / scale});
    if (report.kkt_error <= settings.tolerance && dual <= settings.dual_tolerance &&
        primal <= settings.violation_tolerance &&
        complementarity <= settings.complementarity_tolerance) {
      report.outcome = IpmOutcome::kConverged;
      report.failure = "";
      store(data, point);
      return report;
    }
    for (;;) {
      residuals(data, mu, dual, primal, complementarity);
      if (std::max({dual / scale, primal, complementarity / scale}) > kBarrierTolerance * mu ||
          mu <= kMuMin)
        break;
      mu = std::max(kMuMin, std::min(kMuFactor * mu, std::pow(mu, kMuPower)));
      filter_.clear();  // a new barrier problem
    }
    if (report.iterations >= settings.max_iterations ||
        std::chrono::steady_clock::now() >= settings.deadline) {
      report.outcome = IpmOutcome::kCapped;
      report.failure = report.iterations >= settings.max_iterations
                           ? "the solver reached its iteration cap"
                           : "the solver ran out of time";
      store(data, point);
      return report;
    }
    // A step the line search cannot use is computed again with the nodes' blocks regularised
    // more (towards the gradient), a few times, before the solve gives up.
    double alpha_dual = 1.0;
    double alpha = 0.0;
    for (double forced_delta_w = 0.0;; forced_delta_w = std::max(1e-4, 100.0 * forced_delta_w)) {
      if (forced_delta_w > kMaxForcedDeltaW || !newton_step(data, mu, forced_delta_w)) {
        report.failure = "the solver could not make progress";
        return report;
      }
      if (line_search(data, mu, report.iterations == 0, alpha, alpha_dual)) break;
    }

    for (int k = 0; k < dims_.nodes; ++k) {
      Node& n = nodes_[static_cast<std::size_t>(k)];
      n.x = n.x_trial;
      n.s = n.s_trial;
      n.nu += alpha_dual * n.dnu;
      n.zl += alpha_dual * n.dzl;
      n.zu += alpha_dual * n.dzu;
      for (int i = 0; i < kNodeVariables; ++i) {
        if (n.fixed(i)) continue;
        const double lo = n.x(i) - n.lower(i), hi = n.upper(i) - n.x(i);
        n.zl(i) =
            std::clamp(n.zl(i), mu / (kMultiplierSafeguard * lo), kMultiplierSafeguard * mu / lo);
        n.zu(i) =
            std::clamp(n.zu(i), mu / (kMultiplierSafeguard * hi), kMultiplierSafeguard * mu / hi);
      }
    }
    for (RowBlock& b : blocks_) b.y += alpha * b.dy;
    evaluate_first_order(data);
    ++report.iterations;
  }
}

}  // namespace aras::cw::detail
