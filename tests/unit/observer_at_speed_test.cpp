// The momentum observer on the seven-joint model while the arm moves fast (Coriolis and
// centrifugal terms of several N m), with a known constant external torque on several joints:
// it must read nothing before the torque comes, follow it with its first-order lag of time
// constant 1 / K_obs, and settle on it within 1 %.
#include <gtest/gtest.h>

#include <cmath>

#include "controller/momentum_observer.h"
#include "controller/rigid_body.h"
#include "test_robot.h"

namespace controller {
namespace observer_at_speed_test {

using testing_support::Iiwa;

// the rigid-body plant of the controller's own model: M qdd + h(q, qd) = tau + tau_ext
struct Arm {
  const RobotModel& m = Iiwa();
  RobotData data{m};
  Eigen::MatrixXd M{m.n, m.n};
  Eigen::VectorXd h{m.n}, zero = Eigen::VectorXd::Zero(m.n);

  void Dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
    ForwardKinematics(m, data, q);
    ForwardVelocities(m, data, qd);
    MassMatrix(m, data, M);
    InverseDynamics(m, data, qd, zero, true, h);
  }
};

TEST(MomentumObserver, OnTheSevenJointArmAtSpeedItFollowsTheTrueTorqueWithItsLag) {
  const double K = 100.0, dt = 0.002, t_push = 0.6, end = 2.0;
  const int substeps = 40;
  Eigen::VectorXd tau_ext(7);
  tau_ext << 10.0, -8.0, 5.0, 0.0, 3.0, 0.0, -1.0;
  Arm arm;
  const int n = arm.m.n;
  Eigen::VectorXd q0(7);
  q0 << 0.0, 1.03, 0.0, -1.44, 0.0, 0.68, 0.0;
  Eigen::VectorXd amplitude(7);
  amplitude << 0.6, 0.3, 0.5, 0.4, 0.5, 0.3, 0.5;
  const double w = 2.5;  // joints up to 1.5 rad/s
  auto desired = [&](double t, Eigen::VectorXd* q, Eigen::VectorXd* qd, Eigen::VectorXd* qdd) {
    *q = q0 + amplitude * std::sin(w * t);
    *qd = amplitude * w * std::cos(w * t);
    *qdd = -amplitude * w * w * std::sin(w * t);
  };
  Eigen::VectorXd q, qd, qdd_d, q_d, qd_d;
  desired(0.0, &q, &qd, &qdd_d);

  MomentumObserver observer(n, K);
  Eigen::VectorXd p(n), tau(n), cTqd(n), g(n);
  arm.Dynamics(q, qd);
  observer.Reset(arm.M * qd);

  double largest_coriolis = 0.0, before = 0.0, after = 0.0;
  Eigen::VectorXd at_lag;
  for (int k = 1; k * dt <= end + 1e-9; ++k) {
    // a computed-torque motor, held over the period, keeps the arm on its fast path
    const double t0 = (k - 1) * dt;
    desired(t0, &q_d, &qd_d, &qdd_d);
    arm.Dynamics(q, qd);
    const Eigen::VectorXd motor = arm.M * (qdd_d + 400.0 * (q_d - q) + 40.0 * (qd_d - qd)) + arm.h;
    const Eigen::VectorXd ext = t0 >= t_push ? tau_ext : Eigen::VectorXd::Zero(n);
    for (int s = 0; s < substeps; ++s) {  // the plant, finely integrated
      arm.Dynamics(q, qd);
      const Eigen::VectorXd qdd = arm.M.ldlt().solve(motor + ext - arm.h);
      qd += dt / substeps * qdd;
      q += dt / substeps * qd;
    }
    // the observer with the sampled state and the torque that acted over the period
    arm.Dynamics(q, qd);
    MomentumAndCoriolis(arm.m, arm.data, p, cTqd);
    Gravity(arm.m, arm.data, g);
    largest_coriolis = std::max(largest_coriolis, cTqd.cwiseAbs().maxCoeff());
    observer.Update(dt, p, motor, cTqd, g);
    const double t = k * dt;
    const Eigen::VectorXd& r = observer.residual();
    if (t < t_push) before = std::max(before, r.cwiseAbs().maxCoeff());
    if (t > t_push + 6.0 / K) after = std::max(after, (r - tau_ext).norm() / tau_ext.norm());
    if (std::abs(t - (t_push + 1.0 / K)) < dt / 2) at_lag = r;
  }
  EXPECT_GT(largest_coriolis, 1.0);  // the test means something: C^T qd matters here
  EXPECT_LT(before, 0.01 * tau_ext.norm()) << "the observer reads a torque that is not there";
  EXPECT_LT(after, 0.01) << "settled error, as a fraction of |tau_ext|";
  // 1 / K after the torque came, on every joint it acts on: the discrete first-order lag,
  // r_k = (1 - K dt) r_k-1 + K dt tau_ext, so 1 - (1 - K dt)^m of it after m periods (time constant
  // -dt / ln(1 - K dt) = 9.0 ms for the continuous 10 ms), and within 5 % of the continuous 1 - 1/e
  ASSERT_EQ(at_lag.size(), n);
  const int m = static_cast<int>(std::lround(1.0 / (K * dt)));
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR(at_lag(i), tau_ext(i) * (1.0 - std::pow(1.0 - K * dt, m)), 0.02 * tau_ext.norm())
        << "joint " << i + 1;
    EXPECT_NEAR(at_lag(i), tau_ext(i) * (1.0 - std::exp(-1.0)), 0.05 * tau_ext.norm())
        << "joint " << i + 1;
  }
}

}  // namespace observer_at_speed_test
}  // namespace controller
