#include "support/linear_algebra.h"

#include <Eigen/Dense>

namespace testing_support {

Eigen::MatrixXd PseudoInverse(const Eigen::MatrixXd& a) {
  return a.completeOrthogonalDecomposition().pseudoInverse();
}

SingularValueDecomposition FullSvd(const Eigen::MatrixXd& a) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
  return {svd.matrixU(), svd.matrixV(), svd.singularValues()};
}

Eigen::Matrix3d LltInverse3(const Eigen::Matrix3d& a) {
  return Eigen::LLT<Eigen::Matrix3d>(a).solve(Eigen::Matrix3d::Identity());
}

}  // namespace testing_support
