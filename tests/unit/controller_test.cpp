#include "controller/controller.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "support/allocations.h"
#include "test_robot.h"

namespace controller {
namespace controller_test {

using testing_support::Iiwa;

Eigen::VectorXd StartPosture() {
  Eigen::VectorXd q(7);
  q << 0.0, 58.8988137565, 0.0, -82.3506486010, 0.0, 38.7505376424, 0.0;
  return q * M_PI / 180.0;
}

// a controller's whole configuration, as a scenario gives it
struct Stack {
  double period_s = 0.002;
  ControllerParams params;
  std::vector<TaskParams> tasks;
  CircleParams circle;
  Controller Make(const RobotModel& m) const {
    return Controller(m, period_s, params, tasks, circle);
  }
};

Stack CaseSix() {
  Stack p;
  JointTrackingParams wag;
  wag.joint = 0;
  ComplianceParams maxwell;
  maxwell.law = ViscoelasticParams::Uniform(7);
  p.tasks = {TipPositionParams{}, wag, maxwell};
  p.params.acceleration_limits.resize(7);
  p.params.acceleration_limits << 8.57, 8.57, 8.74, 11.36, 12.23, 15.72, 15.72;
  return p;
}

// a perfect kinematic robot: it moves exactly as commanded, and is measured exactly
double TrackPerfectly(const Stack& params, Eigen::VectorXd tau_ext, long* allocations) {
  const RobotModel& m = Iiwa();
  Controller c = params.Make(m);
  Measurement meas{0.0, StartPosture(), Eigen::VectorXd::Zero(7), Eigen::VectorXd::Zero(7)};
  RobotData data(m);
  Eigen::VectorXd g(7);
  ForwardKinematics(m, data, meas.q);
  Gravity(m, data, g);
  meas.tau = g;
  c.Reset(meas);
  double worst = 0.0;
  long allocations_in_steps = 0;
  for (int k = 0; k * params.period_s < params.circle.duration_s; ++k) {
    meas.t = k * params.period_s;
    // the external torque acts for half a second (the torque sensors read less by as much)
    if (k > 0) {
      ForwardKinematics(m, data, meas.q);
      Gravity(m, data, g);
      meas.tau = (meas.t >= 2.0 && meas.t < 2.5) ? Eigen::VectorXd(g - tau_ext) : g;
    }
    testing_support::StartCountingAllocations();
    const Command& cmd = c.Step(meas);
    allocations_in_steps += testing_support::StopCountingAllocations();
    worst = std::max(worst, (c.report().p_tip - c.report().p_desired).norm());
    meas.q = cmd.q;
    meas.qd = cmd.qd;
  }
  *allocations = allocations_in_steps;
  return worst;
}

TEST(Controller, PerfectKinematicRobotTracksTheCircleToAMicrometre) {
  Stack params = CaseSix();
  params.tasks.resize(1);
  long allocations = 0;
  EXPECT_LT(TrackPerfectly(params, Eigen::VectorXd::Zero(7), &allocations), 1e-6);
}

TEST(Controller, PoseTaskTracksTheCircleAndHoldsThePenOrientation) {
  const RobotModel& m = Iiwa();
  Stack params = CaseSix();
  params.tasks = {TipPoseParams{}};
  Controller c = params.Make(m);
  Measurement meas{0.0, StartPosture(), Eigen::VectorXd::Zero(7), Eigen::VectorXd::Zero(7)};
  c.Reset(meas);
  RobotData data(m);
  ForwardKinematics(m, data, meas.q);
  const Eigen::Matrix3d R0 = FramePose(data, m.tool).linear();
  double worst_position = 0.0, worst_angle = 0.0;
  for (int k = 0; k * params.period_s < params.circle.duration_s; ++k) {
    meas.t = k * params.period_s;
    const Command& cmd = c.Step(meas);
    worst_position = std::max(worst_position, (c.report().p_tip - c.report().p_desired).norm());
    ForwardKinematics(m, data, meas.q);
    worst_angle = std::max(
        worst_angle, Eigen::AngleAxisd(FramePose(data, m.tool).linear() * R0.transpose()).angle());
    meas.q = cmd.q;
  }
  EXPECT_LT(worst_position, 2e-6);  // 6-D: the CLIK lag is shared with the orientation rows
  EXPECT_LT(worst_angle, 1e-6);
}

TEST(Controller, ThreeLevelStackKeepsTheCircleWhileTheWagIsScaled) {
  // Fast null-space motion (the wag at up to 1.4 rad/s) is integrated over finite periods: a
  // step along the curved self-motion manifold leaves the task manifold by O(dt^2 |qd_null|^2),
  // which the CLIK feedback then removes. That is the method's own discretization error, tens of
  // micrometres, still well inside the paper's figures.
  long allocations = 0;
  Eigen::VectorXd push = Eigen::VectorXd::Zero(7);
  push(0) = 10.0;
  push(2) = -5.0;
  const double three_levels = TrackPerfectly(CaseSix(), push, &allocations);
  Stack two = CaseSix();
  two.tasks.erase(two.tasks.begin() + 1);  // circle + Maxwell, no wag
  const double two_levels = TrackPerfectly(two, push, &allocations);
  EXPECT_LT(three_levels, 1e-4);
  EXPECT_LT(two_levels, three_levels);
}

// A perfectly tracking robot pushed from 0.4 s to 0.9 s (the law's state moves), from period
// `from` to period `to` of controller c.
void Drive(Controller& c, int from, int to, Measurement* meas) {
  const RobotModel& m = c.model();
  RobotData data(m);
  Eigen::VectorXd g(7), push(7);
  push << 0.0, 4.0, 0.0, -3.0, 1.0, 0.0, 0.0;
  for (int k = from; k < to; ++k) {
    meas->t = k * c.period();
    ForwardKinematics(m, data, meas->q);
    Gravity(m, data, g);
    meas->tau = (meas->t >= 0.4 && meas->t < 0.9) ? Eigen::VectorXd(g - push) : g;
    if (k == 0) c.Reset(*meas);
    const Command& cmd = c.Step(*meas);
    meas->q = cmd.q;
    meas->qd = cmd.qd;
  }
}

TEST(Controller, ACopyGoesOnAsTheOriginalWouldOnItsOwn) {
  // straight through, against a copy taken half-way while its original goes on too: both end
  // where the straight run ends, to the bit (a state the two shared would be stepped twice)
  const Stack params = CaseSix();
  const RobotModel& m = Iiwa();
  const Measurement start{0.0, StartPosture(), Eigen::VectorXd::Zero(7), Eigen::VectorXd::Zero(7)};
  Controller straight = params.Make(m);
  Measurement ms = start;
  Drive(straight, 0, 600, &ms);

  Controller original = params.Make(m);
  Measurement mo = start;
  Drive(original, 0, 300, &mo);
  Controller copy(original);
  Measurement mc = mo;
  Drive(original, 300, 600, &mo);
  Drive(copy, 300, 600, &mc);

  ASSERT_GT(straight.report().compliance_displacement.norm(), 1e-4);  // the law has moved
  for (const Controller* c : {&original, &copy}) {
    EXPECT_EQ(c->command().q, straight.command().q);
    EXPECT_EQ(c->command().qd, straight.command().qd);
    EXPECT_EQ(c->report().compliance_displacement, straight.report().compliance_displacement);
    EXPECT_EQ(c->report().compliance_integral, straight.report().compliance_integral);
    EXPECT_EQ(c->report().tau_ext_hat, straight.report().tau_ext_hat);
  }
}

TEST(Controller, AControlStepAllocatesNoHeapMemory) {
  long allocations = -1;
  TrackPerfectly(CaseSix(), Eigen::VectorXd::Zero(7), &allocations);
  EXPECT_EQ(allocations, 0);
  // the counter works: an allocation while counting is seen, a matrix's storage (malloc) as
  // well as operator new
  testing_support::StartCountingAllocations();
  const Eigen::VectorXd storage = Eigen::VectorXd::Ones(100);
  EXPECT_EQ(testing_support::StopCountingAllocations(), 1);
  EXPECT_EQ(storage.sum(), 100.0);
  testing_support::StartCountingAllocations();
  auto* probe = new int(1);
  EXPECT_EQ(testing_support::StopCountingAllocations(), 1);
  delete probe;
}

TEST(Controller, CommandsStayWithinTheVelocityAndAccelerationLimits) {
  const RobotModel& m = Iiwa();
  Stack params = CaseSix();
  params.tasks.pop_back();  // circle + wagging: the wag asks for 2.09 rad/s on joint 1
  Controller c = params.Make(m);
  Measurement meas{0.0, StartPosture(), Eigen::VectorXd::Zero(7), Eigen::VectorXd::Zero(7)};
  c.Reset(meas);
  double min_wag_scale = 1.0;
  Eigen::VectorXd qd_prev = Eigen::VectorXd::Zero(7);
  int overridden = 0;
  for (int k = 0; k * params.period_s < 6.0; ++k) {
    meas.t = k * params.period_s;
    const Command& cmd = c.Step(meas);
    for (int j = 0; j < 7; ++j) {
      ASSERT_LE(std::abs(cmd.qd(j)),
                params.params.velocity_limit_fraction * m.limits[j].velocity + 1e-12);
      if (!c.report().acceleration_overridden) {
        ASSERT_LE(std::abs(cmd.qd(j) - qd_prev(j)),
                  params.period_s * params.params.acceleration_limits(j) + 1e-9)
            << "t = " << meas.t << " joint " << j + 1;
      }
    }
    overridden += c.report().acceleration_overridden;
    qd_prev = cmd.qd;
    EXPECT_DOUBLE_EQ(c.report().levels[0].scale, 1.0);
    min_wag_scale = std::min(min_wag_scale, c.report().levels[1].scale);
    meas.q = cmd.q;
  }
  EXPECT_LT(min_wag_scale, 0.9);  // the wag was cut back
  EXPECT_LT(overridden, 5);       // and the acceleration limits held nearly always
}

// Next to a joint's range on a perfect kinematic robot (it moves exactly as commanded): the
// joint-limit spring (28) pushes joint 1 away from its limit through the Maxwell law, and when
// the wag asks for more than the range the commanded position stays its margin inside it, braking
// within the acceleration limits.
TEST(Controller, NextToAJointsRangeTheSpringPushesAwayAndTheCommandBrakesInside) {
  const RobotModel& m = Iiwa();
  const double deg = M_PI / 180.0, upper = m.limits[0].upper, margin = 0.5 * deg;
  Stack params = CaseSix();
  params.tasks.erase(params.tasks.begin() + 1);  // circle + Maxwell with the spring
  Eigen::VectorXd q0 = StartPosture();
  q0(0) = upper - 5.0 * deg;  // 5 deg inside the 10 deg band of the spring
  Controller c = params.Make(m);
  Measurement meas{0.0, q0, Eigen::VectorXd::Zero(7), Eigen::VectorXd::Zero(7)};
  RobotData data(m);
  auto sense_gravity = [&] {  // the torque sensors read what holds the arm: no external torque
    ForwardKinematics(m, data, meas.q);
    Gravity(m, data, meas.tau);
  };
  sense_gravity();
  c.Reset(meas);
  double first_spring = 0.0;
  for (int k = 0; k * params.period_s < 3.0; ++k) {
    meas.t = k * params.period_s;
    if (k > 0) sense_gravity();
    const Command& cmd = c.Step(meas);
    if (k == 0) first_spring = c.report().tau_spring(0);
    // the spring points away from the limit (to lower q) inside the band, and is zero outside
    if (meas.q(0) > upper - 10.0 * deg)
      EXPECT_LT(c.report().tau_spring(0), 0.0) << "t = " << meas.t;
    if (meas.q(0) < upper - 10.0 * deg - 1e-9)
      EXPECT_EQ(c.report().tau_spring(0), 0.0) << "t = " << meas.t;
    meas.q = cmd.q;
    meas.qd = cmd.qd;
  }
  // (28): tau_max / sigma times the depth into the band: 320 N m / 10 deg x 5 deg
  EXPECT_NEAR(first_spring, -m.limits[0].effort * 0.5, 1e-6 * m.limits[0].effort);
  EXPECT_LT(meas.q(0), upper - 7.0 * deg) << "the law moved joint 1 away from its limit";

  // the wag from there asks for 60 deg more than the range: the command stops inside it
  Stack wag = CaseSix();
  wag.tasks.pop_back();
  Controller w = wag.Make(m);
  meas = Measurement{0.0, q0, Eigen::VectorXd::Zero(7), Eigen::VectorXd::Zero(7)};
  w.Reset(meas);
  Eigen::VectorXd qd_prev = Eigen::VectorXd::Zero(7);
  double highest = -1e9;
  for (int k = 0; k * wag.period_s < 3.0; ++k) {
    meas.t = k * wag.period_s;
    const Command& cmd = w.Step(meas);
    highest = std::max(highest, cmd.q(0));
    ASSERT_LE(cmd.q(0), upper - margin + 1e-9) << "t = " << meas.t;
    if (!w.report().acceleration_overridden) {
      for (int j = 0; j < 7; ++j) {
        ASSERT_LE(std::abs(cmd.qd(j) - qd_prev(j)),
                  wag.period_s * wag.params.acceleration_limits(j) + 1e-9)
            << "t = " << meas.t << " joint " << j + 1;
      }
    }
    qd_prev = cmd.qd;
    meas.q = cmd.q;
    meas.qd = cmd.qd;
  }
  EXPECT_GT(highest, upper - margin - 0.5 * deg) << "it went to the range, and stopped there";
}

}  // namespace controller_test
}  // namespace controller
