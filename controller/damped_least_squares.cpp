#include "controller/damped_least_squares.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "controller/parameter_error.h"

namespace controller {

void DlsParams::Validate() const {
  if (!(epsilon >= 0.0) || !std::isfinite(epsilon))
    throw ParameterError("epsilon", "expected a number >= 0");
  if (!(lambda_max >= 0.0) || !std::isfinite(lambda_max)) {
    throw ParameterError("lambda_max", "expected a number >= 0");
  }
  if (!(lambda >= 0.0) || !std::isfinite(lambda))
    throw ParameterError("lambda", "expected a number >= 0");
  if (!(rank_tolerance > 0.0)) throw ParameterError("rank_tolerance", "expected a number > 0");
}

namespace {

// lambda^2 from the smallest singular value (the rule in the header)
double Damping(double sigma_min, const DlsParams& params) {
  double lambda2 = params.lambda * params.lambda;
  if (sigma_min < params.epsilon && params.epsilon > 0.0) {
    const double ratio = sigma_min / params.epsilon;
    lambda2 += (1.0 - ratio * ratio) * params.lambda_max * params.lambda_max;
  }
  return lambda2;
}

}  // namespace

Eigen::Matrix3d InverseByCholesky3(const Eigen::Matrix3d& A) {
  // A = L L^T, column by column as Eigen's unblocked LLT (only the lower triangle is read)
  const double l00 = std::sqrt(A(0, 0));
  const double l10 = A(1, 0) / l00, l20 = A(2, 0) / l00;
  const double l11 = std::sqrt(A(1, 1) - l10 * l10);
  const double l21 = (A(2, 1) - l20 * l10) / l11;
  const double l22 = std::sqrt(A(2, 2) - (l20 * l20 + l21 * l21));
  // L L^T X = I, a column of I at a time, in the order of Eigen's triangular solves with a matrix
  // right-hand side: a panel of two rows by substitution (times the reciprocal of the diagonal),
  // the third row by the panel's product, then the same upwards with L^T
  const double r0 = 1.0 / l00, r1 = 1.0 / l11, r2 = 1.0 / l22;
  Eigen::Matrix3d X;
  for (int j = 0; j < 3; ++j) {
    double x0 = (j == 0 ? 1.0 : 0.0) * r0;
    double x1 = ((j == 1 ? 1.0 : 0.0) - x0 * l10) * r1;
    double x2 = ((j == 2 ? 1.0 : 0.0) - (l20 * x0 + l21 * x1)) * r2;
    x2 *= r2;
    x1 = (x1 - x2 * l21) * r1;
    x0 = (x0 - (l10 * x1 + l20 * x2)) * r0;
    X.col(j) << x0, x1, x2;
  }
  return X;
}

DampedPseudoInverse::DampedPseudoInverse(int rows)
    : JJt_(rows, rows),
      UD_(rows, rows),
      W_(rows, rows),
      inverse_(rows),
      eigen_(rows),
      cholesky_(rows) {
  // a first decomposition sets each solver's state, so copies of this object are well defined
  eigen_.compute(Eigen::MatrixXd::Identity(rows, rows));
  direct3_.computeDirect(Eigen::Matrix3d::Identity(), Eigen::EigenvaluesOnly);
  cholesky_.compute(Eigen::MatrixXd::Identity(rows, rows));
}

DlsInfo DampedPseudoInverse::Compute(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                     const DlsParams& params, Eigen::Ref<Eigen::MatrixXd> J_star) {
  // singular values of J from the eigenvalues of J J^T
  if (J.rows() <= 3) {
    // written out for tasks of up to 3 rows: each entry summed k = 0, 1, ... in turn, as Eigen's
    // coefficient-based product sums it at these sizes (the same values to the bit); the upper
    // triangle the lower's
    const Eigen::Index m = J.rows(), n = J.cols();
    for (Eigen::Index c = 0; c < m; ++c) {
      for (Eigen::Index r = c; r < m; ++r) {
        double sum = n > 0 ? J(r, 0) * J(c, 0) : 0.0;
        for (Eigen::Index k = 1; k < n; ++k) sum += J(r, k) * J(c, k);
        JJt_(r, c) = JJt_(c, r) = sum;
      }
    }
  } else {
    JJt_.noalias() = J * J.transpose();
  }
  DlsInfo info;
  if (JJt_.rows() == 1) {
    // one row: J J^T is its own eigenvalue, with eigenvector 1
    const double s2 = std::max(0.0, JJt_(0, 0));
    info.sigma_min = std::sqrt(s2);
    const double lambda2 = Damping(info.sigma_min, params);
    info.lambda = std::sqrt(lambda2);
    const double inverse =
        (lambda2 == 0.0 && s2 < params.rank_tolerance) ? 0.0 : 1.0 / (s2 + lambda2);
    J_star.noalias() = J.transpose() * inverse;
    return info;
  }
  const double s2_min = std::max(0.0, SmallestEigenvalue(JJt_));
  info.sigma_min = std::sqrt(s2_min);
  const double lambda2 = Damping(info.sigma_min, params);
  info.lambda = std::sqrt(lambda2);

  if (lambda2 > 0.0 || s2_min >= params.rank_tolerance) {
    // full rank or damped: J* = J^T (J J^T + lambda^2 I)^-1, by Cholesky
    JJt_.diagonal().array() += lambda2;
    if (JJt_.rows() == 3) {
      // a position task: Eigen's steps written out (InverseByCholesky3), the same values to the bit
      const Eigen::Matrix3d W = InverseByCholesky3(JJt_);
      // J^T W, each entry (e0 + e1) + e2 as Eigen's lazy product sums it (the same values to the
      // bit)
      for (int c = 0; c < 3; ++c) {
        for (Eigen::Index r = 0; r < J.cols(); ++r)
          J_star(r, c) = (J(0, r) * W(0, c) + J(1, r) * W(1, c)) + J(2, r) * W(2, c);
      }
      return info;
    }
    cholesky_.compute(JJt_);
    W_.setIdentity();
    cholesky_.solveInPlace(W_);
    J_star.noalias() = J.transpose() * W_;
    return info;
  }

  // truncated: J* = J^T U diag(1 / sigma^2, 0 where sigma^2 is below the tolerance) U^T
  eigen_.compute(JJt_);
  const auto& sigma2 = eigen_.eigenvalues();  // ascending
  for (int i = 0; i < sigma2.size(); ++i) {
    const double s2 = std::max(0.0, sigma2(i));
    inverse_(i) = s2 < params.rank_tolerance ? 0.0 : 1.0 / s2;
  }
  UD_ = eigen_.eigenvectors() * inverse_.asDiagonal();
  W_.noalias() = UD_ * eigen_.eigenvectors().transpose();
  J_star.noalias() = J.transpose() * W_;
  return info;
}

double DampedPseudoInverse::SmallestEigenvalue(const Eigen::MatrixXd& A) {
  // closed forms for 2 x 2 (det / the larger eigenvalue, which nothing cancels in) and 3 x 3
  // (Eigen's computeDirect: absolute error of order 1e-16 of the largest), the iterative solver
  // beyond
  if (A.rows() == 2) {
    const double a = A(0, 0), b = A(0, 1), d = A(1, 1);
    const double largest = 0.5 * (a + d + std::hypot(a - d, 2.0 * b));
    return largest > 0.0 ? (a * d - b * b) / largest : 0.0;
  }
  if (A.rows() == 3) {
    direct3_.computeDirect(Eigen::Matrix3d(A), Eigen::EigenvaluesOnly);
    return direct3_.eigenvalues()(0);
  }
  eigen_.compute(A, Eigen::EigenvaluesOnly);
  return eigen_.eigenvalues()(0);
}

}  // namespace controller
