// The emulated robot interface (SPEC section 5): what a controller on KUKA's Sunrise/FRI sees.
//
// Each control period the controller reads a Measurement (noisy, quantized q, qd and link-side
// joint torques) and sends a Command (qd_cmd and the position q_cmd it integrates to). The
// command acts `interface.command_delay_periods` whole periods after it is sent (FRI's latency).
// Inside, at every physics step, a stiff joint servo tracks it, interpolated over the period,
//   q_ref(t) = q_cmd - qd_cmd (t_end - t),
//   tau_motor = Kp (q_ref - x) + Kd (qd_cmd - xd) + ff,
// never clamped: a demand above the URDF efforts (Table 1) stops the run (limit_violation). Its
// feedforward ff is the bias forces c + g of the
// state: MuJoCo's own, exact (`feedforward: exact`), or those of the robot's own model at its
// measured state (`own_model`: the controller's URDF, not the plant's; see ModelMismatch).
//
// Rigid joints (the default): x = q, and the drives' friction, viscous plus smoothed Coulomb from
// the URDF's <dynamics>,
//   tau_f = -d qd - f tanh(qd / 0.01 rad/s),
// acts between motor and link. The joint torque sensor reads the link-side torque
//   tau_joint = tau_motor + tau_f + tau_constraint - B qdd      (B = armature),
// which satisfies M(q) qdd + c + g = tau_joint + tau_ext exactly at each physics step.
//
// Elastic joints (`joint_stiffness_nm_rad`): each joint is a motor and a link joined by a
// torsional spring (the harmonic drive and the torque sensor), the reduced model of Spong (1987):
//   B thetadd = tau_motor - tau_s + tau_f(thetad),    tau_s = K (theta - q) + D (thetad - qd),
//   M(q) qdd + c + g = tau_s + tau_ext,
// with B the rotor's reflected inertia (the URDF's <transmission>) on the motor side, friction
// on the motor side, x = theta: the servo and the encoders are on the motor, the torque sensor
// reads tau_s. The motor is integrated implicitly in each physics step (its servo is stiff), the
// link by MuJoCo with tau_s applied.
//
// Scripted pushes (pushes.h), hands (hands.h) and the board (board_contact.h; both through
// MuJoCo's contacts) act on the links; their true joint torques are kept beside the sensors'
// readings, which do not include them.
//
// It is built from its own description: the plant's URDF (plant_model.h) and its settings
// (servo gains, interface, sensor noise, control period), never from the controller's model.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "controller/robot_interface.h"
#include "sim/plant/board_contact.h"
#include "sim/plant/hands.h"
#include "sim/plant/plant_model.h"
#include "sim/plant/pushes.h"
#include "sim/plant/scene.h"

namespace sim {

// The joint servo's gains (a scenario's `robot.servo`): one value per joint.
struct ServoParams {
  Eigen::VectorXd kp;  // N m/rad
  Eigen::VectorXd kd;  // N m s/rad
  static ServoParams Uniform(int n, double kp = 20000.0, double kd = 400.0);
  void Validate(int n) const;  // throws controller::ParameterError naming the key
};

// The sensors (a scenario's `simulation.noise`): seeded Gaussian noise and quantization.
struct NoiseParams {
  double q_std_rad = 2e-6;        // joint position noise (std), rad
  double q_quantum_rad = 1e-6;    // encoder resolution, rad (0: none)
  double qd_std_rad_s = 1e-4;     // joint velocity noise, rad/s
  double tau_std_nm = 0.05;       // joint torque sensor noise, N m
  double tau_quantum_nm = 0.01;   // torque sensor resolution, N m (0: none)
  Eigen::VectorXd tau_offset_nm;  // torque sensor offsets, N m, per joint (empty: none)
  void Validate() const;
};

// What the robot's servo uses for the bias forces c(q, qd) + g(q) it feeds forward.
enum class Feedforward { kExact, kOwnModel };

// The robot's interface and drives beyond the ideal (a scenario's `interface:` section); the
// defaults are the ideal robot: no latency, exact feedforward, rigid joints.
struct InterfaceParams {
  int command_delay_periods = 0;  // whole control periods between a command and its action
  Feedforward feedforward = Feedforward::kExact;
  Eigen::VectorXd joint_stiffness;  // N m/rad, per joint (empty: rigid joints)
  Eigen::VectorXd joint_damping;    // N m s/rad, of the joints' springs (empty: none)
  bool elastic() const { return joint_stiffness.size() > 0; }
  void Validate(int n) const;  // throws controller::ParameterError naming the key
};

struct PlantSettings {
  double control_period_s = 0.002;
  ServoParams servo;
  NoiseParams noise;
  InterfaceParams interface;
  BoardContactParams board;
  double board_top_z = 0.0;  // the board's surface, W (the scene's)
};

// Largest excursions over a run, updated every physics step (true state) and every command.
struct LimitMonitor {
  double max_velocity_ratio = 0.0;            // |qd_cmd| / limit, commands
  double max_measured_velocity_ratio = 0.0;   // |qd| / limit, true joint speed
  double max_torque_ratio = 0.0;              // |tau demanded by the servo| / limit
  double min_range_margin_rad = 1e9;          // true q to its nearest range limit
  double min_command_range_margin_rad = 1e9;  // commanded q to its nearest range limit
  int saturated_steps = 0;                    // physics steps with a saturated servo
};

class SimulatedRobot {
 public:
  // Throws controller::ParameterError for a push on a body the scene does not have.
  // `own_model`: the robot's own model for its servo's feedforward (needed for kOwnModel), with
  // the plant's joints in the same order; a scene compiled with rotor_on_link false for elastic
  // joints.
  SimulatedRobot(const mjModel* m, const PlantModel& plant, const PlantSettings& settings,
                 std::vector<PushSpec> pushes, uint64_t noise_seed,
                 const mjModel* own_model = nullptr, std::vector<HandSpec> hands = {});

