#include "controller/controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace controller {
namespace {

// Tip position (3-D) on the circle with CLIK feedback: xd = v_d + K (p_d - p).
class TipPositionTask : public Task {
 public:
  TipPositionTask(const RobotModel& model, const CircleTrajectory* circle, double gain)
      : model_(model), circle_(circle), gain_(gain), J6_(6, model.n) {}

  void Reset(const Eigen::VectorXd&, const RobotData&) override {}

  void Update(double t, double, const Eigen::VectorXd&, const RobotData& data,
              const Eigen::VectorXd&, LevelInput& out) override {
    Eigen::Vector3d p_d, v_d;
    circle_->Evaluate(t, &p_d, &v_d);
    const Eigen::Vector3d p = FramePose(data, model_.tool).translation();
    FrameJacobian(model_, data, model_.tool, J6_);
    out.J = J6_.topRows<3>();
    out.xd = v_d + gain_ * (p_d - p);
  }

 private:
  const RobotModel& model_;
  const CircleTrajectory* circle_;
  double gain_;
  Eigen::MatrixXd J6_;
};

// Tip pose (6-D): the circle, and the start orientation held, orientation error as the rotation
// vector of R_d R^T.
class TipPoseTask : public Task {
 public:
  TipPoseTask(const RobotModel& model, const CircleTrajectory* circle, double gain,
              double orientation_gain)
      : model_(model), circle_(circle), gain_(gain), orientation_gain_(orientation_gain) {}

  void Reset(const Eigen::VectorXd&, const RobotData& data) override {
    R_d_ = FramePose(data, model_.tool).linear();
  }

  void Update(double t, double, const Eigen::VectorXd&, const RobotData& data,
              const Eigen::VectorXd&, LevelInput& out) override {
    Eigen::Vector3d p_d, v_d;
    circle_->Evaluate(t, &p_d, &v_d);
    const Eigen::Isometry3d X = FramePose(data, model_.tool);
    FrameJacobian(model_, data, model_.tool, out.J);
    const Eigen::AngleAxisd error(R_d_ * X.linear().transpose());
    out.xd.head<3>() = v_d + gain_ * (p_d - X.translation());
    out.xd.tail<3>() = orientation_gain_ * error.angle() * error.axis();
  }

 private:
  const RobotModel& model_;
  const CircleTrajectory* circle_;
  double gain_, orientation_gain_;
  Eigen::Matrix3d R_d_ = Eigen::Matrix3d::Identity();
};

// One joint follows offset + A sin(omega t): xd = qd_d + K (q_d - q).
class JointTrackingTask : public Task {
 public:
  explicit JointTrackingTask(const TaskSpec& spec) : spec_(spec), offset_(spec.offset_rad) {}

  void Reset(const Eigen::VectorXd& q0, const RobotData&) override {
    if (spec_.offset_from_start) offset_ = q0(spec_.joint);
  }

  void Update(double t, double, const Eigen::VectorXd& q, const RobotData&,
              const Eigen::VectorXd&, LevelInput& out) override {
    // faded amplitude a(t) and its rate
    double a = spec_.amplitude_rad, da = 0.0;
    if (spec_.fade_in_s > 0.0 && t < spec_.fade_in_s) {
      const double u = std::max(0.0, t / spec_.fade_in_s);
      a *= u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
      da = spec_.amplitude_rad * 30.0 * u * u * (1.0 - u) * (1.0 - u) / spec_.fade_in_s;
    }
    const double w = spec_.omega_rad_per_s;
    const double q_d = offset_ + a * std::sin(w * t);
    const double qd_d = a * w * std::cos(w * t) + da * std::sin(w * t);
    out.J.setZero();
    out.J(0, spec_.joint) = 1.0;
    out.xd(0) = qd_d + spec_.gain_per_s * (q_d - q(spec_.joint));
  }

 private:
  TaskSpec spec_;
  double offset_;
};

// Voigt or Maxwell null-space compliance: a joint-space level whose velocity is the law's output
// for tau = tau_ext_hat + tau_s.
class ComplianceTask : public Task {
 public:
  ComplianceTask(const RobotModel& model, const TaskSpec& spec)
      : spec_(spec),
        law_(spec.type == TaskSpec::Type::kVoigt ? ViscoelasticModel::kVoigt
                                                 : ViscoelasticModel::kMaxwell,
             spec.viscoelastic),
        q_min_(model.lower()),
        q_max_(model.upper()),
        tau_max_(model.effort_limits()),
        tau_s_(Eigen::VectorXd::Zero(model.n)),
        drive_(Eigen::VectorXd::Zero(model.n)) {}

  void Reset(const Eigen::VectorXd&, const RobotData&) override { law_.Reset(); }

