#include "controller/damped_least_squares.h"

#include <gtest/gtest.h>

#include <random>

#include "support/linear_algebra.h"
namespace controller {
namespace damped_least_squares_test {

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
    const Eigen::MatrixXd reference = testing_support::PseudoInverse(J);
    EXPECT_LT((Jp - reference).norm(), 1e-12);
  }
}

// Every task dimension (the one-row, the 2 x 2 and 3 x 3 closed forms, the iterative solver
// beyond), far from a singularity, near one (damped) and at one (truncated), against the SVD:
// J* = V diag(sigma / (sigma^2 + lambda^2)) U^T, lambda from the smallest singular value
TEST(DampedLeastSquares, EveryTaskDimensionMatchesTheSvdsDampedInverse) {
  const DlsParams params{0.04, 0.04, 1e-12};
  for (int m = 1; m <= 6; ++m) {
    for (unsigned seed = 0; seed < 10; ++seed) {
      for (double shrink : {1.0, 0.3, 0.0}) {  // the last row's own direction scaled
        Eigen::MatrixXd J = RandomMatrix(m, 7, 100 * m + seed);
        // make the last row nearly (or exactly) a combination of the others
        const Eigen::RowVectorXd own = J.row(m - 1);
        J.row(m - 1) = (m > 1 ? Eigen::RowVectorXd(0.5 * J.row(0)) : Eigen::RowVectorXd::Zero(7)) +
                       shrink * (seed % 2 ? 0.05 : 1.0) * own;
        const testing_support::SingularValueDecomposition svd = testing_support::FullSvd(J);
        const Eigen::VectorXd& sigma = svd.sigma;
        const double sigma_min = sigma(m - 1);
        double lambda2 = 0.0;
        if (sigma_min < params.epsilon) {
          const double r = sigma_min / params.epsilon;
          lambda2 = (1.0 - r * r) * params.lambda_max * params.lambda_max;
        }
        Eigen::MatrixXd reference = Eigen::MatrixXd::Zero(7, m);
        for (int i = 0; i < m; ++i) {
          if (sigma(i) * sigma(i) + lambda2 > 0.0)
            reference += sigma(i) / (sigma(i) * sigma(i) + lambda2) * svd.V.col(i) *
                         svd.U.col(i).transpose();
        }
        DampedPseudoInverse dls(m);
        Eigen::MatrixXd Jd(7, m);
        const DlsInfo info = dls.Compute(J, params, Jd);
        const std::string where = std::to_string(m) + " rows, seed " + std::to_string(seed) +
                                  ", shrink " + std::to_string(shrink);
        // sigma^2 from the eigenvalues of J J^T: to rounding of the largest
        EXPECT_NEAR(info.sigma_min * info.sigma_min, sigma_min * sigma_min,
                    1e-14 * sigma(0) * sigma(0))
            << where;
        EXPECT_NEAR(info.lambda * info.lambda, lambda2, 1e-12) << where;
        EXPECT_LT((Jd - reference).norm(), 1e-10 * (1.0 + reference.norm())) << where;
      }
    }
  }
  // and the truncated inverse (no damping) of an exactly rank-deficient J: its pseudo-inverse
  for (int m = 2; m <= 6; ++m) {
    Eigen::MatrixXd J = RandomMatrix(m, 7, 7 * m);
    J.row(m - 1) = 0.5 * J.row(0) - 0.25 * J.row(m - 2);
    DampedPseudoInverse dls(m);
    Eigen::MatrixXd Jd(7, m);
    dls.Compute(J, DlsParams{0.0, 0.0, 1e-12}, Jd);
    const Eigen::MatrixXd reference = testing_support::PseudoInverse(J);
    EXPECT_LT((Jd - reference).norm(), 1e-9 * reference.norm()) << m << " rows";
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

// The 3 x 3 closed form gives Eigen's LLT inverse to the bit (what the position tasks' J* was
// computed with before), for J J^T + lambda^2 I well and badly conditioned
TEST(DampedLeastSquares, TheThreeByThreeCholeskyInverseIsEigensToTheBit) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int compared = 0;
  for (double scale : {1.0, 1e-3, 30.0}) {
    for (double lambda2 : {0.0, 1e-9, 1.6e-3}) {
      for (int k = 0; k < 2000; ++k) {
        Eigen::Matrix<double, 3, 7> J;
        for (int i = 0; i < J.size(); ++i) J(i) = scale * u(rng);
        if (k % 4 == 0) J.row(2) = 0.5 * J.row(0) + 1e-4 * J.row(2);  // nearly singular
        Eigen::Matrix3d A = J * J.transpose();
        A.diagonal().array() += lambda2;
        const Eigen::Matrix3d ours = InverseByCholesky3(A);
        const Eigen::Matrix3d eigen = testing_support::LltInverse3(A);
        for (int i = 0; i < 9; ++i) ASSERT_EQ(ours(i), eigen(i)) << "matrix\n" << A;
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 18000);
  // and it is an inverse
  const Eigen::Matrix3d A = (Eigen::Matrix3d() << 4, 2, 0.6, 2, 5, 1, 0.6, 1, 3).finished();
  EXPECT_LT((A * InverseByCholesky3(A) - Eigen::Matrix3d::Identity()).norm(), 1e-15);
}

// Written out for 1- to 3-row tasks, J J^T and J^T W are Eigen's products to the bit: the damped
// inverse against the Eigen expressions it was computed with before (J J^T by Eigen's product,
// its smallest eigenvalue, the damping, then J^T (J J^T + lambda^2 I)^-1 by the LLT or, for one
// row, J^T / (J J^T + lambda^2)), far from and near singularities
TEST(DampedLeastSquares, OneToThreeRowTasksAreEigensExpressionsToTheBit) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const DlsParams params;  // epsilon = lambda_max = 0.04
  int compared = 0, damped = 0;
  for (int m = 1; m <= 3; ++m) {
    DampedPseudoInverse dls(m);
    Eigen::MatrixXd J(m, 7), ours(7, m);
    for (int k = 0; k < 3000; ++k) {
      const double scale = k % 3 == 0 ? 1e-2 : 1.0;  // small: below epsilon, damped
      for (int i = 0; i < J.size(); ++i) J(i) = scale * u(rng);
      if (m > 1 && k % 5 == 0)
        J.row(m - 1) = 0.5 * J.row(0) + 1e-3 * J.row(m - 1);  // nearly singular
      const DlsInfo info = dls.Compute(J, params, ours);
      Eigen::MatrixXd JJt = J * J.transpose();
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(JJt, Eigen::EigenvaluesOnly);
      const double s2 = m == 1   ? JJt(0, 0)
                        : m == 3 ? Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>()
                                       .computeDirect(Eigen::Matrix3d(JJt), Eigen::EigenvaluesOnly)
                                       .eigenvalues()(0)
                                 : std::max(0.0, eigen.eigenvalues()(0));
      ASSERT_NEAR(info.sigma_min, std::sqrt(std::max(0.0, s2)), 1e-12);
      // the header's damping rule
      double lambda2 = params.lambda * params.lambda;
      if (info.sigma_min < params.epsilon) {
        const double ratio = info.sigma_min / params.epsilon;
        lambda2 += (1.0 - ratio * ratio) * params.lambda_max * params.lambda_max;
      }
      damped += lambda2 > 0.0;
      JJt.diagonal().array() += lambda2;
      Eigen::MatrixXd expected(7, m);
      if (m == 1) {
        expected = J.transpose() * (1.0 / JJt(0, 0));
      } else if (m == 3) {
        expected = J.transpose().lazyProduct(testing_support::LltInverse3(JJt));
      } else {
        Eigen::MatrixXd W = Eigen::MatrixXd::Identity(m, m);
        Eigen::LLT<Eigen::MatrixXd>(JJt).solveInPlace(W);
        expected = J.transpose() * W;
      }
      for (int i = 0; i < expected.size(); ++i)
        ASSERT_EQ(ours(i), expected(i)) << m << " rows, trial " << k << ", J\n" << J;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 9000);
  EXPECT_GT(damped, 1000);  // the damped branch was compared too
}

}  // namespace damped_least_squares_test
}  // namespace controller
