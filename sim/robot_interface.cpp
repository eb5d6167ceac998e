#include "sim/robot_interface.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace sim {

double Push::Profile(double t) const {
  const double u = (t - spec.start_s) / spec.duration_s;
  if (u < 0.0 || u > 1.0) return 0.0;
  return spec.profile == "constant" ? 1.0 : std::sin(M_PI * u);
}

SimulatedRobot::SimulatedRobot(const mjModel* m, const controller::RobotModel& robot,
                               const Scenario& scenario, std::vector<Push> pushes,
                               uint64_t noise_seed)
    : model_(m),
      data_(mj_makeData(m)),
      robot_(robot),
      n_(robot.n),
      period_(scenario.control_period_s()),
      kp_(scenario.servo_kp),
      kd_(scenario.servo_kd),
      effort_(robot.effort_limits()),
      vlim_(robot.velocity_limits()),
      lower_(robot.lower()),
      upper_(robot.upper()),
      noise_(scenario.noise),
      pushes_(std::move(pushes)),
      rng_(noise_seed),
      tau_ext_(Eigen::VectorXd::Zero(robot.n)),
      tau_joint_(Eigen::VectorXd::Zero(robot.n)),
      tau_motor_(Eigen::VectorXd::Zero(robot.n)),
      tau_friction_(Eigen::VectorXd::Zero(robot.n)),
      jacp_(3, robot.n) {
  if (m->nv != robot.n || m->nu != robot.n) {
    throw std::runtime_error("the scene has " + std::to_string(m->nv) + " joints and " +
                             std::to_string(m->nu) + " motors; the robot model has " +
                             std::to_string(robot.n) + " joints");
  }
  substeps_ = static_cast<int>(std::lround(period_ / m->opt.timestep));
  tip_body_ = mj_name2id(m, mjOBJ_BODY, robot.tool_link.c_str());
  if (tip_body_ < 0) throw std::runtime_error("the scene has no body '" + robot.tool_link + "'");
  for (Push& p : pushes_) {
    p.body_id = mj_name2id(m, mjOBJ_BODY, p.spec.body.c_str());
    if (p.body_id < 0) throw std::runtime_error("the scene has no body '" + p.spec.body + "'");
  }
}

void SimulatedRobot::Reset(const Eigen::VectorXd& q0) {
  mj_resetData(model_, data_.get());
  for (int i = 0; i < n_; ++i) data_->qpos[i] = q0(i);
  mj_forward(model_, data_.get());
  // at rest the sensors read the gravity torques
  for (int i = 0; i < n_; ++i) tau_joint_(i) = data_->qfrc_bias[i];
  tau_ext_.setZero();
  monitor_ = LimitMonitor{};
  failure_.clear();
}

