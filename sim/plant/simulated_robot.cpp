#include "sim/plant/simulated_robot.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "controller/parameter_error.h"

namespace sim {

using controller::MessageNumber;
using controller::ParameterError;

namespace {

// by how much a value is past its bound: what six digits of both may not show
std::string Over(double by) { return " (" + MessageNumber(by) + " over)"; }

}  // namespace

ServoParams ServoParams::Uniform(int n, double kp, double kd) {
  return {Eigen::VectorXd::Constant(n, kp), Eigen::VectorXd::Constant(n, kd)};
}

void ServoParams::Validate(int n) const {
  for (const auto& [v, key] : {std::pair{&kp, "kp"}, std::pair{&kd, "kd"}}) {
    if (v->size() != n) {
      throw ParameterError(key, "expected " + std::to_string(n) +
                                    " numbers (one per joint) or one number; got " +
                                    std::to_string(v->size()));
    }
    if (!(v->array() > 0.0).all() || !v->allFinite())
      throw ParameterError(key, "expected numbers > 0");
  }
}

void NoiseParams::Validate() const {
  for (const auto& [v, key] :
       {std::pair{q_std_rad, "q_std_rad"}, std::pair{q_quantum_rad, "q_quantum_rad"},
        std::pair{qd_std_rad_s, "qd_std_rad_s"}, std::pair{tau_std_nm, "tau_std_nm"},
        std::pair{tau_quantum_nm, "tau_quantum_nm"}}) {
    if (!(v >= 0.0) || !std::isfinite(v)) throw ParameterError(key, "expected a number >= 0");
  }
  if (!tau_offset_nm.allFinite() || (tau_offset_nm.array().abs() > 100.0).any())
    throw ParameterError("tau_offset_nm", "expected offsets within +/-100 N m");
}

void InterfaceParams::Validate(int n) const {
  if (command_delay_periods < 0 || command_delay_periods > 100) {
    throw ParameterError("command_delay_periods", "expected a whole number of periods in [0, 100]");
  }
  auto per_joint = [n](const Eigen::VectorXd& v) {
    return "expected " + std::to_string(n) + " numbers (one per joint) or one number; got " +
           std::to_string(v.size());
  };
  if (joint_stiffness.size() != 0) {
    if (joint_stiffness.size() != n)
      throw ParameterError("joint_stiffness_nm_rad", per_joint(joint_stiffness));
    if (!(joint_stiffness.array() > 0.0).all() || !joint_stiffness.allFinite())
      throw ParameterError("joint_stiffness_nm_rad", "expected stiffnesses > 0 (or none: rigid)");
  }
  if (joint_damping.size() != 0) {
    if (joint_stiffness.size() == 0)
      throw ParameterError("joint_damping_nm_s_rad",
                           "needs joint_stiffness_nm_rad (elastic joints)",
                           {"joint_stiffness_nm_rad"});
    if (joint_damping.size() != n)
      throw ParameterError("joint_damping_nm_s_rad", per_joint(joint_damping));
    if (!(joint_damping.array() >= 0.0).all() || !joint_damping.allFinite())
      throw ParameterError("joint_damping_nm_s_rad", "expected numbers >= 0");
  }
}

SimulatedRobot::SimulatedRobot(const mjModel* m, const PlantModel& plant,
                               const PlantSettings& settings, std::vector<PushSpec> pushes,
                               uint64_t noise_seed, const mjModel* own_model,
                               std::vector<HandSpec> hands)
    : model_(m),
      data_(m),
      n_(plant.n()),
      period_(settings.control_period_s),
      kp_(settings.servo.kp),
      kd_(settings.servo.kd),
      effort_(plant.Column(&PlantJoint::effort)),
      vlim_(plant.Column(&PlantJoint::velocity)),
      lower_(plant.Column(&PlantJoint::lower)),
      upper_(plant.Column(&PlantJoint::upper)),
      damping_(plant.Column(&PlantJoint::damping)),
      friction_(plant.Column(&PlantJoint::friction)),
      noise_(settings.noise),
      interface_(settings.interface),
      own_model_(own_model),
      own_data_(own_model),
      rotor_(plant.Column(&PlantJoint::armature)),
      stiffness_(settings.interface.joint_stiffness),
      spring_damping_(settings.interface.joint_damping.size() != 0
                          ? settings.interface.joint_damping
                          : Eigen::VectorXd::Zero(plant.n())),
      offset_(settings.noise.tau_offset_nm.size() != 0 ? settings.noise.tau_offset_nm
                                                       : Eigen::VectorXd::Zero(plant.n())),
      theta_(Eigen::VectorXd::Zero(plant.n())),
      thetad_(Eigen::VectorXd::Zero(plant.n())),
      ff_(Eigen::VectorXd::Zero(plant.n())),
      pushes_(m, std::move(pushes)),
      hands_(m, std::move(hands)),
      board_(m, settings.board, FindLink(m, plant.tool_link).body),
      rng_(noise_seed),
      tau_ext_(Eigen::VectorXd::Zero(n_)),
      tau_joint_(Eigen::VectorXd::Zero(n_)),
      tau_motor_(Eigen::VectorXd::Zero(n_)),
      tau_friction_(Eigen::VectorXd::Zero(n_)),
      tau_contacts_(Eigen::VectorXd::Zero(m->nv)) {
  if (m->nv != n_ || m->nu != 0) {
    throw std::runtime_error("the scene has " + std::to_string(m->nv) + " joints and " +
                             std::to_string(m->nu) + " actuators; the plant's URDF has " +
                             std::to_string(n_) + " joints, which its drives move");
  }
  substeps_ = static_cast<int>(std::lround(period_ / m->opt.timestep));
  tip_ = FindLink(m, plant.tool_link);
  if (tip_.body < 0) throw std::runtime_error("the scene has no link '" + plant.tool_link + "'");
  if (interface_.feedforward == Feedforward::kOwnModel &&
      (own_model_ == nullptr || own_model_->nv != n_)) {
    throw std::runtime_error("the servo's feedforward from its own model needs that model, with " +
                             std::to_string(n_) + " joints");
  }
  if (interface_.elastic()) {
    for (int i = 0; i < n_; ++i) {
      if (!(rotor_(i) > 0.0)) {
        throw std::runtime_error(plant.urdf +
                                 ": elastic joints need each joint's rotor inertia "
                                 "(<transmission> with <mechanicalReduction> and <rotorInertia>)");
      }
      if (m->dof_armature[i] != 0.0 || m->dof_damping[i] != spring_damping_(i)) {
        throw std::runtime_error(
            "elastic joints: the scene must not give the links the rotors' "
            "inertia, and must give them the springs' damping (SceneParams)");
      }
    }
  }
}

void SimulatedRobot::ComputeFeedforward(const double* x, const double* xd) {
  if (interface_.feedforward == Feedforward::kExact) {
    // the plant's own bias forces at the link state: what an ideal model would give
    for (int i = 0; i < n_; ++i) ff_(i) = data_->qfrc_bias[i];
    return;
  }
  mjData* d = own_data_.get();
  for (int i = 0; i < n_; ++i) {
    d->qpos[i] = x[i];
    d->qvel[i] = xd[i];
  }
  mj_kinematics(own_model_, d);
  mj_comPos(own_model_, d);
  mj_comVel(own_model_, d);
  mj_rne(own_model_, d, 0, ff_.data());
}

void SimulatedRobot::Reset(const Eigen::VectorXd& q0) {
  mj_resetData(model_, data_.get());
  for (int i = 0; i < n_; ++i) data_->qpos[i] = q0(i);
  mj_forward(model_, data_.get());
  stepped_to_state_ = false;
  // at rest the sensors read the gravity torques; elastic joints start wound up to carry them
  for (int i = 0; i < n_; ++i) {
    tau_joint_(i) = data_->qfrc_bias[i];
    theta_(i) = q0(i) + (interface_.elastic() ? tau_joint_(i) / stiffness_(i) : 0.0);
  }
  thetad_.setZero();
  tau_ext_.setZero();
  // until the first commands act, the servo holds the start
  sent_.assign(interface_.command_delay_periods + 1,
               controller::Command{theta_, Eigen::VectorXd::Zero(n_)});
  next_sent_ = 0;
  monitor_ = LimitMonitor{};
  failure_.clear();
}

SimulatedRobot SimulatedRobot::PushFree() const {
  SimulatedRobot twin(*this);
  twin.pushes_ = Pushes(model_, {});
  twin.hands_ = Hands(model_, {});
  return twin;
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
  const bool elastic = interface_.elastic();  // the encoders are on the motors
  for (int i = 0; i < n_; ++i) {
    const double q = elastic ? theta_(i) : data_->qpos[i];
    const double qd = elastic ? thetad_(i) : data_->qvel[i];
    out->q(i) = quantize(q + noise_.q_std_rad * Gaussian(), noise_.q_quantum_rad);
    out->qd(i) = qd + noise_.qd_std_rad_s * Gaussian();
    out->tau(i) = quantize(tau_joint_(i) + offset_(i) + noise_.tau_std_nm * Gaussian(),
                           noise_.tau_quantum_nm);
  }
}

Eigen::Vector3d SimulatedRobot::tip_position() const { return tip_.position(data_.get()); }

bool SimulatedRobot::Advance(const controller::Command& received) {
  auto fail = [this](const char* kind, const std::string& what) {
    std::ostringstream msg;
    msg << kind << ": t = " << data_->time << " s: " << what;
    failure_ = msg.str();
    return false;
  };

  // the command against the limits, before it is applied
  for (int i = 0; i < n_; ++i) {
    const controller::Command& command = received;
    const double ratio = std::abs(command.qd(i)) / vlim_(i);
    monitor_.max_velocity_ratio = std::max(monitor_.max_velocity_ratio, ratio);
    const double margin = std::min(command.q(i) - lower_(i), upper_(i) - command.q(i));
    monitor_.min_command_range_margin_rad = std::min(monitor_.min_command_range_margin_rad, margin);
    if (!std::isfinite(command.qd(i)) || !std::isfinite(command.q(i))) {
      return fail("unstable", "joint " + std::to_string(i + 1) + " command is not finite");
    }
    if (ratio > 1.0) {
      return fail("limit_violation", "joint " + std::to_string(i + 1) + " commanded " +
                                         MessageNumber(command.qd(i)) + " rad/s, limit " +
                                         MessageNumber(vlim_(i)) + " rad/s" +
                                         Over(std::abs(command.qd(i)) - vlim_(i)));
    }
    if (margin < 0.0) {
      return fail("limit_violation", "joint " + std::to_string(i + 1) + " commanded to " +
                                         MessageNumber(command.q(i)) + " rad, outside its range (" +
                                         MessageNumber(lower_(i)) + ", " +
                                         MessageNumber(upper_(i)) + ") rad" + Over(-margin));
    }
  }

  // the command that acts now: the one sent command_delay_periods ago
  sent_[next_sent_] = received;
  next_sent_ = (next_sent_ + 1) % sent_.size();
  const controller::Command& command = sent_[next_sent_];  // sent command_delay_periods ago

  const bool elastic = interface_.elastic();
  const double h = model_->opt.timestep;
  const double t_end = data_->time + period_;
  for (int s = 0; s < substeps_; ++s) {
    for (int i = 0; i < n_; ++i) {
      if (!std::isfinite(data_->qpos[i]) || !std::isfinite(data_->qvel[i])) {
        return fail("unstable", "joint " + std::to_string(i + 1) + " state is not finite");
      }
    }
    // positions and velocities (the hands where they are over the step), bias forces: at the
    // period's first step already those of this state when nothing touched the arm and nothing
    // does now (the end of Advance, below)
    hands_.Move(data_.get(), h);
    if (s > 0 || !stepped_to_state_ || !Untouched()) mj_step1(model_, data_.get());
    stepped_to_state_ = false;
    pushes_.Apply(data_.get(), tau_ext_, push_force_);

    // servo and drive friction (and the motors of elastic joints)
    const double remaining = t_end - data_->time;
    if (elastic) {
      ComputeFeedforward(theta_.data(), thetad_.data());
    } else {
      ComputeFeedforward(data_->qpos, data_->qvel);
    }
    for (int i = 0; i < n_; ++i) {
      const double q = data_->qpos[i], qd = data_->qvel[i];
      const double q_ref = command.q(i) - command.qd(i) * remaining;
      double demand;
      if (elastic) {
        // implicit Euler of the motor, the link's state held over the step: solve for thetad
        const double K = stiffness_(i), D = spring_damping_(i), B = rotor_(i);
        const double coulomb = friction_(i) * std::tanh(thetad_(i) / 0.01);
        const double rhs =
            B * thetad_(i) + h * (kp_(i) * (q_ref - theta_(i)) + kd_(i) * command.qd(i) -
                                  K * (theta_(i) - q) + D * qd - coulomb + ff_(i));
        const double lhs = B + h * (kd_(i) + D + damping_(i)) + h * h * (kp_(i) + K);
        thetad_(i) = rhs / lhs;
        theta_(i) += h * thetad_(i);
        demand = kp_(i) * (q_ref - theta_(i)) + kd_(i) * (command.qd(i) - thetad_(i)) + ff_(i);
        tau_friction_(i) = -damping_(i) * thetad_(i) - coulomb;
      } else {
        demand = kp_(i) * (q_ref - q) + kd_(i) * (command.qd(i) - qd) + ff_(i);
        tau_friction_(i) = -damping_(i) * qd - friction_(i) * std::tanh(qd / 0.01);
      }
      monitor_.max_torque_ratio =
          std::max(monitor_.max_torque_ratio, std::abs(demand) / effort_(i));
      if (std::abs(demand) > effort_(i)) {
        ++monitor_.saturated_steps;
        return fail("limit_violation", "joint " + std::to_string(i + 1) + " servo needs " +
                                           MessageNumber(demand) + " N m, limit " +
                                           MessageNumber(effort_(i)) + " N m" +
                                           Over(std::abs(demand) - effort_(i)));
      }
      tau_motor_(i) = demand;
      if (elastic) {
        // the link feels the spring (the sensor's torque), not the motor
        // (the spring's damping of the link's own speed is MuJoCo's joint damping, implicit)
        data_->qfrc_applied[i] = stiffness_(i) * (theta_(i) - q) + spring_damping_(i) * thetad_(i);
      } else {
        data_->qfrc_applied[i] = tau_motor_(i) + tau_friction_(i);
      }
    }

    // forces, acceleration, integration; MuJoCo's own warnings (it resets a diverged state)
    mj_step2(model_, data_.get());
    for (int w = 0; w < mjNWARNING; ++w) {
      if (data_->warning[w].number > 0) {
        return fail("unstable", "MuJoCo warning " + std::to_string(w) + " (info " +
                                    std::to_string(data_->warning[w].lastinfo) + ")");
      }
    }

    // the contacts of the hands and the pen, which MuJoCo solved in the step: external torques
    tau_contacts_.setZero();
    hands_.Feel(data_.get(), h, tau_contacts_, push_force_);
    board_.Feel(data_.get(), tau_contacts_, push_force_);
    tau_ext_ += tau_contacts_;

    // the link-side torque sensors (the constraints' torques but the contacts': the joint
    // limits); the true state against the limits
    for (int i = 0; i < n_; ++i) {
      const double tau_j = elastic
                               ? data_->qfrc_applied[i] - spring_damping_(i) * data_->qvel[i]
                               : tau_motor_(i) + tau_friction_(i) + data_->qfrc_constraint[i] -
                                     tau_contacts_(i) - model_->dof_armature[i] * data_->qacc[i];
      tau_joint_(i) = (s == 0 ? 0.0 : tau_joint_(i)) + tau_j / substeps_;
      const double q = data_->qpos[i];
      // the joint's speed as the robot knows it and limits it: its motor's (elastic joints: the
      // link swings about it on the spring, unseen by any encoder)
      const double speed = elastic ? thetad_(i) : data_->qvel[i];
      monitor_.max_measured_velocity_ratio =
          std::max(monitor_.max_measured_velocity_ratio, std::abs(speed) / vlim_(i));
      monitor_.min_range_margin_rad =
          std::min(monitor_.min_range_margin_rad, std::min(q - lower_(i), upper_(i) - q));
      if (!std::isfinite(q) || !std::isfinite(data_->qvel[i])) {
        return fail("unstable", "joint " + std::to_string(i + 1) + " state is not finite");
      }
      if (std::abs(speed) > vlim_(i)) {  // the true speed, not only the command
        return fail("limit_violation", "joint " + std::to_string(i + 1) + " moves at " +
                                           MessageNumber(speed) + " rad/s, above its limit " +
                                           MessageNumber(vlim_(i)) + " rad/s" +
                                           Over(std::abs(speed) - vlim_(i)));
      }
    }
  }
  // mj_step2 integrates the state but leaves the positions of the bodies those of the state
  // before it: bring them to the state reached, so that what is read now (the tip, the pushes'
  // points, the frames) belongs to the same instant as q. With nothing touching the arm, by the
  // next step's mj_step1 itself (which that step then skips); else by the kinematics alone, so
  // that MuJoCo's contacts stay those of the last step, with their forces (and a hand moves first)
  if (Untouched()) {
    mj_step1(model_, data_.get());
    stepped_to_state_ = true;
  } else {
    mj_kinematics(model_, data_.get());
  }
  return true;
}

}  // namespace sim
