#include "controller/task_priority.h"

#include <algorithm>
#include <stdexcept>

namespace controller {
namespace {

// out = A x, summed from zero column after column in every row, as Eigen's column-major
// matrix-vector kernel does for fewer than 128 columns (the same values to the bit), without the
// kernel's call and set-up at a task stack's sizes
void Product(const Eigen::MatrixXd& A, const Eigen::VectorXd& x, Eigen::VectorXd& out) {
  const Eigen::Index rows = A.rows(), cols = A.cols();
  const double* a = A.data();
  double* o = out.data();
  for (Eigen::Index r = 0; r < rows; ++r) o[r] = 0.0;
  for (Eigen::Index c = 0; c < cols; ++c) {
    const double xc = x(c);
    for (Eigen::Index r = 0; r < rows; ++r) o[r] += a[r + c * rows] * xc;
  }
}

}  // namespace

TaskPrioritySolver::TaskPrioritySolver(int n, const std::vector<int>& dims, const DlsParams& dls)
    : n_(n),
      dims_(dims),
      dls_(dls),
      P_(n, n),
      P_first_(n, n),
      P_last_(n, n),
      partial_(n, dims.size()),
      delta_(n),
      reports_(dims.size()),
      saturation_(std::max(dims.empty() ? 1 : dims[0], 1), n, dls),
      target_(std::max(dims.empty() ? 1 : dims[0], 1)),
      unsaturated_(n) {
  if (dims.empty()) throw std::invalid_argument("the task stack has no level");
  for (size_t i = 0; i < dims.size(); ++i) {
    const int m = dims[i];
    if (m < 0 || m > n) throw std::invalid_argument("task dimension out of range");
    if (m == 0 && i + 1 != dims.size()) {
      throw std::invalid_argument("a joint-space level leaves no null space: it must be last");
    }
    const int rows = std::max(m, 1);
    inverses_.emplace_back(rows);
    Jbar_.emplace_back(rows, n);
    Jstar_.emplace_back(n, rows);
    residual_.emplace_back(m == 0 ? n : m);  // a joint-space level's xd - qd has n rows
  }
}

std::vector<LevelInput> TaskPrioritySolver::MakeInputs() const {
  std::vector<LevelInput> inputs(dims_.size());
  for (size_t i = 0; i < dims_.size(); ++i) {
    inputs[i].joint_space = dims_[i] == 0;
    const int m = inputs[i].joint_space ? n_ : dims_[i];
    inputs[i].J = Eigen::MatrixXd::Zero(inputs[i].joint_space ? 0 : m, n_);
    inputs[i].xd = Eigen::VectorXd::Zero(m);
  }
  return inputs;
}

void TaskPrioritySolver::Solve(const std::vector<LevelInput>& levels, const Eigen::VectorXd& lower,
                               const Eigen::VectorXd& upper, Eigen::VectorXd& qd) {
  qd.setZero();
  P_.setIdentity();
  for (size_t i = 0; i < dims_.size(); ++i) {
    const LevelInput& level = levels[i];
    LevelReport& report = reports_[i];
    if (i + 1 == dims_.size()) P_last_ = P_;
    if (dims_[i] == 0) {
      // joint-space level: Jbar = P, Jbar^+ = P
      residual_[i] = level.xd - qd;
      Product(P_, residual_[i], delta_);
      report.dls = DlsInfo{};
      P_.setZero();
    } else {
      // Jbar = J P (J itself under the first level's P = I), delta = Jbar* (xd - J qd),
      // P -= Jbar* Jbar
      if (i == 0) {
        Jbar_[i] = level.J;
      } else if (dims_[i] == 1) {
        // a one-row level (the wag): each entry of J P summed k = 0, 1, ... from the first
        // product, as Eigen's coefficient-based product sums a row vector's (the same values to
        // the bit, as a probe against Eigen 3.4 found; a joint's own row is a unit row, whose
        // products any order sums exactly), without its set-up
        const double* j_row = level.J.data();
        for (Eigen::Index c = 0; c < n_; ++c) {
          const double* p = P_.col(c).data();
          double sum = j_row[0] * p[0];
          for (Eigen::Index k = 1; k < n_; ++k) sum += j_row[k] * p[k];
          Jbar_[i](0, c) = sum;
        }
      } else {
        Jbar_[i].noalias() = level.J * P_;
      }
      report.dls = inverses_[i].Compute(Jbar_[i], dls_, Jstar_[i]);
      residual_[i] = level.xd;
      if (i > 0) residual_[i].noalias() -= level.J * qd;  // qd is 0 before the first level
      Product(Jstar_[i], residual_[i], delta_);
      // as rank-one updates in place (Eigen's small dynamic product is slower), row k of Jbar
      // after row k - 1 in every entry: each entry read and written once, its m products taken
      // off in turn (a one- and a three-row level written out, so that the entries' loop unrolls)
      const Eigen::Index m = Jbar_[i].rows();
      const double* jbar = Jbar_[i].data();
      const double* jstar = Jstar_[i].data();
      for (Eigen::Index j = 0; j < n_; ++j) {
        double* p = P_.col(j).data();
        const double* a = jbar + j * m;
        if (m == 1) {
          for (Eigen::Index r = 0; r < n_; ++r) p[r] -= a[0] * jstar[r];
        } else if (m == 3) {
          const double* b1 = jstar + n_;
          const double* b2 = jstar + 2 * n_;
          for (Eigen::Index r = 0; r < n_; ++r)
            p[r] = ((p[r] - a[0] * jstar[r]) - a[1] * b1[r]) - a[2] * b2[r];
        } else {
          for (Eigen::Index r = 0; r < n_; ++r) {
            double x = p[r];
            for (Eigen::Index k = 0; k < m; ++k) x -= a[k] * jstar[r + k * n_];
            p[r] = x;
          }
        }
      }
    }
    report.scale = FeasibleScale(qd, delta_, lower, upper);
    report.saturated = false;
    if (i == 0 && report.scale < 1.0 && dims_[0] > 0) {
      // the main task: saturate in its null space first, scale only if that fails
      target_.noalias() = level.J * delta_;
      unsaturated_ = delta_;
      if (saturation_.Saturate(level.J, target_, lower, upper, delta_)) {
        report.scale = 1.0;
        report.saturated = true;
      } else {
        delta_ = unsaturated_;
      }
    }
    qd += report.scale * delta_;
    // what FeasibleScale let pass as rounding (below kNegligibleVelocity) stays inside too
    qd = qd.cwiseMax(lower).cwiseMin(upper);
    partial_.col(i) = qd;
    if (i == 0) P_first_ = P_;
  }
}

}  // namespace controller
