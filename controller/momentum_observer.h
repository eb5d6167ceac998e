// Generalized-momentum observer of the external joint torques (13)-(14), De Luca and Mattone.
//
// Sign convention (SPEC section 4): M qdd + C qd + g = tau_joint + tau_ext, with tau_joint the
// link-side joint torque the robot measures and tau_ext = J^T F the image of forces the
// environment applies. With p = M(q) qd and dM/dt = C + C^T,
//   r(t) = K_obs (p(t) - p(0) - int_0^t (tau_joint + C^T qd - g + r) ds),
//   dr/dt = K_obs (tau_ext - r),
// so r follows tau_ext through a first-order filter of time constant 1 / K_obs. (The paper's
// (12)-(14) use the opposite sign of tau_ext.)
//
// Discretization, period dt, inputs sampled at step k and the residual of step k-1:
//   I_k = I_{k-1} + dt (tau_joint_k + (C^T qd)_k - g_k + r_{k-1}),   r_k = K_obs (p_k - p_0 - I_k).
#pragma once

#include <Eigen/Dense>

namespace controller {

class MomentumObserver {
 public:
  MomentumObserver(int n, double gain_per_s);

  // first sample: sets p(0), zeroes the integral and the residual
  void Reset(const Eigen::VectorXd& momentum);

  void Update(double dt, const Eigen::VectorXd& momentum, const Eigen::VectorXd& tau_joint,
              const Eigen::VectorXd& coriolis_T_qd, const Eigen::VectorXd& gravity);

  // estimate of tau_ext, N m
  const Eigen::VectorXd& residual() const { return r_; }
  double gain() const { return gain_; }

 private:
  double gain_;
  Eigen::VectorXd p0_, integral_, r_;
};

}  // namespace controller
