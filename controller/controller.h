// The controller: a measurement in, a joint command out, every control period.
//
// Like a program on KUKA's Sunrise/FRI interface (SPEC section 5), it reads the measured joint
// positions, velocities and link-side joint torques, and sends a joint velocity command with the
// joint position it integrates to. Inside one Step():
//   1. kinematics and dynamics of the measured state (rigid_body.h),
//   2. the momentum observer's estimate of tau_ext (momentum_observer.h),
//   3. each level of the task stack gives its Jacobian and task velocity (tasks below),
//   4. recursive task priority with damped inverses and task scaling (task_priority.h),
//   5. the acceleration limits, by saturation in the main task's null space (box_projection.h),
//   6. the command: qd_cmd, and q_cmd += dt qd_cmd.
// Step() allocates no heap memory and does not throw.
#pragma once

#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

#include "controller/box_projection.h"
#include "controller/circle_trajectory.h"
#include "controller/damped_least_squares.h"
#include "controller/momentum_observer.h"
#include "controller/rigid_body.h"
#include "controller/robot_model.h"
#include "controller/task_priority.h"
#include "controller/viscoelastic_laws.h"

namespace controller {

// One level of the task stack, as a scenario describes it.
struct TaskSpec {
  enum class Type { kTipPosition, kTipPose, kJointTracking, kVoigt, kMaxwell };
  Type type = Type::kTipPosition;

  // tip position / pose: follow the circle with CLIK feedback xd = xd_d + gain (x_d - x)
  double gain_per_s = 50.0;            // position feedback gain, 1/s
  double orientation_gain_per_s = 50.0;  // pose only: orientation feedback gain, 1/s

  // joint tracking: q_d(t) = offset + a(t) sin(omega t); qd = qd_d + gain (q_d - q), with the
  // amplitude a(t) faded in by a quintic from 0 to `amplitude_rad` over `fade_in_s` (a joint
  // cannot step its speed from 0 to the wag's 2.09 rad/s: the servo would saturate)
  int joint = 0;                     // 0-based joint index
  double amplitude_rad = M_PI / 3.0;
  double omega_rad_per_s = 2.0;
  bool offset_from_start = true;     // offset = the joint's start position (else offset_rad)
  double offset_rad = 0.0;
  double fade_in_s = 1.0;            // the amplitude rises smoothly from 0 over this time

  // Voigt / Maxwell null-space compliance, driven by tau_ext_hat + tau_s (28)
  ViscoelasticParams viscoelastic;
  bool joint_limit_spring = true;
  double spring_sigma_rad = 10.0 * M_PI / 180.0;  // the band sigma of (28)

  int dimension() const;  // 3, 6, 1, or 0 for joint-space levels
  bool is_compliance() const { return type == Type::kVoigt || type == Type::kMaxwell; }
};

struct ControllerParams {
  double period_s = 0.002;               // control period
  std::vector<TaskSpec> tasks;           // priority order, highest first
  CircleParams circle;                   // the main task's reference
  DlsParams dls;
  double observer_gain_per_s = 100.0;    // K_obs of (13), 1/s
  double velocity_limit_fraction = 0.95; // commands stay within this fraction of Table 1 speeds
  double range_margin_rad = 0.5 * M_PI / 180.0;  // commanded positions stay this far inside the ranges
  // joint acceleration limits of the command, rad/s^2 (empty: none); see box_projection.h
  Eigen::VectorXd acceleration_limits;

  void Validate(const RobotModel& model) const;  // throws std::invalid_argument naming the field
};

struct Measurement {
  double t = 0.0;          // s
  Eigen::VectorXd q;       // rad
  Eigen::VectorXd qd;      // rad/s
  Eigen::VectorXd tau;     // link-side joint torque, N m
};

struct Command {
  Eigen::VectorXd q;   // rad, position the command integrates to at the end of the period
  Eigen::VectorXd qd;  // rad/s
};

// What one step did, for logs and statistics (sized at construction).
struct StepReport {
  Eigen::Vector3d p_tip = Eigen::Vector3d::Zero();      // tip position from measured q, W
  Eigen::Vector3d p_desired = Eigen::Vector3d::Zero();  // circle reference, W
  Eigen::VectorXd tau_ext_hat;                          // observer estimate, N m
  Eigen::VectorXd tau_spring;                           // joint-limit spring, N m
  Eigen::VectorXd compliance_displacement;              // the law's state dq, rad
  Eigen::VectorXd compliance_integral;                  // Maxwell: int tau dt, N m s
  std::vector<LevelReport> levels;
  bool acceleration_limited = false;  // the acceleration limits were met with the main task kept
  bool acceleration_overridden = false;  // they could not be: the main task was given priority
};

// Builds the task Jacobians and velocities of one level.
class Task {
 public:
  virtual ~Task() = default;
  virtual void Reset(const Eigen::VectorXd& q0, const RobotData& data) = 0;
  virtual void Update(double t, double dt, const Eigen::VectorXd& q, const RobotData& data,
                      const Eigen::VectorXd& tau_ext_hat, LevelInput& out) = 0;
};

class Controller {
 public:
  Controller(const RobotModel& model, const ControllerParams& params);
  ~Controller();

  // Start at time t0 and posture q0 (measured), commanding q0.
  void Reset(const Measurement& first);

  // One control period. Returns the command for the next period.
  const Command& Step(const Measurement& measurement);

  const StepReport& report() const { return report_; }
  const RobotModel& model() const { return model_; }
  const ControllerParams& params() const { return params_; }
  const CircleTrajectory& circle() const { return *circle_; }
  const Command& command() const { return command_; }
  // the projector the compliance level acts in (identity without a compliance level)
  const Eigen::MatrixXd& compliance_projector() const { return solver_.last_level_projector(); }

 private:
  void ComputeDynamics(const Measurement& m);

  const RobotModel& model_;
  ControllerParams params_;
  RobotData data_;
  MomentumObserver observer_;
  TaskPrioritySolver solver_;
  MainTaskBoxProjection box_;
  std::unique_ptr<CircleTrajectory> circle_;
  std::vector<std::unique_ptr<Task>> tasks_;
  std::vector<LevelInput> inputs_;
  Eigen::MatrixXd M_;
  Eigen::VectorXd momentum_, coriolis_T_qd_, gravity_, lower_, upper_, vmax_, qd_prev_;
  Command command_;
  StepReport report_;
  double t0_ = 0.0;
};

}  // namespace controller
