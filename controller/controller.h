// The controller: a measurement in, a joint command out, every control period.
//
// Like a program on KUKA's Sunrise/FRI interface (SPEC section 5), it reads the measured joint
// positions, velocities and link-side joint torques, and sends a joint velocity command with the
// joint position it integrates to. Inside one Step():
//   1. kinematics and dynamics of the measured state (rigid_body.h),
//   2. the momentum observer's estimate of tau_ext (momentum_observer.h),
//   3. each level of the task stack gives its Jacobian and task velocity (tasks.h),
//   4. recursive task priority with damped inverses and task scaling (task_priority.h),
//   5. the joint limits (joint_limits.h), the acceleration limits by saturation in the main
//      task's null space (box_projection.h),
//   6. the command: qd_cmd, and q_cmd += dt qd_cmd.
// Step() allocates no heap memory and does not throw.
#pragma once

#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

#include "controller/box_projection.h"
#include "controller/damped_least_squares.h"
#include "controller/momentum_observer.h"
#include "controller/reference.h"
#include "controller/rigid_body.h"
#include "controller/robot_interface.h"
#include "controller/robot_model.h"
#include "controller/task_priority.h"
#include "controller/tasks.h"

namespace controller {

// The controller's own settings (a scenario's `controller:` section).
struct ControllerParams {
  double observer_gain_per_s = 100.0;     // K_obs of (13), 1/s
  double velocity_limit_fraction = 0.95;  // commands stay within this fraction of Table 1 speeds
  double range_margin_rad =
      0.5 * M_PI / 180.0;  // commanded positions stay this far inside the ranges
  // joint acceleration limits of the command, rad/s^2 (empty: none); see joint_limits.h
  Eigen::VectorXd acceleration_limits;
  DlsParams dls;

  // throws ParameterError naming the key (acceleration_limits_rad_s2, dls.epsilon, ...)
  void Validate(int n, double period_s) const;
};

// What one step did, for logs and statistics (sized at construction).
struct StepReport {
  Eigen::Vector3d p_tip = Eigen::Vector3d::Zero();      // tip position from measured q, W
  Eigen::Vector3d p_desired = Eigen::Vector3d::Zero();  // the reference, W
  Eigen::VectorXd tau_ext_hat;                          // observer estimate, N m
  Eigen::VectorXd tau_spring;                           // joint-limit spring, N m
  Eigen::VectorXd compliance_displacement;              // the law's state dq, rad
  Eigen::VectorXd compliance_integral;                  // Maxwell: int tau dt, N m s
  std::vector<LevelReport> levels;
  bool acceleration_limited = false;     // the acceleration limits were met with the main task kept
  bool acceleration_overridden = false;  // they could not be: the main task was given priority
};

class Controller {
 public:
  // Throws ParameterError (keys of the scenario: observer_gain_per_s, tasks.2.Cd, radius_m ...).
  Controller(const RobotModel& model, double period_s, const ControllerParams& params,
             const std::vector<TaskParams>& tasks, const ReferenceParams& reference);
  ~Controller();
  // a copy that goes on from this controller's state on its own (the tasks cloned with their
  // state, the reference shared: it is fixed at Reset)
  Controller(const Controller& other) = default;
  Controller& operator=(const Controller&) = delete;

  // Start at time t0 and posture q0 (measured), commanding q0.
  void Reset(const Measurement& first);

  // One control period. Returns the command for the next period.
  const Command& Step(const Measurement& measurement);

  const StepReport& report() const { return report_; }
  const RobotModel& model() const { return model_; }
  const ControllerParams& params() const { return params_; }
  double period() const { return period_s_; }
  const Trajectory& reference() const { return *reference_; }  // built at Reset
  const Command& command() const { return command_; }
  // the projector the compliance level acts in (identity without a compliance level)
  const Eigen::MatrixXd& compliance_projector() const { return solver_.last_level_projector(); }

 private:
  void ComputeDynamics(const Measurement& m);
  const ComplianceTask* compliance() const;  // nullptr without a compliance level

  const RobotModel& model_;
  double period_s_;
  ControllerParams params_;
  ReferenceParams reference_params_;
  RobotData data_;
  MomentumObserver observer_;
  TaskPrioritySolver solver_;
  MainTaskBoxProjection box_;
  std::shared_ptr<const Trajectory> reference_;
  Eigen::Vector3d v_desired_ = Eigen::Vector3d::Zero();  // the reference's velocity this step
  std::vector<OwnedTask> tasks_;
  std::vector<TaskParams> task_params_;
  int compliance_level_ = -1;  // the compliance level's index in tasks_ (-1: none)
  std::vector<LevelInput> inputs_;
  Eigen::VectorXd momentum_, coriolis_T_qd_, gravity_, lower_, upper_, vmax_, qd_prev_;
  Command command_;
  StepReport report_;
  double t0_ = 0.0;
};

}  // namespace controller
