#include "kkt_block_factor.hpp"

namespace aras::cw::detail {

bool KktBlockFactor::compute(const Matrix& a, int size) {
  path_ = Path::kGeneral;
  dual_ = size - kPrimal;
  if (dual_ >= 0 && dual_ <= kMaxDual) {
    if (dual_ > 0 && dual_first(a)) {
      path_ = Path::kDualFirst;
      return true;
    }
    if (primal_first(a)) {
      path_ = Path::kPrimalFirst;
      return true;
    }
  }
  return general_.compute(a, size);
}

bool KktBlockFactor::primal_first(const Matrix& a) {
  primal_.compute(a.topLeftCorner<kPrimal, kPrimal>());
  if (primal_.info() != Eigen::Success) return false;
  if (dual_ == 0) return true;
  primal_coupling_ = a.block(kPrimal, 0, dual_, kPrimal).transpose();
  solve_lower_columns(primal_.matrixLLT(), primal_coupling_);
  // Small products coefficient by coefficient (lazyProduct): Eigen's blocked product packs.
  schur_matrix_ = primal_coupling_.transpose().lazyProduct(primal_coupling_) -
                  a.block(kPrimal, kPrimal, dual_, dual_);
  schur_.compute(schur_matrix_);
  return schur_.info() == Eigen::Success;
}

bool KktBlockFactor::dual_first(const Matrix& a) {
  dual_factor_.compute(-a.block(kPrimal, kPrimal, dual_, dual_));
  if (dual_factor_.info() != Eigen::Success) return false;
  dual_coupling_ = a.block(kPrimal, 0, dual_, kPrimal);
  solve_lower_columns(dual_factor_.matrixLLT(), dual_coupling_);
  schur_primal_matrix_ =
      a.topLeftCorner<kPrimal, kPrimal>() + dual_coupling_.transpose().lazyProduct(dual_coupling_);
  schur_primal_.compute(schur_primal_matrix_);
  return schur_primal_.info() == Eigen::Success;
}

}  // namespace aras::cw::detail
