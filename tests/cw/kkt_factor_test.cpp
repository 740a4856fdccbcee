// The structured interior point's small factorizations: Bunch-Kaufman on symmetric indefinite
// matrices, and the KKT block's three ways (dual side first, primal side first, Bunch-Kaufman),
// each against a dense solve, a dense inverse and the eigenvalues' signs.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "kkt_block_factor.hpp"
#include "symmetric_indefinite.hpp"

namespace aras::cw::detail {
namespace {

using Matrix = SymmetricIndefiniteFactor::Matrix;
using Dense = Eigen::MatrixXd;
using Rhs = Eigen::Matrix<double, SymmetricIndefiniteFactor::kMax, 3>;

struct Inertia {
  int positive = 0, negative = 0;
};

Inertia eigenvalue_signs(const Dense& a) {
  Inertia inertia;
  const Eigen::VectorXd values = Eigen::SelfAdjointEigenSolver<Dense>(a).eigenvalues();
  for (const double v : values) (v > 0.0 ? inertia.positive : inertia.negative) += 1;
  return inertia;
}

Matrix embed(const Dense& a) {
  Matrix m = Matrix::Zero();
  m.topLeftCorner(a.rows(), a.cols()) = a;
  return m;
}

Dense random_symmetric(std::mt19937& rng, int size) {
  std::normal_distribution<double> normal;
  Dense a(size, size);
  for (int i = 0; i < size; ++i) {
    for (int j = 0; j <= i; ++j) a(i, j) = a(j, i) = normal(rng);
  }
  return a;
}

// Solves a x = b with `factor` for three right-hand sides and checks the residual and the
// inertia against the dense matrix.
template <class Factor>
void expect_solves(const Factor& factor, const Dense& a, std::mt19937& rng) {
  const int n = static_cast<int>(a.rows());
  std::normal_distribution<double> normal;
  Rhs b = Rhs::Zero();
  for (int c = 0; c < 3; ++c) {
    for (int i = 0; i < n; ++i) b(i, c) = normal(rng);
  }
  Rhs x = b;
  factor.solve(x);
  const Dense residual = a * x.topRows(n) - b.topRows(n);
  EXPECT_LT(residual.lpNorm<Eigen::Infinity>(), 1e-9 * (1.0 + a.lpNorm<Eigen::Infinity>()) *
                                                    (1.0 + x.topRows(n).lpNorm<Eigen::Infinity>()));
  const Inertia expected = eigenvalue_signs(a);
  EXPECT_EQ(factor.positive(), expected.positive);
  EXPECT_EQ(factor.negative(), expected.negative);
}

TEST(SymmetricIndefiniteFactor, SolvesAndCountsTheInertiaOfRandomMatrices) {
  std::mt19937 rng(3);
  for (int size = 1; size <= SymmetricIndefiniteFactor::kMax; ++size) {
    for (int trial = 0; trial < 5; ++trial) {
      const Dense a = random_symmetric(rng, size);
      SymmetricIndefiniteFactor factor;
      ASSERT_TRUE(factor.compute(embed(a), size));
      expect_solves(factor, a, rng);
    }
  }
}

TEST(SymmetricIndefiniteFactor, TakesTwoByTwoPivotsWhereTheDiagonalIsZero) {
  std::mt19937 rng(5);
  // A KKT matrix [H B^T; B 0]: no 1 x 1 pivot on its zero diagonal is usable.
  Dense a = Dense::Zero(12, 12);
  a.topLeftCorner(8, 8) = random_symmetric(rng, 8);
  a.block(8, 0, 4, 8) = Dense::Random(4, 8);
  a.block(0, 8, 8, 4) = a.block(8, 0, 4, 8).transpose();
  SymmetricIndefiniteFactor factor;
  ASSERT_TRUE(factor.compute(embed(a), 12));
  expect_solves(factor, a, rng);
  Dense swap = Dense::Zero(2, 2);
  swap(0, 1) = swap(1, 0) = 1.0;
  ASSERT_TRUE(factor.compute(embed(swap), 2));
  expect_solves(factor, swap, rng);
}

TEST(SymmetricIndefiniteFactor, RefusesASingularMatrixAndABadSize) {
  SymmetricIndefiniteFactor factor;
  EXPECT_FALSE(factor.compute(Matrix::Zero(), 4));
  EXPECT_FALSE(factor.compute(Matrix::Identity(), 0));
  EXPECT_FALSE(factor.compute(Matrix::Identity(), SymmetricIndefiniteFactor::kMax + 1));
}

// A KKT block [W B^T; B -E] with the given W and E and a random B of `dual` rows.
Dense kkt_block(std::mt19937& rng, const Dense& w, const Dense& e) {
  const int primal = KktBlockFactor::kPrimal, dual = static_cast<int>(e.rows());
  Dense a = Dense::Zero(primal + dual, primal + dual);
  a.topLeftCorner(primal, primal) = w;
  Dense b(dual, primal);
  std::normal_distribution<double> normal;
  for (int i = 0; i < dual; ++i) {
    for (int j = 0; j < primal; ++j) b(i, j) = normal(rng);
  }
  a.block(primal, 0, dual, primal) = b;
  a.block(0, primal, primal, dual) = b.transpose();
  a.bottomRightCorner(dual, dual) = -e;
  return a;
}

Dense positive_definite(std::mt19937& rng, int size) {
  const Dense r = random_symmetric(rng, size);
  return r * r.transpose() + Dense::Identity(size, size);
}

TEST(KktBlockFactor, SolvesEachKindOfBlock) {
  std::mt19937 rng(9);
  const int primal = KktBlockFactor::kPrimal;
  for (const int dual : {0, 8, 10}) {
    for (int trial = 0; trial < 5; ++trial) {
      // Both sides definite (dual side first); E singular, W definite (primal side first);
      // W indefinite and E singular (Bunch-Kaufman); W indefinite along the defects too.
      Dense singular = Dense::Zero(dual, dual);
      if (dual > 2) singular.topLeftCorner(dual - 2, dual - 2) = positive_definite(rng, dual - 2);
      const Dense indefinite = random_symmetric(rng, primal);
      const Dense blocks[] = {
          kkt_block(rng, positive_definite(rng, primal), positive_definite(rng, dual)),
          kkt_block(rng, positive_definite(rng, primal), singular),
          kkt_block(rng, indefinite, singular),
          kkt_block(rng, indefinite - 10.0 * Dense::Identity(primal, primal),
                    positive_definite(rng, dual)),
      };
      for (const Dense& a : blocks) {
        KktBlockFactor factor;
        ASSERT_TRUE(factor.compute(embed(a), primal + dual));
        expect_solves(factor, a, rng);
        // What eliminating the block leaves on the next one's rows: c (a^-1)_primal c^T.
        const Eigen::Matrix<double, 8, KktBlockFactor::kPrimal> c =
            Eigen::Matrix<double, 8, KktBlockFactor::kPrimal>::Random();
        Eigen::Matrix<double, 8, 8> congruence;
        factor.primal_inverse_congruence(c, congruence);
        const Dense expected = c * a.inverse().topLeftCorner(primal, primal) * c.transpose();
        EXPECT_LT((congruence - expected).lpNorm<Eigen::Infinity>(),
                  1e-9 * (1.0 + expected.lpNorm<Eigen::Infinity>()));
      }
    }
  }
}

}  // namespace
}  // namespace aras::cw::detail
