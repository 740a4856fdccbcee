// A small symmetric indefinite matrix factored by Bunch-Kaufman diagonal pivoting, with its
// inertia: the KKT blocks of the structured interior point (kkt_block_factor.hpp) whose Hessian
// part is not positive definite along the defects. Fixed storage: factoring and solving
// allocate nothing.
#pragma once

#include <Eigen/Core>
#include <array>

namespace aras::cw::detail {

class SymmetricIndefiniteFactor {
 public:
  static constexpr int kMax = 23;  // rows at most [-]
  using Matrix = Eigen::Matrix<double, kMax, kMax>;

  // Factors the leading size x size block of `a` (its lower triangle is read); false when that
  // block is singular or size is out of range.
  bool compute(const Matrix& a, int size);

  // The factored block's eigenvalue signs (Sylvester: those of its block-diagonal factor) [-].
  int positive() const { return positive_; }
  int negative() const { return negative_; }

  // Solves in place for the leading `size` rows of each column of `b`.
  template <int Columns>
  void solve(Eigen::Matrix<double, kMax, Columns>& b) const {
    solve(b.data(), Columns);
  }

 private:
  void solve(double* b, int columns) const;

  Matrix factor_;
  std::array<int, kMax> pivots_{};
  int size_ = 0;
  int positive_ = 0;
  int negative_ = 0;
};

}  // namespace aras::cw::detail
