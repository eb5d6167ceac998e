#include "controller/damped_least_squares.h"

#include <gtest/gtest.h>

#include <random>

namespace controller {
namespace {

Eigen::MatrixXd RandomMatrix(int m, int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd J(m, n);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) J(i, j) = u(rng);
  return J;
}

TEST(DampedLeastSquares, FarFromSingularIsThePseudoInverseWithItsFourProperties) {
  for (unsigned seed = 0; seed < 20; ++seed) {
    const Eigen::MatrixXd J = RandomMatrix(3, 7, seed);
    DampedPseudoInverse dls(3);
    Eigen::MatrixXd Jp(7, 3);
    const DlsInfo info = dls.Compute(J, DlsParams{0.01, 0.05, 1e-12}, Jp);
    ASSERT_GT(info.sigma_min, 0.01);
    EXPECT_EQ(info.lambda, 0.0);
    // (5): J J+ J = J, J+ J J+ = J+, (J J+)^T = J J+, (J+ J)^T = J+ J
    EXPECT_LT((J * Jp * J - J).norm(), 1e-12);
    EXPECT_LT((Jp * J * Jp - Jp).norm(), 1e-12);
    EXPECT_LT((J * Jp - (J * Jp).transpose()).norm(), 1e-12);
    EXPECT_LT((Jp * J - (Jp * J).transpose()).norm(), 1e-12);
    // against an independent computation: the SVD's pseudo-inverse
    const Eigen::MatrixXd reference = J.completeOrthogonalDecomposition().pseudoInverse();
    EXPECT_LT((Jp - reference).norm(), 1e-12);
  }
}

TEST(DampedLeastSquares, KnownJacobianHasClosedFormDampedInverse) {
  // J = diag(2, s) padded with a zero column: J* = diag(2/(4 + l^2), s/(s^2 + l^2))^T
  const double s = 0.01, eps = 0.1, lambda_max = 0.2;
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(2, 3);
  J(0, 0) = 2.0;
  J(1, 1) = s;
  DampedPseudoInverse dls(2);
  Eigen::MatrixXd Jd(3, 2);
  const DlsInfo info = dls.Compute(J, DlsParams{eps, lambda_max, 1e-12}, Jd);
  const double l2 = (1.0 - (s / eps) * (s / eps)) * lambda_max * lambda_max;
  EXPECT_NEAR(info.sigma_min, s, 1e-15);
  EXPECT_NEAR(info.lambda * info.lambda, l2, 1e-15);
  EXPECT_NEAR(Jd(0, 0), 2.0 / (4.0 + l2), 1e-14);
  EXPECT_NEAR(Jd(1, 1), s / (s * s + l2), 1e-14);
  EXPECT_NEAR(Jd(2, 0), 0.0, 1e-15);
  EXPECT_NEAR(Jd(0, 1), 0.0, 1e-15);
  // damping bounds the joint speed that a task speed asks for: |J*| <= 1 / (2 lambda)
  EXPECT_LE(Jd(1, 1), 1.0 / (2.0 * info.lambda) + 1e-12);
}

TEST(DampedLeastSquares, ExactlySingularRowIsDroppedWithoutDamping) {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(2, 3);
  J(0, 0) = 1.0;  // second row is zero
  DampedPseudoInverse dls(2);
  Eigen::MatrixXd Jd(3, 2);
  dls.Compute(J, DlsParams{0.0, 0.0, 1e-12}, Jd);
  EXPECT_TRUE(Jd.allFinite());
  EXPECT_NEAR(Jd(0, 0), 1.0, 1e-15);
  EXPECT_NEAR(Jd.col(1).norm(), 0.0, 1e-15);
}

}  // namespace
}  // namespace controller
