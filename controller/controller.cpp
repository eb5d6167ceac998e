#include "controller/controller.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "controller/joint_limits.h"
#include "controller/parameter_error.h"

namespace controller {
namespace {

std::vector<int> Dimensions(const std::vector<TaskParams>& tasks) {
  std::vector<int> dims;
  for (const TaskParams& t : tasks) dims.push_back(TaskDimension(t));
  return dims;
}

}  // namespace

void ControllerParams::Validate(int n, double period_s) const {
  if (!(observer_gain_per_s > 0.0) || !std::isfinite(observer_gain_per_s)) {
    throw ParameterError("observer_gain_per_s", "expected a number > 0");
  }
  if (!(observer_gain_per_s * period_s < 1.0)) {
    throw ParameterError("observer_gain_per_s", "expected a gain below 1 / control_period_s");
  }
  if (!(velocity_limit_fraction >= 1e-3 && velocity_limit_fraction <= 1.0)) {
    throw ParameterError("velocity_limit_fraction", "expected a fraction in (0, 1]");
  }
  if (acceleration_limits.size() != 0) {
    if (acceleration_limits.size() != n) {
      throw ParameterError(
          "acceleration_limits_rad_s2",
          "expected " + std::to_string(n) + " numbers (one per joint) or one number");
    }
    if (!(acceleration_limits.array() > 0.0).all() || !acceleration_limits.allFinite()) {
      throw ParameterError("acceleration_limits_rad_s2", "expected numbers > 0");
    }
  }
  try {
    dls.Validate();
  } catch (const ParameterError& e) {
    throw e.Within("dls");
  }
}

Controller::Controller(const RobotModel& model, double period_s, const ControllerParams& params,
                       const std::vector<TaskParams>& tasks, const ReferenceParams& reference)
    : model_(model),
      period_s_(period_s),
      params_(params),
      reference_params_(reference),
      data_(model),
      observer_(model.n, params.observer_gain_per_s),
      solver_(model.n, Dimensions(tasks), params.dls),
      box_(std::max(1, tasks.empty() ? 1 : TaskDimension(tasks[0])), model.n, params.dls),
      task_params_(tasks),
      momentum_(model.n),
      coriolis_T_qd_(model.n),
      gravity_(model.n),
      lower_(model.n),
      upper_(model.n),
      vmax_(params.velocity_limit_fraction * model.velocity_limits()),
      qd_prev_(Eigen::VectorXd::Zero(model.n)) {
  if (!(period_s > 0.0)) throw ParameterError("control_period_s", "expected a period > 0 s");
  params.Validate(model.n, period_s);
  ValidateTaskStack(tasks, model.n);
  ValidateReference(reference);
  for (const TaskParams& spec : tasks) {
    if (const auto* p = std::get_if<TipPositionParams>(&spec)) {
      tasks_.emplace_back(std::make_unique<TipTask>(model, *p));
    } else if (const auto* p = std::get_if<TipPoseParams>(&spec)) {
      tasks_.emplace_back(std::make_unique<TipTask>(model, *p));
    } else if (const auto* p = std::get_if<JointTrackingParams>(&spec)) {
      tasks_.emplace_back(std::make_unique<JointTrackingTask>(*p));
    } else {
      compliance_level_ = static_cast<int>(tasks_.size());
      tasks_.emplace_back(
          std::make_unique<ComplianceTask>(model, std::get<ComplianceParams>(spec)));
    }
  }
  inputs_ = solver_.MakeInputs();
  reference_ = MakeReference(reference, Eigen::Vector3d::Zero());
  command_.q = Eigen::VectorXd::Zero(model.n);
  command_.qd = Eigen::VectorXd::Zero(model.n);
  report_.tau_ext_hat = Eigen::VectorXd::Zero(model.n);
  report_.tau_spring = Eigen::VectorXd::Zero(model.n);
  report_.compliance_displacement = Eigen::VectorXd::Zero(model.n);
  report_.compliance_integral = Eigen::VectorXd::Zero(model.n);
  report_.levels.resize(tasks.size());
}

Controller::~Controller() = default;

const ComplianceTask* Controller::compliance() const {
  return compliance_level_ < 0
             ? nullptr
             : static_cast<const ComplianceTask*>(tasks_[compliance_level_].get());
}

void Controller::ComputeDynamics(const Measurement& m) {
  ForwardKinematics(model_, data_, m.q);
  ForwardVelocities(model_, data_, m.qd);
  MomentumAndCoriolis(model_, data_, momentum_, coriolis_T_qd_);
  Gravity(model_, data_, gravity_);
}

void Controller::Reset(const Measurement& first) {
  t0_ = first.t;
  ComputeDynamics(first);
  observer_.Reset(momentum_);
  reference_ = MakeReference(reference_params_, FramePose(data_, model_.tool).translation());
  for (auto& task : tasks_) task->Reset(first.q, data_);
  command_.q = first.q;
  command_.qd.setZero();
}

const Command& Controller::Step(const Measurement& m) {
  const double dt = period_s_;
  const double t = m.t - t0_;

  // kinematics, dynamics and the observer at the measured state
  ComputeDynamics(m);
  observer_.Update(dt, momentum_, m.tau, coriolis_T_qd_, gravity_);

  // every level's Jacobian and task velocity
  reference_->Evaluate(t, &report_.p_desired, &v_desired_);
  const TaskInput in{t, dt, m.q, data_, observer_.residual(), report_.p_desired, v_desired_};
  for (size_t i = 0; i < tasks_.size(); ++i) tasks_[i]->Update(in, inputs_[i]);

  // the box: speed limits, the range, and braking before the range ends (joint_limits.h)
  VelocityBox(model_, vmax_, params_.range_margin_rad, params_.acceleration_limits, command_.q, dt,
              lower_, upper_);

  // task priority
  qd_prev_ = command_.qd;
  solver_.Solve(inputs_, lower_, upper_, command_.qd);

  // the acceleration limits around the last command, keeping the main task
  report_.acceleration_limited = report_.acceleration_overridden = false;
  if (params_.acceleration_limits.size() == model_.n) {
    AccelerationBox(params_.acceleration_limits, qd_prev_, dt, lower_, upper_);
    const bool inside =
        ((command_.qd.array() >= lower_.array()) && (command_.qd.array() <= upper_.array())).all();
    if (!inside) {
      report_.acceleration_limited = true;
      report_.acceleration_overridden = !box_.Project(inputs_[0].J, solver_.main_task_projector(),
                                                      qd_prev_, lower_, upper_, command_.qd);
    }
  }

  // the command
  command_.q += dt * command_.qd;

  // report
  report_.p_tip = FramePose(data_, model_.tool).translation();
  report_.tau_ext_hat = observer_.residual();
  for (size_t i = 0; i < tasks_.size(); ++i) report_.levels[i] = solver_.reports()[i];
  if (const ComplianceTask* compliance_task = compliance()) {
    report_.tau_spring = compliance_task->spring();
    report_.compliance_displacement = compliance_task->law().displacement();
    report_.compliance_integral = compliance_task->law().torque_integral();
  }
  return command_;
}

}  // namespace controller
