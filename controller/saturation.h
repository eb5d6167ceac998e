// Keeping a joint velocity inside a box [lower, upper] (limits of speed, range, acceleration).
//
// FeasibleScale: the largest s in [0, 1] with lower <= qd + s delta <= upper, for qd inside the
// box: task scaling. Components of delta below kNegligibleVelocity are rounding, not motion (a
// lower level projected exactly out of a joint that rides at its bound leaks about 1e-16 rad/s
// into it), and do not scale the level.
//
// NullSpaceSaturation: saturation in the null space (Flacco, De Luca and Khatib, SNS): the joints
// of v outside the box are held at its bounds, and the task velocity J v = target is given back
// by the free joints, v_F += (J W_F)* (target - J v) with W_F the free joints' selection, until no
// joint is outside. False when the free joints cannot (too few left): v is then not usable.
//
// Neither allocates.
#pragma once

#include <Eigen/Dense>

#include "controller/damped_least_squares.h"

namespace controller {

constexpr double kNegligibleVelocity = 1e-9;  // rad/s

double FeasibleScale(const Eigen::VectorXd& qd, const Eigen::VectorXd& delta,
                     const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);

class NullSpaceSaturation {
 public:
  NullSpaceSaturation(int task_dim, int n, const DlsParams& dls);

  bool Saturate(const Eigen::MatrixXd& J, const Eigen::VectorXd& target,
                const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, Eigen::VectorXd& v);

 private:
  DlsParams dls_;
  DampedPseudoInverse inverse_;
  Eigen::MatrixXd JF_, JF_star_;
  Eigen::VectorXd residual_;
  Eigen::Array<bool, Eigen::Dynamic, 1> fixed_;
};

}  // namespace controller
