// The emulated robot interface (SPEC section 5): what a controller on KUKA's Sunrise/FRI sees.
//
// Each control period the controller reads a Measurement (noisy, quantized q, qd and link-side
// joint torques) and sends a Command (qd_cmd and the position q_cmd it integrates to). Inside,
// at every physics step, a stiff joint servo tracks the command interpolated over the period,
//   q_ref(t) = q_cmd - qd_cmd (t_end - t),
//   tau_motor = sat(Kp (q_ref - q) + Kd (qd_cmd - qd) + c(q, qd) + g(q)),
// with MuJoCo's own bias forces as the robot's internal model, saturated at the URDF efforts
// (Table 1). The drives' friction, viscous plus smoothed Coulomb from the URDF's <dynamics>,
//   tau_f = -d qd - f tanh(qd / 0.01 rad/s),
// acts between motor and link. The joint torque sensor reads the link-side torque
//   tau_joint = tau_motor + tau_f + tau_constraint - B qdd      (B = armature),
// which satisfies M(q) qdd + c + g = tau_joint + tau_ext exactly at each physics step.
//
// Scripted pushes are Cartesian forces on a body (MuJoCo xfrc_applied); their true joint-space
// image tau_ext = Jc^T F is computed at every physics step, since MuJoCo does not keep it.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <random>
#include <string>
#include <vector>

#include "controller/controller.h"
#include "sim/scenario.h"
#include "sim/scene.h"

namespace sim {

// A push as applied: profile(t) * F on a body at a point.
struct Push {
  PushSpec spec;
  int body_id = -1;
  double Profile(double t) const;  // 0 outside [start, start + duration]
};

// Largest excursions over a run, updated every physics step (true state) and every command.
struct LimitMonitor {
  double max_velocity_ratio = 0.0;         // |qd_cmd| / limit, commands
  double max_measured_velocity_ratio = 0.0;  // |qd| / limit, true joint speed
  double max_torque_ratio = 0.0;           // |tau demanded by the servo| / limit
  double min_range_margin_rad = 1e9;       // true q to its nearest range limit
  double min_command_range_margin_rad = 1e9;  // commanded q to its nearest range limit
  int saturated_steps = 0;                 // physics steps with a saturated servo
};

class SimulatedRobot {
 public:
  SimulatedRobot(const mjModel* m, const controller::RobotModel& robot, const Scenario& scenario,
                 std::vector<Push> pushes, uint64_t noise_seed);

  void Reset(const Eigen::VectorXd& q0);

  // the sensors at the current time
  void Measure(controller::Measurement* out);

  // applies the command over one control period; false, with failure() saying why, if the
  // command breaks a limit (velocity, range), the servo would need more than its torque limit, or
  // the simulation becomes unstable: the run stops there, within the period
  bool Advance(const controller::Command& command);

  double time() const { return data_->time; }
  const mjData* data() const { return data_.get(); }
  const mjModel* model() const { return model_; }
  Eigen::Map<const Eigen::VectorXd> q() const { return {data_->qpos, n_}; }
  Eigen::Map<const Eigen::VectorXd> qd() const { return {data_->qvel, n_}; }
  Eigen::Vector3d tip_position() const;
  const Eigen::VectorXd& tau_ext_true() const { return tau_ext_; }   // at the last physics step
  const Eigen::VectorXd& tau_joint() const { return tau_joint_; }    // mean over the last period
  const Eigen::VectorXd& tau_motor() const { return tau_motor_; }
  const Eigen::Vector3d& push_force() const { return push_force_; }  // total applied, W
  // the pushes acting now: world point of application and force
  struct ActivePush {
    Eigen::Vector3d point, force;
  };
  std::vector<ActivePush> ActivePushes() const;
  const LimitMonitor& monitor() const { return monitor_; }
  // why the run had to stop ("unstable: ..." or "limit_violation: ..."), empty while it is fine
  const std::string& failure() const { return failure_; }

 private:
  void ApplyPushes();
  double Gaussian();

  const mjModel* model_;
  DataPtr data_;
  const controller::RobotModel& robot_;
  int n_;
  int substeps_;
  double period_;
  Eigen::VectorXd kp_, kd_, effort_, vlim_, lower_, upper_;
  NoiseSpec noise_;
  std::vector<Push> pushes_;
  int tip_body_ = -1;
  std::mt19937_64 rng_;
  Eigen::VectorXd tau_ext_, tau_joint_, tau_motor_, tau_friction_;
  Eigen::Vector3d push_force_ = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jacp_;  // mj_jac's layout
  LimitMonitor monitor_;
  std::string failure_;
};

}  // namespace sim
