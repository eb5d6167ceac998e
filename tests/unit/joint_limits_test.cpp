// The braking curve: from BrakingSpeed(a, d, dt) the joint stops within d, never braking harder
// than a, and no higher speed would.
#include "controller/joint_limits.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "test_robot.h"

namespace controller {
namespace joint_limits_test {

// follows the curve from the distance d0: each period the largest speed it allows
struct Braking {
  double covered = 0.0, hardest = 0.0;  // distance, largest drop of speed in one period
  int periods = 0;
};
Braking Follow(double a, double d0, double dt) {
  Braking b;
  double d = d0, v = BrakingSpeed(a, d, dt);
  while (v > 0.0 && b.periods < 100000) {
    d -= v * dt;
    b.covered += v * dt;
    const double next = BrakingSpeed(a, d, dt);
    b.hardest = std::max(b.hardest, v - next);
    v = next;
    ++b.periods;
  }
  return b;
}

TEST(BrakingSpeed, StopsWithinTheDistanceNeverBrakingHarderThanTheLimit) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> distance(0.0, 0.3), acceleration(2.0, 20.0);
  const double dt = 0.002;
  for (int i = 0; i < 2000; ++i) {
    const double a = acceleration(rng), d = distance(rng);
    const Braking b = Follow(a, d, dt);
    ASSERT_LE(b.covered, d * (1.0 + 1e-12) + 1e-15) << "a " << a << " d " << d;
    ASSERT_LE(b.hardest, a * dt * (1.0 + 1e-9)) << "a " << a << " d " << d;
    // and it is the fastest such speed: a little more, and the stop would need more than d
    const double v = BrakingSpeed(a, d, dt), faster = v + 1e-6;
    const double m = std::floor(faster / (a * dt)), f = faster / (a * dt) - m;
    EXPECT_GT(a * dt * dt * (m + 1.0) * (f + 0.5 * m), d) << "a " << a << " d " << d;
  }
}

TEST(BrakingSpeed, TendsToTheContinuousCurveAndWholeStepsAreExact) {
  const double a = 8.57, dt = 0.002;
  EXPECT_NEAR(BrakingSpeed(a, 0.5, 1e-6), std::sqrt(2.0 * a * 0.5), 1e-3);
  // from k a dt the speeds k, k - 1, ..., 1 (times a dt) cover a dt^2 k (k + 1) / 2
  for (int k = 1; k < 50; ++k) {
    EXPECT_NEAR(BrakingSpeed(a, a * dt * dt * k * (k + 1) / 2.0, dt), k * a * dt, 1e-12) << k;
  }
  EXPECT_EQ(BrakingSpeed(a, 0.0, dt), 0.0);
  EXPECT_EQ(BrakingSpeed(a, -1.0, dt), 0.0);                        // past the end: stop
  EXPECT_NEAR(BrakingSpeed(INFINITY, 0.01, dt), 0.01 / dt, 1e-12);  // no limit: the range alone
}

// The box leaves the braking curve out far from the range's ends (where it cannot bind): the same
// box as with the curve applied at every joint and distance
TEST(VelocityBox, FarFromTheEndsItIsTheBoxWithTheBrakingCurveEverywhere) {
  const RobotModel& m = testing_support::Iiwa();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double dt = 0.002, margin = 0.01;
  Eigen::VectorXd lower(m.n), upper(m.n), q(m.n), vmax(m.n), a(m.n);
  int braked = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    for (int j = 0; j < m.n; ++j) {
      const JointLimits& lim = m.limits[j];
      // near an end more often than not, and now and then past it
      const double s = trial % 3 == 0 ? unit(rng) : std::pow(unit(rng), 6.0);
      q(j) = unit(rng) < 0.5 ? lim.lower + margin + (lim.upper - lim.lower) * s - 0.01
                             : lim.upper - margin - (lim.upper - lim.lower) * s + 0.01;
      vmax(j) = (0.05 + unit(rng)) * lim.velocity;
      a(j) = trial % 50 == 0 ? INFINITY : 0.5 + 30.0 * unit(rng);
    }
    VelocityBox(m, vmax, margin, a, q, dt, lower, upper);
    for (int j = 0; j < m.n; ++j) {
      const JointLimits& lim = m.limits[j];
      const double q_max = lim.upper - margin, q_min = lim.lower + margin;
      const double up =
          std::min({vmax(j), (q_max - q(j)) / dt, BrakingSpeed(a(j), q_max - q(j), dt)});
      const double down =
          std::max({-vmax(j), (q_min - q(j)) / dt, -BrakingSpeed(a(j), q(j) - q_min, dt)});
      EXPECT_EQ(upper(j), std::max(0.0, up)) << "joint " << j << ", trial " << trial;
      EXPECT_EQ(lower(j), std::min(0.0, down)) << "joint " << j << ", trial " << trial;
      braked += BrakingSpeed(a(j), q_max - q(j), dt) < std::min(vmax(j), (q_max - q(j)) / dt);
    }
  }
  EXPECT_GT(braked, 300);  // the curve bound often: the comparison means something
}

}  // namespace joint_limits_test
}  // namespace controller
