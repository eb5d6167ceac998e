#include "controller/box_projection.h"

#include <gtest/gtest.h>

#include <random>

#include "controller/rigid_body.h"
#include "controller/task_priority.h"
#include "support/linear_algebra.h"
#include "test_robot.h"

namespace controller {
namespace box_projection_test {

using testing_support::Iiwa;
using testing_support::RandomConfiguration;
using testing_support::RandomVector;

struct MainTask {
  Eigen::MatrixXd J1, P1;
};

MainTask At(const Eigen::VectorXd& q) {
  const RobotModel& m = Iiwa();
  RobotData d(m);
  ForwardKinematics(m, d, q);
  Eigen::MatrixXd J6(6, m.n);
  FrameJacobian(m, d, m.tool, J6);
  MainTask t{J6.topRows<3>(), Eigen::MatrixXd::Identity(m.n, m.n)};
  t.P1 -= testing_support::PseudoInverse(t.J1) * t.J1;
  return t;
}

TEST(BoxProjection, KeepsTheMainTaskAndTheBoxAndMovesTowardsTheSolution) {
  const RobotModel& m = Iiwa();
  std::mt19937_64 rng(17);
  MainTaskBoxProjection box(3, m.n, DlsParams{0.0, 0.0, 1e-12});
  int moved = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const MainTask t = At(RandomConfiguration(m, rng));
    // the last command, and a new solution whose null-space part jumped
    const Eigen::VectorXd qd_prev = RandomVector(m.n, 0.5, rng);
    Eigen::VectorXd qd_star = qd_prev + t.P1 * RandomVector(m.n, 1.0, rng);
    qd_star += testing_support::PseudoInverse(t.J1) * RandomVector(3, 1e-3, rng);
    const Eigen::VectorXd step = Eigen::VectorXd::Constant(m.n, 0.02);  // a_max dt
    const Eigen::VectorXd lower = qd_prev - step, upper = qd_prev + step;
    Eigen::VectorXd qd = qd_star;
    ASSERT_TRUE(box.Project(t.J1, t.P1, qd_prev, lower, upper, qd));
    EXPECT_LT((t.J1 * qd - t.J1 * qd_star).norm(), 1e-10);  // the main task is untouched
    EXPECT_TRUE(
        ((qd.array() >= lower.array() - 1e-9) && (qd.array() <= upper.array() + 1e-9)).all());
    if ((qd - qd_prev).norm() > 1e-3) ++moved;  // and the command did move towards qd*
    EXPECT_LT((qd_star - qd).norm(), (qd_star - qd_prev).norm() + 1e-12);
  }
  EXPECT_GT(moved, 40);
}

TEST(BoxProjection, LeavesACommandInsideTheBoxAsItIs) {
  const MainTask t = At(Eigen::VectorXd::Constant(7, 0.3));
  MainTaskBoxProjection box(3, 7, DlsParams{});
  const Eigen::VectorXd qd_prev = Eigen::VectorXd::Zero(7);
  Eigen::VectorXd qd = Eigen::VectorXd::Constant(7, 0.01);
  const Eigen::VectorXd before = qd;
  EXPECT_TRUE(
      box.Project(t.J1, t.P1, qd_prev, -Eigen::VectorXd::Ones(7), Eigen::VectorXd::Ones(7), qd));
  EXPECT_EQ(qd, before);
}

TEST(BoxProjection, GivesThePriorityToTheMainTaskWhenItAloneNeedsMore) {
  const MainTask t = At(Eigen::VectorXd::Constant(7, 0.3));
  MainTaskBoxProjection box(3, 7, DlsParams{});
  const Eigen::VectorXd qd_prev = Eigen::VectorXd::Zero(7);
  // the main task jumps to 0.5 m/s: far beyond 1e-4 rad/s of change per joint
  Eigen::VectorXd qd = testing_support::PseudoInverse(t.J1) * Eigen::Vector3d(0.5, 0, 0);
  const Eigen::VectorXd before = qd;
  const Eigen::VectorXd step = Eigen::VectorXd::Constant(7, 1e-4);
  EXPECT_FALSE(box.Project(t.J1, t.P1, qd_prev, qd_prev - step, qd_prev + step, qd));
  EXPECT_EQ(qd, before);
}

}  // namespace box_projection_test
}  // namespace controller
