// Substitution with a Cholesky factor L (the lower triangle of Eigen's LLT::matrixLLT()) for the
// structured interior point's small factors, at most 13 rows. Eigen's general triangular solver
// works by panels and matrix-vector products, whose set-up cost more than the substitution
// itself at these sizes: about a seventh of an iteration of the interior point, before these.
// With a fixed-size factor the loops' bounds are constants the compiler unrolls.
#pragma once

#include <Eigen/Core>

namespace aras::cw::detail {

// x = L^-1 x
template <class Factor, class Vector>
void solve_lower(const Eigen::MatrixBase<Factor>& l, Eigen::MatrixBase<Vector>& x) {
  const Eigen::Index n = l.rows();
  for (Eigen::Index i = 0; i < n; ++i) {
    double value = x(i);
    for (Eigen::Index j = 0; j < i; ++j) value -= l(i, j) * x(j);
    x(i) = value / l(i, i);
  }
}

// x = L^-T x
template <class Factor, class Vector>
void solve_lower_transposed(const Eigen::MatrixBase<Factor>& l, Eigen::MatrixBase<Vector>& x) {
  const Eigen::Index n = l.rows();
  for (Eigen::Index i = n - 1; i >= 0; --i) {
    double value = x(i);
    for (Eigen::Index j = i + 1; j < n; ++j) value -= l(j, i) * x(j);
    x(i) = value / l(i, i);
  }
}

// x = (L L^T)^-1 x
template <class Factor, class Vector>
void solve_cholesky(const Eigen::MatrixBase<Factor>& l, Eigen::MatrixBase<Vector>& x) {
  solve_lower(l, x);
  solve_lower_transposed(l, x);
}

// x = L^-1 x for a matrix x: row by row, so that its columns' substitutions, independent of
// each other, overlap instead of each waiting on its own divisions.
template <class Factor, class Columns>
void solve_lower_columns(const Eigen::MatrixBase<Factor>& l, Eigen::MatrixBase<Columns>& x) {
  const Eigen::Index n = l.rows();
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < i; ++j) x.row(i) -= l(i, j) * x.row(j);
    x.row(i) *= 1.0 / l(i, i);
  }
}

}  // namespace aras::cw::detail
