// The references the tests compare with, computed by Eigen's decompositions and compiled once
// (tests/support/linear_algebra.cpp): a decomposition instantiated in a test file was a third of
// its compile time.
#pragma once

#include <Eigen/Core>

namespace testing_support {

// the Moore-Penrose pseudo-inverse, by complete orthogonal decomposition
Eigen::MatrixXd PseudoInverse(const Eigen::MatrixXd& a);

// a = U diag(sigma) V^T with full U and V (Jacobi's one-sided SVD), sigma descending
struct SingularValueDecomposition {
  Eigen::MatrixXd U, V;
  Eigen::VectorXd sigma;
};
SingularValueDecomposition FullSvd(const Eigen::MatrixXd& a);

// a^-1 of a symmetric positive definite 3 x 3 a as Eigen's LLT solves it (a's lower triangle)
Eigen::Matrix3d LltInverse3(const Eigen::Matrix3d& a);

}  // namespace testing_support