double SimulatedRobot::Gaussian() {
  // Box-Muller on 53-bit uniforms: the same numbers on every platform for a seed
  constexpr double kScale = 1.0 / 9007199254740992.0;
  const double u1 = (static_cast<double>(rng_() >> 11) + 0.5) * kScale;
  const double u2 = (static_cast<double>(rng_() >> 11) + 0.5) * kScale;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

void SimulatedRobot::Measure(controller::Measurement* out) {
  auto quantize = [](double v, double quantum) {
    return quantum > 0.0 ? quantum * std::round(v / quantum) : v;
  };
  out->t = data_->time;
  for (int i = 0; i < n_; ++i) {
    out->q(i) = quantize(data_->qpos[i] + noise_.q_std_rad * Gaussian(), noise_.q_quantum_rad);
    out->qd(i) = data_->qvel[i] + noise_.qd_std_rad_s * Gaussian();
    out->tau(i) = quantize(tau_joint_(i) + noise_.tau_std_nm * Gaussian(), noise_.tau_quantum_nm);
  }
}

Eigen::Vector3d SimulatedRobot::tip_position() const {
  return Eigen::Map<const Eigen::Vector3d>(data_->xpos + 3 * tip_body_);
}

std::vector<SimulatedRobot::ActivePush> SimulatedRobot::ActivePushes() const {
  std::vector<ActivePush> active;
  for (const Push& p : pushes_) {
    const double a = p.Profile(data_->time);
    if (a == 0.0) continue;
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(data_->xmat +
                                                                           9 * p.body_id);
    const Eigen::Vector3d x(data_->xpos + 3 * p.body_id);
    active.push_back({x + R * p.spec.point_m, a * p.spec.force_n});
  }
  return active;
}

void SimulatedRobot::ApplyPushes() {
  // forces on bodies, and their true joint-space image J^T F
  mju_zero(data_->xfrc_applied, 6 * model_->nbody);
  tau_ext_.setZero();
  push_force_.setZero();
  for (const Push& p : pushes_) {
    const double a = p.Profile(data_->time);
    if (a == 0.0) continue;
    const Eigen::Vector3d F = a * p.spec.force_n;
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(data_->xmat +
                                                                           9 * p.body_id);
    const Eigen::Vector3d x(data_->xpos + 3 * p.body_id);
    const Eigen::Vector3d point = x + R * p.spec.point_m;
    // a pure force at `point` is the force plus the torque (point - com) x F at the body's com
    const Eigen::Vector3d com(data_->xipos + 3 * p.body_id);
    const Eigen::Vector3d torque = (point - com).cross(F);
    for (int k = 0; k < 3; ++k) {
      data_->xfrc_applied[6 * p.body_id + k] += F(k);
      data_->xfrc_applied[6 * p.body_id + 3 + k] += torque(k);
    }
    mj_jac(model_, data_.get(), jacp_.data(), nullptr, point.data(), p.body_id);
    tau_ext_.noalias() += jacp_.transpose() * F;
    push_force_ += F;
  }
}

bool SimulatedRobot::Advance(const controller::Command& command) {
  auto fail = [this](const char* kind, const std::string& what) {
    std::ostringstream msg;
    msg << kind << ": t = " << data_->time << " s: " << what;
    failure_ = msg.str();
    return false;
  };

  // the command against the limits, before it is applied
  for (int i = 0; i < n_; ++i) {
    const double ratio = std::abs(command.qd(i)) / vlim_(i);
    monitor_.max_velocity_ratio = std::max(monitor_.max_velocity_ratio, ratio);
    const double margin = std::min(command.q(i) - lower_(i), upper_(i) - command.q(i));
    monitor_.min_command_range_margin_rad = std::min(monitor_.min_command_range_margin_rad, margin);
    if (!std::isfinite(command.qd(i)) || !std::isfinite(command.q(i))) {
      return fail("unstable", "joint " + std::to_string(i + 1) + " command is not finite");
    }
    if (ratio > 1.0) {
      return fail("limit_violation", "joint " + std::to_string(i + 1) + " commanded " +
                                         std::to_string(command.qd(i)) + " rad/s, limit " +
                                         std::to_string(vlim_(i)) + " rad/s");
    }
    if (margin < 0.0) {
      return fail("limit_violation", "joint " + std::to_string(i + 1) + " commanded to " +
                                         std::to_string(command.q(i)) + " rad, outside its range");
    }
  }

  const double t_end = data_->time + period_;
  for (int s = 0; s < substeps_; ++s) {
    for (int i = 0; i < n_; ++i) {
      if (!std::isfinite(data_->qpos[i]) || !std::isfinite(data_->qvel[i])) {
        return fail("unstable", "joint " + std::to_string(i + 1) + " state is not finite");
      }
    }
    // positions and velocities, bias forces
    mj_step1(model_, data_.get());
    ApplyPushes();

    // servo and drive friction
    const double remaining = t_end - data_->time;
    for (int i = 0; i < n_; ++i) {
      const double q = data_->qpos[i], qd = data_->qvel[i];
      const double q_ref = command.q(i) - command.qd(i) * remaining;
      const double demand =
          kp_(i) * (q_ref - q) + kd_(i) * (command.qd(i) - qd) + data_->qfrc_bias[i];
      monitor_.max_torque_ratio =
          std::max(monitor_.max_torque_ratio, std::abs(demand) / effort_(i));
      if (std::abs(demand) > effort_(i)) {
        ++monitor_.saturated_steps;
        return fail("limit_violation", "joint " + std::to_string(i + 1) + " servo needs " +
                                           std::to_string(demand) + " N m, limit " +
                                           std::to_string(effort_(i)) + " N m");
      }
      tau_motor_(i) = std::clamp(demand, -effort_(i), effort_(i));
      tau_friction_(i) = -robot_.damping(i) * qd - robot_.friction(i) * std::tanh(qd / 0.01);
      data_->ctrl[i] = tau_motor_(i);
      data_->qfrc_applied[i] = tau_friction_(i);
    }

    // forces, acceleration, integration; MuJoCo's own warnings (it resets a diverged state)
    mj_step2(model_, data_.get());
    for (int w = 0; w < mjNWARNING; ++w) {
      if (data_->warning[w].number > 0) {
        return fail("unstable", "MuJoCo warning " + std::to_string(w) + " (info " +
                                    std::to_string(data_->warning[w].lastinfo) + ")");
      }
    }

    // the link-side torque sensors; the true state against the limits
    for (int i = 0; i < n_; ++i) {
      const double tau_j = tau_motor_(i) + tau_friction_(i) + data_->qfrc_constraint[i] -
                           model_->dof_armature[i] * data_->qacc[i];
      tau_joint_(i) = (s == 0 ? 0.0 : tau_joint_(i)) + tau_j / substeps_;
      const double q = data_->qpos[i];
      monitor_.max_measured_velocity_ratio =
          std::max(monitor_.max_measured_velocity_ratio, std::abs(data_->qvel[i]) / vlim_(i));
      monitor_.min_range_margin_rad =
          std::min(monitor_.min_range_margin_rad, std::min(q - lower_(i), upper_(i) - q));
      if (!std::isfinite(q) || !std::isfinite(data_->qvel[i])) {
        return fail("unstable", "joint " + std::to_string(i + 1) + " state is not finite");
      }
      if (std::abs(data_->qvel[i]) > 10.0 * vlim_(i)) {
        return fail("unstable", "joint " + std::to_string(i + 1) + " speed " +
                                    std::to_string(data_->qvel[i]) + " rad/s, ten times its limit");
      }
    }
  }
  return true;
}

}  // namespace sim