  void Update(double, double dt, const Eigen::VectorXd& q, const RobotData&,
              const Eigen::VectorXd& tau_ext_hat, LevelInput& out) override {
    if (spec_.joint_limit_spring) {
      JointLimitSpring(q, q_min_, q_max_, tau_max_, spec_.spring_sigma_rad, tau_s_);
    }
    drive_ = tau_ext_hat + tau_s_;
    law_.Update(dt, drive_);
    out.xd = law_.velocity();
  }

  const ViscoelasticLaw& law() const { return law_; }
  const Eigen::VectorXd& spring() const { return tau_s_; }

 private:
  TaskSpec spec_;
  ViscoelasticLaw law_;
  Eigen::VectorXd q_min_, q_max_, tau_max_, tau_s_, drive_;
};

std::vector<int> Dimensions(const ControllerParams& params) {
  std::vector<int> dims;
  for (const TaskSpec& t : params.tasks) dims.push_back(t.dimension());
  return dims;
}

}  // namespace

int TaskSpec::dimension() const {
  switch (type) {
    case Type::kTipPosition:
      return 3;
    case Type::kTipPose:
      return 6;
    case Type::kJointTracking:
      return 1;
    case Type::kVoigt:
    case Type::kMaxwell:
      return 0;
  }
  return 0;
}

void ControllerParams::Validate(const RobotModel& model) const {
  auto fail = [](const std::string& what) { throw std::invalid_argument(what); };
  if (!(period_s > 0.0)) fail("period_s must be > 0");
  if (tasks.empty()) fail("tasks must have at least one level");
  if (!(observer_gain_per_s > 0.0)) fail("observer.gain_per_s must be > 0");
  if (!(observer_gain_per_s * period_s < 1.0)) {
    fail("observer.gain_per_s times the control period must be < 1 (discrete stability)");
  }
  if (!(velocity_limit_fraction > 0.0 && velocity_limit_fraction <= 1.0)) {
    fail("limits.velocity_fraction must be in (0, 1]");
  }
  circle.Validate();
  dls.Validate();
  if (acceleration_limits.size() != 0 &&
      (acceleration_limits.size() != model.n || !(acceleration_limits.array() > 0.0).all())) {
    fail("acceleration_limits must have one value > 0 per joint");
  }
  for (size_t i = 0; i < tasks.size(); ++i) {
    const TaskSpec& t = tasks[i];
    const std::string where = "tasks[" + std::to_string(i) + "]";
    if (t.dimension() == 0 && i + 1 != tasks.size()) {
      fail(where + ": a compliance level must be the last level (it leaves no null space)");
    }
    if ((t.type == TaskSpec::Type::kTipPosition || t.type == TaskSpec::Type::kTipPose) && i != 0) {
      fail(where + ": the circle task must be the first level");
    }
    if (!(t.gain_per_s >= 0.0)) fail(where + ".gain_per_s must be >= 0");
    if (t.type == TaskSpec::Type::kJointTracking && (t.joint < 0 || t.joint >= model.n)) {
      fail(where + ".joint must be between 1 and " + std::to_string(model.n));
    }
    if (t.is_compliance()) {
      try {
        t.viscoelastic.Validate(model.n);
      } catch (const std::invalid_argument& e) {
        fail(where + "." + e.what());
      }
      if (!(t.spring_sigma_rad > 0.0)) fail(where + ".spring_sigma_deg must be > 0");
    }
  }
}

Controller::Controller(const RobotModel& model, const ControllerParams& params)
    : model_(model),
      params_(params),
      data_(model),
      observer_(model.n, params.observer_gain_per_s),
      solver_(model.n, Dimensions(params), params.dls),
      box_(std::max(1, params.tasks.empty() ? 1 : params.tasks[0].dimension()), model.n, params.dls),
      circle_(std::make_unique<CircleTrajectory>(params.circle, Eigen::Vector3d::Zero())),
      M_(model.n, model.n),
      momentum_(model.n),
      coriolis_T_qd_(model.n),
      gravity_(model.n),
      lower_(model.n),
      upper_(model.n),
      vmax_(params.velocity_limit_fraction * model.velocity_limits()),
      qd_prev_(Eigen::VectorXd::Zero(model.n)) {
  params.Validate(model);
  for (const TaskSpec& spec : params.tasks) {
    switch (spec.type) {
      case TaskSpec::Type::kTipPosition:
        tasks_.push_back(std::make_unique<TipPositionTask>(model, circle_.get(), spec.gain_per_s));
        break;
      case TaskSpec::Type::kTipPose:
        tasks_.push_back(std::make_unique<TipPoseTask>(model, circle_.get(), spec.gain_per_s,
                                                       spec.orientation_gain_per_s));
        break;
      case TaskSpec::Type::kJointTracking:
        tasks_.push_back(std::make_unique<JointTrackingTask>(spec));
        break;
      case TaskSpec::Type::kVoigt:
      case TaskSpec::Type::kMaxwell:
        tasks_.push_back(std::make_unique<ComplianceTask>(model, spec));
        break;
    }
  }
  inputs_ = solver_.MakeInputs();
  command_.q = Eigen::VectorXd::Zero(model.n);
  command_.qd = Eigen::VectorXd::Zero(model.n);
  report_.tau_ext_hat = Eigen::VectorXd::Zero(model.n);
  report_.tau_spring = Eigen::VectorXd::Zero(model.n);
  report_.compliance_displacement = Eigen::VectorXd::Zero(model.n);
  report_.compliance_integral = Eigen::VectorXd::Zero(model.n);
  report_.levels.resize(params.tasks.size());
}

