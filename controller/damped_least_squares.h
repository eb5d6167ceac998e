// Damped least-squares inverse (27): J* = J^T (J J^T + lambda^2 I)^-1.
//
// It minimises |xd - J qd|^2 + lambda^2 |qd|^2. Damping rule near singularities (Nakamura and
// Hanafusa; Chiaverini): with sigma_min the smallest singular value of J,
//   lambda^2 = 0                                         if sigma_min >= epsilon,
//   lambda^2 = (1 - (sigma_min / epsilon)^2) lambda_max^2  otherwise,
// so away from singularities J* is the exact pseudo-inverse J^+ and the projectors built from it
// are exact. A constant `lambda` (the paper's (27) as written, with no value given) adds
// lambda^2 everywhere. With lambda_max = 0 the singular directions (sigma^2 below rank_tolerance)
// are dropped instead: the truncated pseudo-inverse.
//
// sigma_min from the eigenvalues of J J^T (m x m, m the task dimension: closed form up to 3 x 3),
// then J* by a Cholesky factorization of J J^T + lambda^2 I; the truncated pseudo-inverse from the
// eigen-decomposition. In storage allocated at construction: Compute() does not allocate.
#pragma once

#include <Eigen/Dense>

namespace controller {

struct DlsParams {
  double epsilon = 0.04;          // singular value below which damping starts (task units / rad)
  double lambda_max = 0.04;       // damping at a singularity (same units)
  double rank_tolerance = 1e-12;  // sigma^2 treated as zero when lambda is zero
  double lambda = 0.0;            // constant damping added everywhere, as (27) writes it

  void Validate() const;  // throws ParameterError naming the key
};

struct DlsInfo {
  double sigma_min = 0.0;  // smallest singular value of J
  double lambda = 0.0;     // damping applied
};

// A^-1 of a symmetric positive definite 3 x 3 A by its Cholesky factor, in closed form: the
// values of Eigen::LLT<Matrix3d>(A).solve(Identity()) to the bit, without its general
// triangular-solve kernels (a test compares the two)
Eigen::Matrix3d InverseByCholesky3(const Eigen::Matrix3d& A);

class DampedPseudoInverse {
 public:
  explicit DampedPseudoInverse(int rows);  // rows: the task dimension

  // J is rows x cols; J_star receives the cols x rows damped inverse.
  DlsInfo Compute(const Eigen::Ref<const Eigen::MatrixXd>& J, const DlsParams& params,
                  Eigen::Ref<Eigen::MatrixXd> J_star);

 private:
  double SmallestEigenvalue(const Eigen::MatrixXd& A);

  Eigen::MatrixXd JJt_, UD_, W_;
  Eigen::VectorXd inverse_;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen_;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> direct3_;
  Eigen::LLT<Eigen::MatrixXd> cholesky_;
};

}  // namespace controller
