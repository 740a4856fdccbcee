#include "preview_nlp.hpp"

#include <algorithm>
#include <cmath>

namespace aras::cw::detail {

namespace {

constexpr double kInfinity = 2e19;  // Ipopt's default nlp_upper_bound_inf is 1e19

}  // namespace

PreviewNlp::PreviewNlp(int node_count, const StageParameters& stage)
    : sparsity_(stage),
      dims_(node_count, sparsity_),
      stage_values_(static_cast<std::size_t>(dims_.nodes * kStageOutputs)),
      stage_jacobians_(static_cast<std::size_t>(dims_.nodes * kStageOutputs * kNodeVariables)) {
  data_.kappa.resize(static_cast<std::size_t>(dims_.nodes));
  data_.lane_left.resize(static_cast<std::size_t>(dims_.nodes));
  data_.lane_right.resize(static_cast<std::size_t>(dims_.nodes));
  data_.lower.resize(static_cast<std::size_t>(dims_.variables));
  data_.upper.resize(static_cast<std::size_t>(dims_.variables));
  point_.x.resize(static_cast<std::size_t>(dims_.variables));
  point_.z_lower.resize(static_cast<std::size_t>(dims_.variables));
  point_.z_upper.resize(static_cast<std::size_t>(dims_.variables));
  point_.lambda.resize(static_cast<std::size_t>(dims_.constraints));
}

PreviewNlp::~PreviewNlp() = default;

double PreviewNlp::trapezoid_weight(int node) const {
  return (node == 0 || node == dims_.nodes - 1) ? 0.5 * data_.ds : data_.ds;
}

bool PreviewNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                              Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) {
  n = dims_.variables;
  m = dims_.constraints;
  nnz_jac_g = dims_.jacobian_nonzeros;
  nnz_h_lag = dims_.hessian_nonzeros;
  index_style = C_STYLE;
  return true;
}

bool PreviewNlp::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u,
                                 Ipopt::Index m, Ipopt::Number* g_l, Ipopt::Number* g_u) {
  std::copy_n(data_.lower.data(), n, x_l);
  std::copy_n(data_.upper.data(), n, x_u);
  const int defects = path_offset();
  const int path = kPathConstraints * dims_.nodes;
  std::fill_n(g_l, defects, 0.0);
  std::fill_n(g_u, defects, 0.0);
  std::fill_n(g_l + defects, path, -kInfinity);
  std::fill_n(g_u + defects, path, 1.0);
  for (int k = 0; k < dims_.nodes; ++k) {
    double* upper = g_u + defects + k * kPathConstraints + (kOutLane - kOutEnvelope);
    upper[0] = data_.lane_left[static_cast<std::size_t>(k)];
    upper[1] = -data_.lane_right[static_cast<std::size_t>(k)];
  }
  std::fill_n(g_l + terminal_offset(), m - terminal_offset(), 0.0);
  std::fill_n(g_u + terminal_offset(), m - terminal_offset(), 0.0);
  return true;
}

bool PreviewNlp::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                                    Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m,
                                    bool init_lambda, Ipopt::Number* lambda) {
  if (init_x) std::copy_n(point_.x.data(), n, x);
  if (init_z) {
    if (!point_.has_multipliers) return false;
    std::copy_n(point_.z_lower.data(), n, z_L);
    std::copy_n(point_.z_upper.data(), n, z_U);
  }
  if (init_lambda) {
    if (!point_.has_multipliers) return false;
    std::copy_n(point_.lambda.data(), m, lambda);
  }
  return true;
}

void PreviewNlp::evaluate_stages(const double* x) {
  for (int k = 0; k < dims_.nodes; ++k) {
    stage_first_order(*data_.stage, x + k * kNodeVariables,
                      data_.kappa[static_cast<std::size_t>(k)],
                      stage_values_.data() + k * kStageOutputs,
                      stage_jacobians_.data() + k * kStageOutputs * kNodeVariables);
  }
}

bool PreviewNlp::eval_f(Ipopt::Index, const Ipopt::Number* x, bool new_x,
                        Ipopt::Number& obj_value) {
  if (new_x) evaluate_stages(x);
  obj_value = 0.0;
  for (int k = 0; k < dims_.nodes; ++k) {
    obj_value +=
        trapezoid_weight(k) * stage_values_[static_cast<std::size_t>(k * kStageOutputs + kOutCost)];
  }
  const double roll_error = x[kRoll] - data_.roll;
  const double rate_error = x[kRollRate] - data_.roll_rate;
  obj_value += data_.roll_weight * roll_error * roll_error +
               data_.roll_rate_weight * rate_error * rate_error;
  return true;
}

