// One block of the structured interior point's KKT factorization (structured_ipm.hpp),
//   [ W  B^T ]   W: a node's Hessian block (its barriers and inertia correction in), 13 x 13
//   [ B  -E  ]   B: the defect rows it enters; E: what eliminating the node before left on them,
// factored by two Choleskys when it can be, by Bunch-Kaufman when not. A minimum needs of the
// block the inertia (13 positive, its rows of B negative), and two Choleskys prove it at a
// fraction of the indefinite factorization's cost, eliminating either side first:
//   the dual side, when E is positive definite (it is whenever the node before was factored
//     so and its defects have full rank) and so is W + B^T E^-1 B: a node's Hessian block that
//     is indefinite on its own but not along what the defects let it do;
//   the primal side, when W is positive definite and so is E + B W^-1 B^T.
// Otherwise (E singular after the fixed initial state and at the terminal rows, an inertia
// correction still to find) Bunch-Kaufman factors the whole block and counts its inertia.
// Fixed storage: nothing allocates.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "small_triangular.hpp"
#include "symmetric_indefinite.hpp"

namespace aras::cw::detail {

class KktBlockFactor {
 public:
  static constexpr int kPrimal = 13;                                          // rows of W [-]
  static constexpr int kMaxDual = SymmetricIndefiniteFactor::kMax - kPrimal;  // rows of B [-]
  using Matrix = SymmetricIndefiniteFactor::Matrix;

  // Factors the leading size x size block of `a` (its lower triangle is read), whose first
  // kPrimal rows are W's; false when that block is singular or size is out of range.
  bool compute(const Matrix& a, int size);

  int positive() const { return path_ == Path::kGeneral ? general_.positive() : kPrimal; }
  int negative() const { return path_ == Path::kGeneral ? general_.negative() : dual_; }

  // Solves in place for the leading size rows of each column of `b`.
  template <int Columns>
  void solve(Eigen::Matrix<double, SymmetricIndefiniteFactor::kMax, Columns>& b) const {
    if (path_ == Path::kGeneral) {
      general_.solve(b);
      return;
    }
    // Column by column: each passes two factors, the primal and the dual side's, in turn.
    for (int c = 0; c < Columns; ++c) solve_column(b.col(c));
  }

  // out = a (block^-1)_primal a^T, for a of kPrimal columns: what eliminating this block leaves
  // on the rows of the next (the Riccati recursion's cost-to-go), from the factors themselves
  // rather than by solving for a's rows.
  template <class A, class Out>
  void primal_inverse_congruence(const Eigen::MatrixBase<A>& a, Out& out) const {
    constexpr int kRows = A::RowsAtCompileTime;
    Eigen::Matrix<double, kPrimal, kRows> t = a.transpose();
    if (path_ == Path::kGeneral) {
      Eigen::Matrix<double, SymmetricIndefiniteFactor::kMax, kRows> x;
      x.setZero();
      x.template topRows<kPrimal>() = t;
      general_.solve(x);
      out.noalias() = a.lazyProduct(x.template topRows<kPrimal>());
      return;
    }
    const auto& factor = path_ == Path::kDualFirst ? schur_primal_ : primal_;
    solve_lower_columns(factor.matrixLLT(), t);
    out.noalias() = t.transpose().lazyProduct(t);
    if (path_ == Path::kDualFirst || dual_ == 0) return;  // (block^-1)_primal = Q^-1, or W^-1
    // W^-1 - W^-1 B^T S^-1 B W^-1:  a W^-1 a^T - Z^T Z with Z = M^-1 V^T L^-1 a^T.
    Eigen::Matrix<double, Eigen::Dynamic, kRows, Eigen::ColMajor, kMaxDual, kRows> z =
        primal_coupling_.transpose().lazyProduct(t);
    solve_lower_columns(schur_.matrixLLT(), z);
    out.noalias() -= z.transpose().lazyProduct(z);
  }

 private:
  enum class Path { kPrimalFirst, kDualFirst, kGeneral };
  using Primal = Eigen::Matrix<double, kPrimal, kPrimal>;
  using Dual =
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxDual, kMaxDual>;
  using PrimalCoupling =
      Eigen::Matrix<double, kPrimal, Eigen::Dynamic, Eigen::ColMajor, kPrimal, kMaxDual>;
  using DualCoupling =
      Eigen::Matrix<double, Eigen::Dynamic, kPrimal, Eigen::ColMajor, kMaxDual, kPrimal>;

  template <class Column>
  void solve_column(Column x) const {
    auto f = x.template head<kPrimal>();
    auto g = x.segment(kPrimal, dual_);
    if (path_ == Path::kPrimalFirst) {
      // W x + B^T y = f, B x - E y = g:  S y = B W^-1 f - g,  x = W^-1 (f - B^T y);
      // with W = L L^T and V = L^-1 B^T, S = E + V^T V.
      solve_lower(primal_.matrixLLT(), f);
      if (dual_ > 0) {
        g = primal_coupling_.transpose().lazyProduct(f) - g;
        solve_cholesky(schur_.matrixLLT(), g);
        f -= primal_coupling_.lazyProduct(g);
      }
      solve_lower_transposed(primal_.matrixLLT(), f);
      return;
    }
    // Q x = f + B^T E^-1 g,  y = E^-1 (B x - g); with E = M M^T and U = M^-1 B, Q = W + U^T U.
    solve_lower(dual_factor_.matrixLLT(), g);  // M^-1 g
    f += dual_coupling_.transpose().lazyProduct(g);
    solve_cholesky(schur_primal_.matrixLLT(), f);
    g = dual_coupling_.lazyProduct(f) - g;
    solve_lower_transposed(dual_factor_.matrixLLT(), g);
  }
  bool primal_first(const Matrix& a);
  bool dual_first(const Matrix& a);

  Path path_ = Path::kGeneral;
  int dual_ = 0;
  Eigen::LLT<Primal> primal_;       // W = L L^T
  PrimalCoupling primal_coupling_;  // V = L^-1 B^T
  Dual schur_matrix_;               // E + V^T V
  Eigen::LLT<Dual> schur_;
  Eigen::LLT<Dual> dual_factor_;  // E = M M^T
  DualCoupling dual_coupling_;    // U = M^-1 B
  Primal schur_primal_matrix_;    // W + U^T U
  Eigen::LLT<Primal> schur_primal_;
  SymmetricIndefiniteFactor general_;
};

}  // namespace aras::cw::detail
