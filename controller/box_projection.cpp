#include "controller/box_projection.h"

#include <algorithm>

#include "controller/task_priority.h"

namespace controller {

MainTaskBoxProjection::MainTaskBoxProjection(int task_dim, int n, const DlsParams& dls)
    : dls_(dls),
      inverse_(task_dim),
      J1_star_(n, task_dim),
      JF_(task_dim, n),
      residual_(task_dim),
      target_(task_dim),
      start_(n),
      direction_(n),
      difference_(n),
      fixed_(n) {}

bool MainTaskBoxProjection::HoldInBox(const Eigen::MatrixXd& J1, const Eigen::VectorXd& lower,
                                      const Eigen::VectorXd& upper, Eigen::VectorXd& v) {
  const int n = static_cast<int>(v.size());
  fixed_.setConstant(false);
  for (int iteration = 0; iteration <= n; ++iteration) {
    // hold the joints outside the box at its bounds
    bool clamped = false;
    for (int j = 0; j < n; ++j) {
      if (v(j) < lower(j) || v(j) > upper(j)) {
        v(j) = std::clamp(v(j), lower(j), upper(j));
        fixed_(j) = true;
        clamped = true;
      }
    }
    if (!clamped) break;
    // the free joints give the main task its velocity back
    for (int j = 0; j < n; ++j) {
      if (fixed_(j)) {
        JF_.col(j).setZero();
      } else {
        JF_.col(j) = J1.col(j);
      }
    }
    residual_ = target_;
    residual_.noalias() -= J1 * v;
    inverse_.Compute(JF_, dls_, J1_star_);
    v.noalias() += J1_star_ * residual_;
  }
  residual_ = target_;
  residual_.noalias() -= J1 * v;
  constexpr double kTolerance = 1e-9;
  return ((v.array() >= lower.array() - kTolerance) && (v.array() <= upper.array() + kTolerance))
             .all() &&
         residual_.norm() <= kTolerance * (1.0 + target_.norm());
}

bool MainTaskBoxProjection::Project(const Eigen::MatrixXd& J1, const Eigen::MatrixXd& P1,
                                    const Eigen::VectorXd& qd_prev, const Eigen::VectorXd& lower,
                                    const Eigen::VectorXd& upper, Eigen::VectorXd& qd) {
  constexpr double kTolerance = 1e-12;
  auto inside = [&](const Eigen::VectorXd& v) {
    return ((v.array() >= lower.array() - kTolerance) && (v.array() <= upper.array() + kTolerance))
        .all();
  };
  if (inside(qd)) return true;

  // the least change of the last command that gives the main task its new velocity
  target_.noalias() = J1 * qd;
  residual_ = target_;
  residual_.noalias() -= J1 * qd_prev;
  inverse_.Compute(J1, dls_, J1_star_);
  start_ = qd_prev;
  start_.noalias() += J1_star_ * residual_;
  if (!inside(start_) && !HoldInBox(J1, lower, upper, start_)) return false;
  start_ = start_.cwiseMax(lower).cwiseMin(upper);

  // then towards qd* in the main task's null space, as far as the box allows
  difference_ = qd - start_;
  direction_.noalias() = P1 * difference_;
  const double s = FeasibleScale(start_, direction_, lower, upper);
  qd = start_ + s * direction_;
  return true;
}

}  // namespace controller
