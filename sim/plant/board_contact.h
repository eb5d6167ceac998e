// The pen on the board (a scenario's `board:` section), through MuJoCo's own contact: a sphere at
// the pen tip (`tip_radius_m`, its lowest point the tip; scene.h) paired with the whiteboard,
// with friction (condim 3, MuJoCo's elliptic cone). Calibrated (soft_contact.h), its normal force
// is the marker's felt tip and holder, a spring of stated stiffness k and damping c,
//   N = k delta + c delta_dot - m_a a1        (delta > 0: the tip below the surface),
// and its friction MuJoCo's soft Coulomb friction: within the cone |F_t| <= mu N, below it
//   F_t = -c impratio v_t - impratio m_a a1_t,
// viscous, impratio set so that the slope c impratio is mu N0 / v_s, N0 = k preload the force the
// main task presses with and v_s = slip_speed_m_s (with the defaults impratio = 675, and the
// friction's added mass impratio m_a = 0.66 kg); sliding faster than v_s, the
// friction is mu N against the motion. The board's surface is raised `preload_m` above the
// tip's start, so that the main task presses the tip that far into its spring along the whole
// path. While it slides, MuJoCo's elliptic cone couples the normal force to the friction, the
// less the larger impratio: within 0.7 % of the spring's with the defaults (a felt damping of
// 10 N s/m, impratio 67.5, would cut the added mass tenfold and give 6.5 %). The contact's true
// joint torque J^T F is kept beside the torque sensors, which leave it out: the observer sees
// the writing through the arm's dynamics. Off (the default), the pen floats: no contact, and ink
// is drawn within 1 mm.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <string>

#include "sim/plant/pushes.h"

namespace sim {

struct BoardContactParams {
  bool contact = false;
  double tip_stiffness_n_m = 1500.0;  // the felt and its holder
  // the felt's damping; MuJoCo's friction is regularized by it (friction > 0 needs it > 0)
  double tip_damping_n_s_m = 1.0;
  double tip_radius_m = 0.0025;  // the felt tip's rounding
  double friction = 0.3;         // marker on a whiteboard (no published figure found; swept)
  double preload_m = 0.0015;     // the surface above the tip's start
  double slip_speed_m_s = 1e-3;  // below this the friction is viscous (the regularization)
  void Validate() const;         // throws controller::ParameterError naming the key
};

// Sets the scene's pen-board pair (scene.h, SceneParams::pen_tip_radius_m) to the tip's spring
// and damper and the board's friction, and MuJoCo's cone and impratio to the friction's
// regularization. Throws std::runtime_error for a scene without it.
void CalibrateBoardContact(mjModel* m, const BoardContactParams& params);

class BoardContact {
 public:
  // `tool`: the body whose origin is the pen tip. With contact, throws std::runtime_error for a
  // scene whose pen-board pair is not calibrated.
  BoardContact(const mjModel* m, const BoardContactParams& params, int tool);

  // after a physics step (mj_step2, the contacts and their forces still those of the step's
  // state): adds the board's force on the pen (W) to total and its joint torque J^T F to tau
  void Feel(const mjData* d, Eigen::VectorXd& tau, Eigen::Vector3d& total);

  bool enabled() const { return params_.contact; }
  const Eigen::Vector3d& force() const { return force_; }  // on the pen, W, last step

 private:
  const mjModel* model_;
  BoardContactParams params_;
  int tool_;
  int geom_ = -1;  // the tip's sphere
  Eigen::Vector3d force_ = Eigen::Vector3d::Zero();
  Jacobian jacp_;
};

// the names of the pen tip's contact sphere and of the board in the scene
inline const char* kPenTipGeom = "pen_tip_contact";
inline const char* kBoardGeom = "whiteboard";

}  // namespace sim