Controller::~Controller() = default;

void Controller::ComputeDynamics(const Measurement& m) {
  ForwardKinematics(model_, data_, m.q);
  ForwardVelocities(model_, data_, m.qd);
  MassMatrix(model_, data_, M_);
  momentum_.noalias() = M_ * m.qd;
  CoriolisTransposeTimesVelocity(model_, data_, coriolis_T_qd_);
  Gravity(model_, data_, gravity_);
}

void Controller::Reset(const Measurement& first) {
  t0_ = first.t;
  ComputeDynamics(first);
  observer_.Reset(momentum_);
  *circle_ = CircleTrajectory(params_.circle, FramePose(data_, model_.tool).translation());
  for (auto& task : tasks_) task->Reset(first.q, data_);
  command_.q = first.q;
  command_.qd.setZero();
}

const Command& Controller::Step(const Measurement& m) {
  const double dt = params_.period_s;
  const double t = m.t - t0_;

  // kinematics, dynamics and the observer at the measured state
  ComputeDynamics(m);
  observer_.Update(dt, momentum_, m.tau, coriolis_T_qd_, gravity_);

  // every level's Jacobian and task velocity
  for (size_t i = 0; i < tasks_.size(); ++i) {
    tasks_[i]->Update(t, dt, m.q, data_, observer_.residual(), inputs_[i]);
  }

  // the box: speed limits, and the commanded position kept inside the range over one period;
  // with acceleration limits also a speed from which the joint can still stop before its range
  // ends: braking by a dt each period from v = n a dt covers a dt^2 n (n + 1) / 2, so at the
  // distance d the speed is a dt (sqrt(1/4 + 2 d / (a dt^2)) - 1/2) (sqrt(2 a d) for dt -> 0),
  // written as 2 d / (dt (1/2 + sqrt(1/4 + 2 d / (a dt^2)))), which holds for a -> infinity too
  const bool braking = params_.acceleration_limits.size() == model_.n;
  auto braking_speed = [dt](double a, double d) {
    d = std::max(0.0, d);
    return 2.0 * d / (dt * (0.5 + std::sqrt(0.25 + 2.0 * d / (a * dt * dt))));
  };
  for (int j = 0; j < model_.n; ++j) {
    const JointLimits& lim = model_.limits[j];
    const double q_max = lim.upper - params_.range_margin_rad, q_min = lim.lower + params_.range_margin_rad;
    double up = std::min(vmax_(j), (q_max - command_.q(j)) / dt);
    double down = std::max(-vmax_(j), (q_min - command_.q(j)) / dt);
    if (braking) {
      const double a = params_.acceleration_limits(j);
      up = std::min(up, braking_speed(a, q_max - command_.q(j)));
      down = std::max(down, -braking_speed(a, command_.q(j) - q_min));
    }
    upper_(j) = std::max(0.0, up);
    lower_(j) = std::min(0.0, down);
  }

  // task priority
  qd_prev_ = command_.qd;
  solver_.Solve(inputs_, lower_, upper_, command_.qd);

  // the acceleration limits around the last command, keeping the main task
  report_.acceleration_limited = report_.acceleration_overridden = false;
  if (params_.acceleration_limits.size() == model_.n) {
    for (int j = 0; j < model_.n; ++j) {
      const double step = dt * params_.acceleration_limits(j);
      const double hi = std::min(upper_(j), qd_prev_(j) + step);
      lower_(j) = std::min(hi, std::max(lower_(j), qd_prev_(j) - step));
      upper_(j) = hi;
    }
    const bool inside = ((command_.qd.array() >= lower_.array()) &&
                         (command_.qd.array() <= upper_.array())).all();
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
  Eigen::Vector3d v_d;
  circle_->Evaluate(t, &report_.p_desired, &v_d);
  report_.tau_ext_hat = observer_.residual();
  for (size_t i = 0; i < tasks_.size(); ++i) {
    report_.levels[i] = solver_.reports()[i];
    if (params_.tasks[i].is_compliance()) {
      const auto& c = static_cast<const ComplianceTask&>(*tasks_[i]);
      report_.tau_spring = c.spring();
      report_.compliance_displacement = c.law().displacement();
      report_.compliance_integral = c.law().torque_integral();
    }
  }
  return command_;
}

}  // namespace controller
