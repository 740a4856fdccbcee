#include "ocp.hpp"

#include <cstdint>

#include "stage_derivatives.hpp"

namespace aras::cw::detail {

StageSparsity::StageSparsity(const StageParameters& stage) {
  // Random points inside the variables' working range, with curvature, away from kinks.
  std::uint32_t seed = 12345u;
  auto random = [&seed](double lo, double hi) {
    seed = seed * 1664525u + 1013904223u;
    return lo + (hi - lo) * static_cast<double>(seed >> 8) / static_cast<double>(1u << 24);
  };
  StageHessian second_order;
  double z[kNodeVariables], values[kStageOutputs];
  double first[kStageOutputs * kNodeVariables], second[kNodeVariables * kNodeVariables];
  for (int trial = 0; trial < 4; ++trial) {
    for (int j = 0; j < kNodeVariables; ++j)
      z[j] = j == kSpeed ? random(5.0, 30.0) : random(0.1, 0.9);
    const double kappa = random(0.005, 0.02);
    stage_first_order(stage, z, kappa, values, first);
    for (int o = 0; o < kStageOutputs; ++o) {
      double weights[kStageOutputs] = {};
      weights[o] = 1.0;
      second_order.evaluate(stage, z, kappa, weights, second);
      for (int i = 0; i < kNodeVariables; ++i) {
        if (first[o * kNodeVariables + i] != 0.0) jacobian[o][i] = true;
        for (int j = 0; j <= i; ++j) {
          if (second[i * kNodeVariables + j] != 0.0) hessian[i][j] = true;
        }
      }
    }
  }
  // The soft initial roll and roll rate add to these diagonal entries at node 0.
  hessian[kRoll][kRoll] = hessian[kRollRate][kRollRate] = true;
  for (int i = 0; i < kNodeStates; ++i) {
    for (int j = 0; j < kNodeVariables; ++j) defect_row_nonzeros[i] += in_defect_row(i, j);
  }
  for (const int row : kTerminalRows) {
    for (int j = 0; j < kNodeVariables; ++j) terminal_nonzeros += jacobian[kOutDynamics + row][j];
  }
  for (int c = 0; c < kPathConstraints; ++c) {
    for (int j = 0; j < kNodeVariables; ++j) path_row_nonzeros[c] += jacobian[kOutEnvelope + c][j];
  }
  for (int i = 0; i < kNodeVariables; ++i) {
    for (int j = 0; j <= i; ++j) hessian_nonzeros += hessian[i][j];
  }
}

NlpDimensions::NlpDimensions(int node_count, const StageSparsity& sparsity)
    : nodes(node_count),
      variables(kNodeVariables * node_count),
      constraints(kNodeStates * (node_count - 1) + kPathConstraints * node_count +
                  kTerminalConstraints),
      hessian_nonzeros(sparsity.hessian_nonzeros * node_count) {
  int per_interval = 0;
  for (const int row : sparsity.defect_row_nonzeros) per_interval += 2 * row;
  int per_node = 0;
  for (const int row : sparsity.path_row_nonzeros) per_node += row;
  jacobian_nonzeros =
      per_interval * (node_count - 1) + per_node * node_count + sparsity.terminal_nonzeros;
}

}  // namespace aras::cw::detail
