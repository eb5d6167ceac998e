// The levels of the task stack: each kind's parameters (one struct per kind, a TaskParams is one
// of them) and the task that builds the level's Jacobian and task velocity every period.
//
//   tip_position   the pen tip's 3-D position on the reference, with CLIK feedback
//                  xd = v_d + K (p_d - p)
//   tip_pose       the same and the start orientation held (6-D), the orientation error as the
//                  rotation vector of R_d R^T
//   joint_tracking one joint follows offset + a(t) sin(omega t): xd = qd_d + K (q_d - q), with the
//                  amplitude a(t) faded in by a quintic over fade_in_s (a joint cannot step its
//                  speed from 0 to the wag's 2.09 rad/s: the servo would saturate)
//   voigt, maxwell the null-space compliance: a joint-space level whose velocity is the law's
//                  output for tau_ext_hat and the joint-limit spring tau_s (viscoelastic_laws.h,
//                  (28)); Maxwell integrates tau_ext_hat only, as (30) and (32)
//
// A stack: the reference task first, any joint tasks, the compliance level (if any) last; it
// leaves no null space. ValidateTaskStack() is the one place that rule is checked.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <memory>
#include <optional>
#include <variant>
#include <vector>

#include "controller/rigid_body.h"
#include "controller/robot_model.h"
#include "controller/task_priority.h"
#include "controller/trajectory.h"
#include "controller/viscoelastic_laws.h"

namespace controller {

struct TipPositionParams {
  double gain_per_s = 50.0;  // position feedback gain, 1/s
  void Validate() const;
};

struct TipPoseParams {
  double gain_per_s = 50.0;              // position feedback gain, 1/s
  double orientation_gain_per_s = 50.0;  // orientation feedback gain, 1/s
  void Validate() const;
};

struct JointTrackingParams {
  int joint = 0;  // 0-based joint index
  double amplitude_rad = M_PI / 3.0;
  double omega_rad_per_s = 2.0;
  double gain_per_s = 10.0;
  double fade_in_s = 1.0;            // the amplitude rises smoothly from 0 over this time
  std::optional<double> offset_rad;  // default: the joint's start position
  void Validate(int n) const;
};

struct ComplianceParams {
  ViscoelasticModel model = ViscoelasticModel::kMaxwell;
  ViscoelasticParams law;
  bool joint_limit_spring = true;
  double spring_sigma_rad = 10.0 * M_PI / 180.0;  // the band sigma of (28)
  void Validate(int n) const;
};

using TaskParams =
    std::variant<TipPositionParams, TipPoseParams, JointTrackingParams, ComplianceParams>;

int TaskDimension(const TaskParams& params);  // 3, 6, 1, or 0 for the joint-space level
bool IsReferenceTask(const TaskParams& params);
// Each level's own check, and the order of the stack. Keys: "tasks" or "tasks.<i>.<key>".
void ValidateTaskStack(const std::vector<TaskParams>& tasks, int n);
// The stack's compliance level, or null.
const ComplianceParams* FindCompliance(const std::vector<TaskParams>& tasks);

// What a level sees each period: the time since the start, the period, the measured posture,
// its kinematics and the observer's estimate of the external torque.
struct TaskInput {
  double t, dt;
  const Eigen::VectorXd& q;
  const RobotData& data;
  const Eigen::VectorXd& tau_ext_hat;
  const Eigen::Vector3d &p_desired, &v_desired;  // the reference at t, evaluated once a step
};

// Builds the Jacobian and the task velocity of one level.
class Task {
 public:
  virtual ~Task() = default;
  // at the start: the measured posture and its kinematics
  virtual void Reset(const Eigen::VectorXd& q0, const RobotData& data) = 0;
  virtual void Update(const TaskInput& in, LevelInput& out) = 0;
  // a copy that goes on from this task's state
  virtual std::unique_ptr<Task> Clone() const = 0;
};

// A level's task held by value: a copy clones it, state and all, so that whatever holds tasks
// copies itself member by member
class OwnedTask {
 public:
  explicit OwnedTask(std::unique_ptr<Task> task) : task_(std::move(task)) {}
  OwnedTask(const OwnedTask& other) : task_(other.task_->Clone()) {}
  OwnedTask(OwnedTask&&) noexcept = default;
  OwnedTask& operator=(const OwnedTask& other) {
    task_ = other.task_->Clone();
    return *this;
  }
  OwnedTask& operator=(OwnedTask&&) noexcept = default;
  Task* operator->() const { return task_.get(); }
  Task* get() const { return task_.get(); }

 private:
  std::unique_ptr<Task> task_;
};

// tip_position (3-D) and tip_pose (6-D, with the orientation rows)
class TipTask final : public Task {
 public:
  TipTask(const RobotModel& model, const TipPositionParams& params);
  TipTask(const RobotModel& model, const TipPoseParams& params);
  void Reset(const Eigen::VectorXd& q0, const RobotData& data) override;
  void Update(const TaskInput& in, LevelInput& out) override;
  std::unique_ptr<Task> Clone() const override { return std::make_unique<TipTask>(*this); }

 private:
  const RobotModel& model_;
  bool pose_;
  double gain_, orientation_gain_;
  Eigen::Matrix3d R_d_ = Eigen::Matrix3d::Identity();  // pose: the start orientation, held
};

class JointTrackingTask final : public Task {
 public:
  explicit JointTrackingTask(const JointTrackingParams& params) : params_(params) {}
  void Reset(const Eigen::VectorXd& q0, const RobotData& data) override;
  void Update(const TaskInput& in, LevelInput& out) override;
  std::unique_ptr<Task> Clone() const override {
    return std::make_unique<JointTrackingTask>(*this);
  }

 private:
  JointTrackingParams params_;
  double offset_ = 0.0;
};

class ComplianceTask final : public Task {
 public:
  ComplianceTask(const RobotModel& model, const ComplianceParams& params);
  void Reset(const Eigen::VectorXd&, const RobotData&) override { law_.Reset(); }
  void Update(const TaskInput& in, LevelInput& out) override;
  std::unique_ptr<Task> Clone() const override { return std::make_unique<ComplianceTask>(*this); }
  const ViscoelasticLaw& law() const { return law_; }
  const Eigen::VectorXd& spring() const { return tau_s_; }  // tau_s of (28), N m

 private:
  ComplianceParams params_;
  ViscoelasticLaw law_;
  Eigen::VectorXd q_min_, q_max_, tau_max_, tau_s_;
};

}  // namespace controller