  void Reset(const Eigen::VectorXd& q0);

  // A copy of this plant from its state now that goes on without the pushes and hands: the
  // push-free run of the same seed, forked before the first of them acts (what any push or hand
  // had done by now stays done).
  SimulatedRobot PushFree() const;

  // the sensors at the current time
  void Measure(controller::Measurement* out);

  // applies the command over one control period; false, with failure() saying why, if the
  // command breaks a limit (velocity, range), the servo would need more than its torque limit, or
  // the simulation becomes unstable: the run stops there, within the period
  bool Advance(const controller::Command& command);

  double time() const { return data_->time; }
  // MuJoCo's data after Advance: the bodies' positions those of the state reached; its contacts
  // and their forces those of the last physics step (while nothing touches the arm, the
  // constraints and the velocity terms already those of the next: its mj_step1 ran)
  const mjData* data() const { return data_.get(); }
  const mjModel* model() const { return model_; }
  Eigen::Map<const Eigen::VectorXd> q() const { return {data_->qpos, n_}; }
  Eigen::Map<const Eigen::VectorXd> qd() const { return {data_->qvel, n_}; }
  // the motors' positions (elastic joints; q for rigid ones), rad
  Eigen::VectorXd motor_q() const { return interface_.elastic() ? theta_ : Eigen::VectorXd(q()); }
  Eigen::Vector3d tip_position() const;  // of the current q (not the state before the last step)
  const Eigen::VectorXd& tau_ext_true() const { return tau_ext_; }  // at the last physics step
  const Eigen::VectorXd& tau_joint() const { return tau_joint_; }   // mean over the last period
  const Eigen::VectorXd& tau_motor() const { return tau_motor_; }
  const Eigen::Vector3d& push_force() const { return push_force_; }  // total applied, W
  // the pushes acting now: world point of application and force
  std::vector<AppliedForce> ActivePushes() const { return pushes_.Active(data_.get()); }
  const std::vector<PushSpec>& pushes() const { return pushes_.specs(); }
  const Hands& hands() const { return hands_; }
  const BoardContact& board() const { return board_; }
  const LimitMonitor& monitor() const { return monitor_; }
  // why the run had to stop ("unstable: ..." or "limit_violation: ..."), empty while it is fine
  const std::string& failure() const { return failure_; }

 private:
  double Gaussian();
  // the feedforward ff_ at the state x, xd (the servo's side of the joint)
  void ComputeFeedforward(const double* x, const double* xd);

  const mjModel* model_;
  OwnedData data_;
  int n_;
  int substeps_;
  double period_;
  Eigen::VectorXd kp_, kd_, effort_, vlim_, lower_, upper_, damping_, friction_;
  NoiseParams noise_;
  InterfaceParams interface_;
  const mjModel* own_model_;
  OwnedData own_data_;
  Eigen::VectorXd rotor_, stiffness_, spring_damping_, offset_;
  Eigen::VectorXd theta_, thetad_, ff_;  // motor state (elastic) and feedforward
  // the last command_delay_periods + 1 commands sent, a ring (written in place: no allocation
  // per period); slot next_sent_ holds the oldest, which the next command sent replaces
  std::vector<controller::Command> sent_;
  size_t next_sent_ = 0;
  Pushes pushes_;
  Hands hands_;
  BoardContact board_;
  LinkFrame tip_;
  std::mt19937_64 rng_;
  Eigen::VectorXd tau_ext_, tau_joint_, tau_motor_, tau_friction_, tau_contacts_;
  Eigen::Vector3d push_force_ = Eigen::Vector3d::Zero();
  LimitMonitor monitor_;
  std::string failure_;
  // no hand out and no pen on the board: MuJoCo's contacts are nobody's
  bool Untouched() const { return hands_.Parked() && !board_.enabled(); }
  // whether mj_step1 has run at the state as it is now (Advance: the period's last step)
  bool stepped_to_state_ = false;
};

}  // namespace sim
