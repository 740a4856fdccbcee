#include "symmetric_indefinite.hpp"

#include <cstddef>

// LAPACK (Debian's liblapack), Fortran calling convention with the hidden string lengths.
extern "C" {
void dsytrf_(const char* uplo, const int* n, double* a, const int* lda, int* ipiv, double* work,
             const int* lwork, int* info, std::size_t uplo_length);
void dsytrs_(const char* uplo, const int* n, const int* nrhs, const double* a, const int* lda,
             const int* ipiv, double* b, const int* ldb, int* info, std::size_t uplo_length);
}

namespace aras::cw::detail {

bool SymmetricIndefiniteFactor::compute(const Matrix& a, int size) {
  positive_ = negative_ = 0;
  size_ = 0;
  if (size < 1 || size > kMax) return false;
  factor_ = a;
  const int lda = kMax;
  const int lwork = static_cast<int>(work_.size());
  int info = 0;
  dsytrf_("L", &size, factor_.data(), &lda, pivots_.data(), work_.data(), &lwork, &info, 1);
  if (info != 0) return false;
  // D is block diagonal: a 1 x 1 pivot where ipiv(i) > 0, a 2 x 2 block where ipiv(i) < 0.
  for (int i = 0; i < size; ++i) {
    if (pivots_[static_cast<std::size_t>(i)] > 0) {
      (factor_(i, i) > 0.0 ? positive_ : negative_) += 1;
      continue;
    }
    const double a11 = factor_(i, i), a22 = factor_(i + 1, i + 1), a21 = factor_(i + 1, i);
    const double determinant = a11 * a22 - a21 * a21;
    if (determinant < 0.0) {
      ++positive_;
      ++negative_;
    } else {
      (a11 + a22 > 0.0 ? positive_ : negative_) += 2;
    }
    ++i;
  }
  size_ = size;
  return true;
}

void SymmetricIndefiniteFactor::solve(double* b, int columns) const {
  const int lda = kMax;
  int info = 0;
  dsytrs_("L", &size_, &columns, factor_.data(), &lda, pivots_.data(), b, &lda, &info, 1);
}

}  // namespace aras::cw::detail
