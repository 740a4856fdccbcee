#include "symmetric_indefinite.hpp"

#include <cmath>
#include <utility>

namespace aras::cw::detail {

namespace {

// Bunch and Kaufman's pivot threshold, (1 + sqrt(17)) / 8: it bounds the growth of the factor's
// entries as partial pivoting does for LU [-].
constexpr double kAlpha = 0.6403882032022076;

}  // namespace

// The factorization P A P^T = L D L^T by diagonal pivoting (Bunch-Kaufman, as LAPACK's dsytf2
// on the lower triangle), with 1 x 1 and 2 x 2 pivots: L below the diagonal, D on it (and on the
// subdiagonal of a 2 x 2 block), the interchanges in pivots_ (k, or -(k + 1) for both rows of a
// 2 x 2 block). Written out for these sizes: a BLAS call per column costs more than its work.
bool SymmetricIndefiniteFactor::compute(const Matrix& a, int size) {
  positive_ = negative_ = 0;
  size_ = 0;
  if (size < 1 || size > kMax) return false;
  factor_ = a;
  Matrix& f = factor_;
  const int n = size;
  for (int k = 0; k < n;) {
    int step = 1;
    int pivot = k;
    const double diagonal = std::abs(f(k, k));
    int largest = k;
    double column_max = 0.0;
    for (int i = k + 1; i < n; ++i) {
      if (std::abs(f(i, k)) > column_max) {
        column_max = std::abs(f(i, k));
        largest = i;
      }
    }
    if (std::max(diagonal, column_max) == 0.0) return false;  // singular
    if (diagonal < kAlpha * column_max) {
      double row_max = 0.0;  // the largest off-diagonal entry of row and column `largest`
      for (int j = k; j < largest; ++j) row_max = std::max(row_max, std::abs(f(largest, j)));
      for (int i = largest + 1; i < n; ++i) row_max = std::max(row_max, std::abs(f(i, largest)));
      if (diagonal >= kAlpha * column_max * (column_max / row_max)) {
        pivot = k;
      } else if (std::abs(f(largest, largest)) >= kAlpha * row_max) {
        pivot = largest;
      } else {
        pivot = largest;
        step = 2;
      }
    }
    // Interchange rows and columns kk and pivot of the trailing block, lower triangle.
    const int kk = k + step - 1;
    if (pivot != kk) {
      for (int i = pivot + 1; i < n; ++i) std::swap(f(i, kk), f(i, pivot));
      for (int j = kk + 1; j < pivot; ++j) std::swap(f(j, kk), f(pivot, j));
      std::swap(f(kk, kk), f(pivot, pivot));
      if (step == 2) std::swap(f(k + 1, k), f(pivot, k));
    }
    if (step == 1) {
      const double inverse = 1.0 / f(k, k);
      for (int j = k + 1; j < n; ++j) {
        f.col(j).segment(j, n - j) -= (inverse * f(j, k)) * f.col(k).segment(j, n - j);
      }
      for (int i = k + 1; i < n; ++i) f(i, k) *= inverse;
      pivots_[static_cast<std::size_t>(k)] = pivot;
      (f(k, k) > 0.0 ? positive_ : negative_) += 1;
    } else {
      const double a21 = f(k + 1, k);
      const double d11 = f(k + 1, k + 1) / a21;
      const double d22 = f(k, k) / a21;
      const double d21 = 1.0 / (d11 * d22 - 1.0) / a21;
      for (int j = k + 2; j < n; ++j) {
        const double wk = d21 * (d11 * f(j, k) - f(j, k + 1));
        const double wk1 = d21 * (d22 * f(j, k + 1) - f(j, k));
        f.col(j).segment(j, n - j) -=
            wk * f.col(k).segment(j, n - j) + wk1 * f.col(k + 1).segment(j, n - j);
        f(j, k) = wk;
        f(j, k + 1) = wk1;
      }
      pivots_[static_cast<std::size_t>(k)] = pivots_[static_cast<std::size_t>(k + 1)] =
          -(pivot + 1);
      // A 2 x 2 pivot of negative determinant has one eigenvalue of each sign.
      const double determinant = f(k, k) * f(k + 1, k + 1) - a21 * a21;
      if (determinant < 0.0) {
        ++positive_;
        ++negative_;
      } else {
        (f(k, k) + f(k + 1, k + 1) > 0.0 ? positive_ : negative_) += 2;
      }
    }
    k += step;
  }
  size_ = size;
  return true;
}

void SymmetricIndefiniteFactor::solve(double* b, int columns) const {
  const Matrix& f = factor_;
  const int n = size_;
  for (int c = 0; c < columns; ++c) {
    double* x = b + c * kMax;
    // The column's updates as Eigen segments: vectorised, as loops over raw pointers that may
    // alias the factor are not.
    Eigen::Map<Eigen::Matrix<double, kMax, 1>> column(x);
    const auto below = [&f, n](int k, int from) { return f.col(k).segment(from, n - from); };
    const auto rest = [&column, n](int from) { return column.segment(from, n - from); };
    // L D y = P b, forwards.
    for (int k = 0; k < n;) {
      const int pivot = pivots_[static_cast<std::size_t>(k)];
      if (pivot >= 0) {
        if (pivot != k) std::swap(x[k], x[pivot]);
        rest(k + 1) -= x[k] * below(k, k + 1);
        x[k] /= f(k, k);
        k += 1;
        continue;
      }
      const int other = -pivot - 1;
      if (other != k + 1) std::swap(x[k + 1], x[other]);
      rest(k + 2) -= x[k] * below(k, k + 2) + x[k + 1] * below(k + 1, k + 2);
      const double a21 = f(k + 1, k);
      const double a11 = f(k, k) / a21, a22 = f(k + 1, k + 1) / a21;
      const double denominator = a11 * a22 - 1.0;
      const double x1 = x[k] / a21, x2 = x[k + 1] / a21;
      x[k] = (a22 * x1 - x2) / denominator;
      x[k + 1] = (a11 * x2 - x1) / denominator;
      k += 2;
    }
    // L^T P x = y, backwards.
    for (int k = n - 1; k >= 0;) {
      const int pivot = pivots_[static_cast<std::size_t>(k)];
      x[k] -= below(k, k + 1).dot(rest(k + 1));
      if (pivot >= 0) {
        if (pivot != k) std::swap(x[k], x[pivot]);
        k -= 1;
        continue;
      }
      x[k - 1] -= below(k - 1, k + 1).dot(rest(k + 1));
      const int other = -pivot - 1;
      if (other != k) std::swap(x[k], x[other]);
      k -= 2;
    }
  }
}

}  // namespace aras::cw::detail
