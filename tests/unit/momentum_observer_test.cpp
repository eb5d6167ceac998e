#include "controller/momentum_observer.h"

#include <gtest/gtest.h>

#include <cmath>

namespace controller {
namespace momentum_observer_test {

// a one-joint pendulum: I qdd = tau_joint + tau_ext - m g l sin(q), held by a PD motor
TEST(MomentumObserver, ConvergesToAKnownExternalTorqueWithTimeConstantOneOverK) {
  const double I = 0.8, mgl = 12.0, K = 50.0, dt = 0.002, t_push = 0.5, tau_ext = 7.0;
  MomentumObserver observer(1, K);
  double q = 0.3, qd = 0.0;
  Eigen::VectorXd p(1), tau(1), zero = Eigen::VectorXd::Zero(1), g(1);
  p << I * qd;
  observer.Reset(p);
  double r_at_tau = 0.0, r_end = 0.0;
  for (int k = 1; k * dt <= 2.0; ++k) {
    // the plant over one period, finely integrated, with the motor torque held
    const double motor = -200.0 * (q - 0.3) - 20.0 * qd + mgl * std::sin(q);
    const double t0 = (k - 1) * dt;
    const double ext = t0 >= t_push ? tau_ext : 0.0;
    for (int s = 0; s < 100; ++s) {
      const double qdd = (motor + ext - mgl * std::sin(q)) / I;
      qd += dt / 100 * qdd;
      q += dt / 100 * qd;
    }
    // the observer with the sampled state and the torque that acted over the period
    p << I * qd;
    tau << motor;
    g << mgl * std::sin(q);
    observer.Update(dt, p, tau, zero, g);
    const double t = k * dt;
    if (std::abs(t - (t_push + 1.0 / K)) < dt / 2) r_at_tau = observer.residual()(0);
    r_end = observer.residual()(0);
  }
  EXPECT_NEAR(r_end, tau_ext, 0.01 * tau_ext);
  // one time constant after the step: 1 - 1/e of the step, within the discretization
  EXPECT_NEAR(r_at_tau, tau_ext * (1.0 - std::exp(-1.0)), 0.05 * tau_ext);
}

TEST(MomentumObserver, StaysAtZeroWithoutExternalTorque) {
  MomentumObserver observer(2, 40.0);
  Eigen::VectorXd p = Eigen::VectorXd::Zero(2), g(2), tau(2), zero = Eigen::VectorXd::Zero(2);
  g << 5.0, -3.0;
  tau = g;  // the motors hold the arm against gravity
  observer.Reset(p);
  for (int k = 0; k < 1000; ++k) observer.Update(0.002, p, tau, zero, g);
  EXPECT_LT(observer.residual().norm(), 1e-12);
}

}  // namespace momentum_observer_test
}  // namespace controller