bool PreviewNlp::eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool new_x,
                             Ipopt::Number* grad_f) {
  if (new_x) evaluate_stages(x);
  for (int k = 0; k < dims_.nodes; ++k) {
    const double weight = trapezoid_weight(k);
    const double* row = stage_jacobians_.data() + (k * kStageOutputs + kOutCost) * kNodeVariables;
    for (int j = 0; j < kNodeVariables; ++j) grad_f[k * kNodeVariables + j] = weight * row[j];
  }
  grad_f[kRoll] += 2.0 * data_.roll_weight * (x[kRoll] - data_.roll);
  grad_f[kRollRate] += 2.0 * data_.roll_rate_weight * (x[kRollRate] - data_.roll_rate);
  return true;
}

bool PreviewNlp::eval_g(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Index,
                        Ipopt::Number* g) {
  if (new_x) evaluate_stages(x);
  const double half = 0.5 * data_.ds;
  for (int k = 0; k + 1 < dims_.nodes; ++k) {
    const double* f0 = stage_values_.data() + k * kStageOutputs + kOutDynamics;
    const double* f1 = f0 + kStageOutputs;
    const double* x0 = x + k * kNodeVariables;
    const double* x1 = x0 + kNodeVariables;
    for (int i = 0; i < kNodeStates; ++i) {
      g[k * kNodeStates + i] = x1[i] - x0[i] - half * (f0[i] + f1[i]);
    }
  }
  double* path = g + path_offset();
  for (int k = 0; k < dims_.nodes; ++k) {
    const double* values = stage_values_.data() + k * kStageOutputs + kOutEnvelope;
    std::copy_n(values, kPathConstraints, path + k * kPathConstraints);
  }
  const double* last = stage_values_.data() + (dims_.nodes - 1) * kStageOutputs + kOutDynamics;
  for (int r = 0; r < kTerminalConstraints; ++r) g[terminal_offset() + r] = last[kTerminalRows[r]];
  return true;
}

bool PreviewNlp::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Index,
                            Ipopt::Index, Ipopt::Index* iRow, Ipopt::Index* jCol,
                            Ipopt::Number* values) {
  const int defects = kNodeStates * (dims_.nodes - 1);
  if (values == nullptr) {
    int e = 0;
    for (int k = 0; k + 1 < dims_.nodes; ++k) {
      for (int i = 0; i < kNodeStates; ++i) {
        for (int node = k; node <= k + 1; ++node) {
          for (int j = 0; j < kNodeVariables; ++j) {
            if (!sparsity_.in_defect_row(i, j)) continue;
            iRow[e] = k * kNodeStates + i;
            jCol[e++] = node * kNodeVariables + j;
          }
        }
      }
    }
    for (int k = 0; k < dims_.nodes; ++k) {
      for (int c = 0; c < kPathConstraints; ++c) {
        for (int j = 0; j < kNodeVariables; ++j) {
          if (!sparsity_.jacobian[kOutEnvelope + c][j]) continue;
          iRow[e] = defects + k * kPathConstraints + c;
          jCol[e++] = k * kNodeVariables + j;
        }
      }
    }
    for (int r = 0; r < kTerminalConstraints; ++r) {
      for (int j = 0; j < kNodeVariables; ++j) {
        if (!sparsity_.jacobian[kOutDynamics + kTerminalRows[r]][j]) continue;
        iRow[e] = terminal_offset() + r;
        jCol[e++] = (dims_.nodes - 1) * kNodeVariables + j;
      }
    }
    return true;
  }
  if (new_x) evaluate_stages(x);
  const double half = 0.5 * data_.ds;
  int e = 0;
  for (int k = 0; k + 1 < dims_.nodes; ++k) {
    const double* j0 = stage_jacobians_.data() + k * kStageOutputs * kNodeVariables;
    const double* j1 = j0 + kStageOutputs * kNodeVariables;
    for (int i = 0; i < kNodeStates; ++i) {
      for (int j = 0; j < kNodeVariables; ++j) {
        if (sparsity_.in_defect_row(i, j)) {
          values[e++] = (i == j ? -1.0 : 0.0) - half * j0[i * kNodeVariables + j];
        }
      }
      for (int j = 0; j < kNodeVariables; ++j) {
        if (sparsity_.in_defect_row(i, j)) {
          values[e++] = (i == j ? 1.0 : 0.0) - half * j1[i * kNodeVariables + j];
        }
      }
    }
  }
  for (int k = 0; k < dims_.nodes; ++k) {
    for (int c = 0; c < kPathConstraints; ++c) {
      const double* row =
          stage_jacobians_.data() + (k * kStageOutputs + kOutEnvelope + c) * kNodeVariables;
      for (int j = 0; j < kNodeVariables; ++j) {
        if (sparsity_.jacobian[kOutEnvelope + c][j]) values[e++] = row[j];
      }
    }
  }
  const double* last = stage_jacobians_.data() + (dims_.nodes - 1) * kStageOutputs * kNodeVariables;
  for (const int row : kTerminalRows) {
    const double* derivatives = last + (kOutDynamics + row) * kNodeVariables;
    for (int j = 0; j < kNodeVariables; ++j) {
      if (sparsity_.jacobian[kOutDynamics + row][j]) values[e++] = derivatives[j];
    }
  }
  return true;
}

