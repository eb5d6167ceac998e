#include "controller/task_priority.h"

#include <gtest/gtest.h>

#include <random>

#include "controller/rigid_body.h"
#include "test_robot.h"

namespace controller {
namespace task_priority_test {

using testing_support::Iiwa;
using testing_support::RandomConfiguration;
using testing_support::RandomVector;

struct Stack {
  Eigen::VectorXd qd;
  Eigen::MatrixXd J1, J2;
  std::vector<LevelInput> in;
};

// circle-like stack on the iiwa at a random posture: tip position, joint 1 (or, any_row, a random
// one-row task), joint space
Stack Solve(TaskPrioritySolver& solver, const RobotModel& m, std::mt19937_64& rng,
            Eigen::VectorXd lower, Eigen::VectorXd upper, bool any_row = false) {
  RobotData data(m);
  ForwardKinematics(m, data, RandomConfiguration(m, rng));
  Stack s;
  s.in = solver.MakeInputs();
  Eigen::MatrixXd J6(6, m.n);
  FrameJacobian(m, data, m.tool, J6);
  s.J1 = J6.topRows<3>();
  s.J2 = Eigen::MatrixXd::Zero(1, m.n);
  s.J2(0, 0) = 1.0;
  if (any_row) s.J2 = RandomVector(m.n, 1.0, rng).transpose();
  s.in[0].J = s.J1;
  s.in[0].xd = RandomVector(3, 0.1, rng);
  s.in[1].J = s.J2;
  s.in[1].xd = RandomVector(1, 1.0, rng);
  s.in[2].xd = RandomVector(m.n, 0.5, rng);
  s.qd = Eigen::VectorXd(m.n);
  solver.Solve(s.in, lower, upper, s.qd);
  return s;
}

// 50 random postures and task velocities of the stack {tip position, joint 1, joint space},
// solved with the exact inverse and no limits
template <typename Check>
void ForRandomStacks(unsigned seed, Check check, bool any_row = false) {
  const RobotModel& m = Iiwa();
  std::mt19937_64 rng(seed);
  const Eigen::VectorXd big = Eigen::VectorXd::Constant(m.n, 1e9);
  TaskPrioritySolver solver(m.n, {3, 1, 0}, DlsParams{0.0, 0.0, 1e-12});
  for (int trial = 0; trial < 50; ++trial) check(Solve(solver, m, rng, -big, big, any_row), solver);
}

TEST(TaskPriority, ProjectorsAreIdempotentAndAnnihilateTheHigherTasks) {
  ForRandomStacks(7, [](const Stack& s, const TaskPrioritySolver& solver) {
    const Eigen::MatrixXd& P2 = solver.last_level_projector();
    Eigen::MatrixXd JA(4, s.J1.cols());
    JA << s.J1, s.J2;
    EXPECT_LT((JA * P2).norm(), 1e-10);       // J_i P = 0
    EXPECT_LT((P2 * P2 - P2).norm(), 1e-10);  // P^2 = P
    EXPECT_LT((P2 - P2.transpose()).norm(), 1e-10);
  });
}

// the same with a second level of any one row (the wag's is a unit row, which hides a wrong J P)
TEST(TaskPriority, AnyOneRowSecondLevelIsProjectedAndLeavesTheMainTaskUntouched) {
  ForRandomStacks(
      13,
      [](const Stack& s, const TaskPrioritySolver& solver) {
        const Eigen::MatrixXd& P2 = solver.last_level_projector();
        Eigen::MatrixXd JA(4, s.J1.cols());
        JA << s.J1, s.J2;
        EXPECT_LT((JA * P2).norm(), 1e-10);
        EXPECT_LT((P2 * P2 - P2).norm(), 1e-10);
        const Eigen::MatrixXd& partial = solver.partial_solutions();
        EXPECT_LT((s.J1 * (s.qd - partial.col(0))).norm(), 1e-9);
        EXPECT_LT((s.J2 * (s.qd - partial.col(1))).norm(), 1e-9);
      },
      true);
}

TEST(TaskPriority, LowerLevelsLeaveHigherOnesUntouchedWithTheExactInverse) {
  ForRandomStacks(11, [](const Stack& s, const TaskPrioritySolver& solver) {
    const Eigen::MatrixXd& partial = solver.partial_solutions();
    // level 1 is met exactly, and levels 2 and 3 add nothing to it; level 3 adds nothing to 2
    EXPECT_LT((s.J1 * partial.col(0) - s.in[0].xd).norm(), 1e-10);
    EXPECT_LT((s.J1 * (s.qd - partial.col(0))).norm(), 1e-9);
    EXPECT_LT((s.J2 * (s.qd - partial.col(1))).norm(), 1e-9);
  });
}

TEST(TaskPriority, DampedInverseLeakIntoTheMainTaskIsMeasuredAndBounded) {
  // near a singularity of level 2 the damped inverse leaks; the leak stays below lambda-order
  const int n = 3;
  TaskPrioritySolver solver(n, {1, 1}, DlsParams{0.1, 0.1, 1e-12});
  auto in = solver.MakeInputs();
  in[0].J << 1.0, 0.0, 0.0;
  in[0].xd << 0.0;
  const double eps = 1e-3;  // level 2 almost parallel to level 1
  in[1].J << 1.0, eps, 0.0;
  in[1].xd << 1.0;
  Eigen::VectorXd qd(n);
  const Eigen::VectorXd big = Eigen::VectorXd::Constant(n, 1e9);
  solver.Solve(in, -big, big, qd);
  const double leak = std::abs((in[0].J * (qd - solver.partial_solutions().col(0)))(0));
  EXPECT_LT(leak, 1e-9);  // level 1 of rank 1, exact: its projector is exact, no leak
  // without damping the same stack would ask for 1 / eps = 1000 rad/s; damping bounds it
  EXPECT_LT(qd.norm(), 1.0 / (2.0 * solver.reports()[1].dls.lambda) + 1e-9);
  EXPECT_GT(solver.reports()[1].dls.lambda, 0.0);

  // damping in level 1 itself: the projector is no longer exact and level 2 leaks into level 1
  TaskPrioritySolver damped(n, {2, 1}, DlsParams{0.1, 0.1, 1e-12});
  auto in2 = damped.MakeInputs();
  in2[0].J << 1.0, 0.0, 0.0, 0.0, 0.05, 0.0;  // sigma_min 0.05 < epsilon
  in2[0].xd << 0.0, 0.0;
  in2[1].J << 0.0, 1.0, 1.0;
  in2[1].xd << 1.0;
  damped.Solve(in2, -big, big, qd);
  const double leak1 = (in2[0].J * (qd - damped.partial_solutions().col(0))).norm();
  const double lambda = damped.reports()[0].dls.lambda;
  // leak = sigma * lambda^2 / (sigma^2 + lambda^2) times the lower level's speed along it
  const double sigma = 0.05;
  const double bound = sigma * lambda * lambda / (sigma * sigma + lambda * lambda) *
                       (qd - damped.partial_solutions().col(0)).norm();
  EXPECT_GT(leak1, 1e-6);
  EXPECT_LE(leak1, bound + 1e-12);
}

TEST(TaskPriority, ScalesTheLowerLevelFirstAndTheMainTaskOnlyWhenItAloneBreaksALimit) {
  const int n = 2;
  TaskPrioritySolver solver(n, {1, 1}, DlsParams{0.0, 0.0, 1e-12});
  auto in = solver.MakeInputs();
  in[0].J << 1.0, 0.0;
  in[0].xd << 0.5;
  in[1].J << 1.0, 1.0;
  in[1].xd << 3.0;  // asks joint 2 for 2.5 rad/s
  const Eigen::VectorXd limit = Eigen::VectorXd::Constant(n, 1.0);
  Eigen::VectorXd qd(n);
  solver.Solve(in, -limit, limit, qd);
  EXPECT_DOUBLE_EQ(solver.reports()[0].scale, 1.0);
  EXPECT_NEAR(solver.reports()[1].scale, 1.0 / 2.5, 1e-12);
  EXPECT_NEAR(qd(0), 0.5, 1e-12);  // the main task is kept
  EXPECT_NEAR(qd(1), 1.0, 1e-12);
  EXPECT_LE(qd.cwiseAbs().maxCoeff(), 1.0 + 1e-12);

  in[0].xd << 2.0;  // the main task alone breaks joint 1's limit
  solver.Solve(in, -limit, limit, qd);
  EXPECT_NEAR(solver.reports()[0].scale, 0.5, 1e-12);
  EXPECT_NEAR(solver.reports()[1].scale, 0.5, 1e-12);  // level 2 acts on joint 2 alone
  EXPECT_LE(qd.cwiseAbs().maxCoeff(), 1.0 + 1e-12);
}

// The wag of cases V and VI rides at joint 1's speed limit; the compliance level below it is
// projected out of joint 1 and must not be cut back by the rounding it leaks into it.
TEST(TaskPriority, ALevelProjectedOutOfAJointAtItsBoundKeepsItsScale) {
  const RobotModel& m = Iiwa();
  std::mt19937_64 rng(11);
  TaskPrioritySolver solver(m.n, {3, 1, 0}, DlsParams{});
  Eigen::VectorXd upper = Eigen::VectorXd::Constant(m.n, 1e9), lower = -upper;
  upper(0) = 0.3;
  lower(0) = -0.3;
  for (int trial = 0; trial < 50; ++trial) {
    Stack s = Solve(solver, m, rng, lower, upper);
    s.in[1].xd << 5.0;  // far beyond joint 1's bound: the level is scaled onto it
    solver.Solve(s.in, lower, upper, s.qd);
    ASSERT_LT(solver.reports()[1].scale, 1.0);
    ASSERT_NEAR(s.qd(0), 0.3, 1e-12);
    EXPECT_DOUBLE_EQ(solver.reports()[2].scale, 1.0) << "trial " << trial;
  }
}

}  // namespace task_priority_test
}  // namespace controller
