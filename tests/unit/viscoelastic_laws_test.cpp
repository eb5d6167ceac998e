#include "controller/viscoelastic_laws.h"

#include <gtest/gtest.h>

#include <cmath>

namespace controller {
namespace viscoelastic_laws_test {

ViscoelasticParams Paper(int n) {
  return {Eigen::VectorXd::Constant(n, 2.0), Eigen::VectorXd::Constant(n, 60.0),
          Eigen::VectorXd::Constant(n, 100.0)};
}

// a half-sine torque pulse of `peak` N m over [0.5, 0.9] s, then rest until `end`
struct PulseResponse {
  double peak_displacement = 0.0, final_displacement = 0.0, integral = 0.0;
};

PulseResponse Pulse(ViscoelasticModel model, double peak, double end) {
  ViscoelasticLaw law(model, Paper(1));
  const double dt = 0.002;
  PulseResponse r;
  Eigen::VectorXd tau(1);
  for (int k = 0; k * dt < end; ++k) {
    const double t = k * dt;
    tau(0) = (t >= 0.5 && t <= 0.9) ? peak * std::sin(M_PI * (t - 0.5) / 0.4) : 0.0;
    r.integral += dt * tau(0);
    law.Update(dt, tau);
    r.peak_displacement = std::max(r.peak_displacement, std::abs(law.displacement()(0)));
  }
  r.final_displacement = law.displacement()(0);
  return r;
}

TEST(Voigt, ReturnsToWithinOnePercentOfItsPeakAfterAPulse) {
  const PulseResponse r = Pulse(ViscoelasticModel::kVoigt, 30.0, 8.0);
  EXPECT_GT(r.peak_displacement, 0.05);  // it did yield
  EXPECT_LT(std::abs(r.final_displacement), 0.01 * r.peak_displacement);
}

TEST(Voigt, StaticDeflectionUnderAConstantTorqueIsTauOverKd) {
  ViscoelasticLaw law(ViscoelasticModel::kVoigt, Paper(2));
  Eigen::VectorXd tau(2);
  tau << 10.0, -5.0;
  for (int k = 0; k < 10000; ++k) law.Update(0.002, tau);
  EXPECT_NEAR(law.displacement()(0), 10.0 / 100.0, 1e-9);
  EXPECT_NEAR(law.displacement()(1), -5.0 / 100.0, 1e-9);
  EXPECT_NEAR(law.velocity().norm(), 0.0, 1e-9);
}

TEST(Maxwell, SettledDisplacementIsTheTorqueIntegralOverCd) {
  const PulseResponse r = Pulse(ViscoelasticModel::kMaxwell, 30.0, 20.0);
  const double expected = r.integral / 60.0;
  EXPECT_NEAR(r.final_displacement, expected, 0.01 * std::abs(expected));
  // lightly damped (zeta = sqrt(Kd Md) / (2 Cd) ~ 0.12): it overshoots its settled offset
  EXPECT_GT(r.peak_displacement, 1.2 * std::abs(expected));
}

TEST(Maxwell, YieldsInTheDirectionOfTheTorque) {
  const PulseResponse r = Pulse(ViscoelasticModel::kMaxwell, -20.0, 20.0);
  EXPECT_LT(r.final_displacement, 0.0);
}

TEST(JointLimitSpring, MatchesEquation28OnBothSidesOfBothLimits) {
  Eigen::VectorXd q_min(1), q_max(1), tau_max(1), tau(1), q(1);
  q_min << -2.0;
  q_max << 2.0;
  tau_max << 100.0;
  const double sigma = 0.2;
  auto spring = [&](double angle) {
    q << angle;
    JointLimitSpring(q, q_min, q_max, tau_max, sigma, tau);
    return tau(0);
  };
  EXPECT_DOUBLE_EQ(spring(0.0), 0.0);
  EXPECT_DOUBLE_EQ(spring(-1.8), 0.0);  // at the band's edges
  EXPECT_DOUBLE_EQ(spring(1.8), 0.0);
  // inside the lower band: pushes up, reaching tau_max at the limit, linearly
  EXPECT_NEAR(spring(-1.9), 100.0 / 0.2 * 0.1, 1e-9);
  EXPECT_NEAR(spring(-2.0), 100.0, 1e-9);
  EXPECT_NEAR(spring(-2.1), 150.0, 1e-9);  // beyond the limit it keeps rising
  // inside the upper band: pushes down
  EXPECT_NEAR(spring(1.9), -50.0, 1e-9);
  EXPECT_NEAR(spring(2.0), -100.0, 1e-9);
  EXPECT_NEAR(spring(2.05), -125.0, 1e-9);
}

}  // namespace viscoelastic_laws_test
}  // namespace controller