bool PreviewNlp::eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number obj_factor,
                        Ipopt::Index, const Ipopt::Number* lambda, bool, Ipopt::Index,
                        Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  if (values == nullptr) {
    int e = 0;
    for (int k = 0; k < dims_.nodes; ++k) {
      for (int i = 0; i < kNodeVariables; ++i) {
        for (int j = 0; j <= i; ++j) {
          if (!sparsity_.hessian[i][j]) continue;
          iRow[e] = k * kNodeVariables + i;
          jCol[e++] = k * kNodeVariables + j;
        }
      }
    }
    return true;
  }
  const double half = 0.5 * data_.ds;
  const int defects = path_offset();
  double weights[kStageOutputs];
  double hessian[kNodeVariables * kNodeVariables];
  int e = 0;
  for (int k = 0; k < dims_.nodes; ++k) {
    // The node's share of the Lagrangian: its cost, the two defects it enters, its path rows.
    std::fill_n(weights, kStageOutputs, 0.0);
    for (int i = 0; i < kNodeStates; ++i) {
      double multiplier = 0.0;
      if (k > 0) multiplier += lambda[(k - 1) * kNodeStates + i];
      if (k + 1 < dims_.nodes) multiplier += lambda[k * kNodeStates + i];
      weights[kOutDynamics + i] = -half * multiplier;
    }
    weights[kOutCost] = obj_factor * trapezoid_weight(k);
    for (int c = 0; c < kPathConstraints; ++c) {
      weights[kOutEnvelope + c] = lambda[defects + k * kPathConstraints + c];
    }
    if (k + 1 == dims_.nodes) {
      for (int r = 0; r < kTerminalConstraints; ++r) {
        weights[kOutDynamics + kTerminalRows[r]] += lambda[terminal_offset() + r];
      }
    }

    stage_hessian_.evaluate(*data_.stage, x + k * kNodeVariables,
                            data_.kappa[static_cast<std::size_t>(k)], weights, hessian);
    for (int i = 0; i < kNodeVariables; ++i) {
      for (int j = 0; j <= i; ++j) {
        if (!sparsity_.hessian[i][j]) continue;
        double value = hessian[i * kNodeVariables + j];
        if (k == 0 && i == j && i == kRoll) value += 2.0 * obj_factor * data_.roll_weight;
        if (k == 0 && i == j && i == kRollRate) value += 2.0 * obj_factor * data_.roll_rate_weight;
        values[e++] = value;
      }
    }
  }
  return true;
}

bool PreviewNlp::intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index, Ipopt::Number,
                                       Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                       Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Index,
                                       const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  return std::chrono::steady_clock::now() < deadline_;
}

void PreviewNlp::finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n,
                                   const Ipopt::Number* x, const Ipopt::Number* z_L,
                                   const Ipopt::Number* z_U, Ipopt::Index m, const Ipopt::Number*,
                                   const Ipopt::Number* lambda, Ipopt::Number obj_value,
                                   const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  solution_valid_ = status == Ipopt::SUCCESS || status == Ipopt::STOP_AT_ACCEPTABLE_POINT;
  const bool capped = status == Ipopt::MAXITER_EXCEEDED || status == Ipopt::USER_REQUESTED_STOP ||
                      status == Ipopt::CPUTIME_EXCEEDED;
  const bool finite = std::all_of(x, x + n, [](double v) { return std::isfinite(v); }) &&
                      std::all_of(lambda, lambda + m, [](double v) { return std::isfinite(v); });
  iterate_usable_ = capped && finite;
  if (!solution_valid_ && !iterate_usable_) return;
  std::copy_n(x, n, point_.x.data());
  std::copy_n(z_L, n, point_.z_lower.data());
  std::copy_n(z_U, n, point_.z_upper.data());
  std::copy_n(lambda, m, point_.lambda.data());
  point_.objective = obj_value;
  point_.has_multipliers = true;
}

}  // namespace aras::cw::detail
