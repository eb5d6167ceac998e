// A human hand that touches the robot (a scenario's `hands:` list): a body of the scene moved
// along a scripted path, which meets the links through MuJoCo's own contact, made to stand for
// the body region it is.
//
// The hand is a mocap body with a sphere (`radius_m`), paired with the collision geometry (the
// URDF's <collision>; scene.h) of the link it aims at and of every moving link not adjacent to
// it (adjacent links overlap at their joint: a hand at the elbow would meet links 3 and 4 at once,
// two springs for one hand), frictionless (condim 1): the scene's only contacts.
// Its contact is the body model of ISO/TS 15066 (Annex A), a linear spring of the region's
// effective stiffness K (the hand: 75 N/mm) with an optional damper B: MuJoCo's soft contact
// calibrated so (soft_contact.h: f = K delta + B delta_dot - m_a a1, the added mass m_a 1e-4 of
// the link's). The base, which no joint moves, has no pair: its w is 0, and so would be its
// spring.
//
// The path, along u (`direction`, into the link), from the hand's surface `gap_m` short of the
// point where its line meets the link (or `link_radius_m` short of `point_m`), at `start_s`:
//   press  (push and hold): approach at speed_m_s until the force reaches force_n, stay where it
//          is for hold_s, withdraw at speed_m_s;
//   impact: approach at speed_m_s; from the first touch the hand is a free mass (the region's
//          effective mass, ISO/TS 15066 Table A.3: the hand 0.6 kg) that the contact stops and
//          throws back; once it has left the link it withdraws at speed_m_s. Against a rigid,
//          immovable link the peak force would be v sqrt(K m) (0.25 m/s: 53 N).
// A hand that has not reached its force (or touched) after `approach_limit_s` withdraws (the arm
// yielded away from it); the record says so. The hand's motion over a physics step is set
// before it (Move) from the force of the step before; the force is read after it (Feel).
//
// The contact's true joint torques, J^T F of each of MuJoCo's contacts, are kept beside the
// torque sensors, which do not see them (simulated_robot.h).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "sim/plant/pushes.h"
#include "sim/plant/scene.h"

namespace sim {

enum class HandKind { kPress, kImpact };

struct HandSpec {
  HandKind kind = HandKind::kPress;
  std::string body;                                      // the link aimed at (URDF link name)
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();     // the point touched, body frame
  Eigen::Vector3d direction = Eigen::Vector3d::UnitY();  // the hand's motion, world (normalized)
  // where the hand touches, fixed on the link from its start: 0 (the default) where its line
  // through point_m, coming along its direction, meets the link's collision geometry (the
  // URDF's <collision>; point_m itself if the line misses it); > 0: this far short of point_m
  // along its direction (a link's radius given by hand)
  double link_radius_m = 0.0;
  double radius_m = 0.04;  // the hand's sphere (a palm's size)
  double start_s = 2.0;
  double gap_m = 0.02;      // the hand's surface short of the point when it starts
  double speed_m_s = 0.05;  // approach and withdrawal
  double force_n = 30.0;    // press: the force at which it stops and holds
  double mass_kg = 0.6;     // impact: the hand's effective mass, free from the first touch
  double hold_s = 3.0;      // press
  double approach_limit_s = 5.0;
  // the body region (ISO/TS 15066 Table A.2, the hand): effective spring constant, and the
  // maximum permissible quasi-static force (transient contact: twice that, Annex A.3.4)
  std::string region = "hand";
  double stiffness_n_m = 75000.0;
  double damping_n_s_m = 0.0;
  double quasi_static_limit_n = 140.0;
  double transient_limit_n = 280.0;

  void Validate() const;  // throws controller::ParameterError naming the key
};

// The compliance law's prediction of a press's hold (sim/experiment/hold_prediction.h).
struct PredictedHold {
  double kappa_m2 = 0.0;  // j^T P j: the touched point's motion per unit of the law's state
  double decay_time_s = -1.0, hold_end_force_n = 0.0;
  int returns = 0;
};

// What one contact did (summary.json `contacts`).
struct ContactRecord {
  std::string kind, body, region;
  double start_s = 0.0;
  bool reached = false;  // the force (press) was reached, the link touched (impact)
  double peak_force_n = 0.0, peak_time_s = 0.0;
  double max_penetration_m = 0.0;
  double hold_start_force_n = 0.0;  // press: when the hand stopped
  double hold_end_force_n = 0.0;    // press: the force a person feels at the end of the hold
  double decay_time_s = -1.0;       // press: to 1/e of the way to the end force (-1: none)
  // press: how often the arm came back at the held hand, the force rising past half the press
  // force after it had fallen below a tenth of it (a ringing law knocking the hand again)
  int returns = 0;
  double impulse_after_peak_n_s = 0.0;
  double energy_returned_j = 0.0;  // the robot's work on the hand while it withdraws
  double quasi_static_limit_n = 0.0, transient_limit_n = 0.0;
  std::optional<PredictedHold> predicted;  // a press under a compliance law
};

// Sets the solref and solimp of the scene's hand contact pairs (scene.h, SceneParams::hands)
// so that each is hand k's spring and damper (soft_contact.h). Throws std::runtime_error when
// the scene's hands are not these.
void CalibrateHandContacts(mjModel* m, const std::vector<HandSpec>& hands);

class Hands {
 public:
  // Throws controller::ParameterError ("<k>.body") for a body the scene does not have, and
  // std::runtime_error for a scene whose hands are not these or not calibrated.
  Hands(const mjModel* m, std::vector<HandSpec> specs);

  // before a physics step (mj_step1) at the state d: where the hands are during it
  void Move(mjData* d, double timestep);
  // whether every hand is parked below the floor (not started, or done)
  bool Parked() const;
  // after it (mj_step2, the contacts and their forces still those of the step's state): adds the
  // hands' forces on the links (W) to total, their joint torques J^T F to tau_hands (the
  // plant's true external torque), and records the contacts
  void Feel(const mjData* d, double timestep, Eigen::VectorXd& tau_hands, Eigen::Vector3d& total);

  // the hands' surfaces (W) and their force on the links (W), for frames
  struct View {
    Eigen::Vector3d surface, force, direction;
  };
  std::vector<View> Views() const;
  std::vector<ContactRecord> Records() const;  // with the press decay times computed
  // hand k's contact at the last physics step: MuJoCo's normal force (N), deepest penetration (m)
  double Force(size_t k) const { return states_[k].force; }
  double Depth(size_t k) const { return states_[k].depth; }
  const std::vector<HandSpec>& specs() const { return specs_; }
  // whether hand k has started (its touched point is fixed on the link), and then the contact's
  // joint-space direction Jc^T u at the state d, into `out` (nv; no allocation once it is sized)
  bool Started(size_t k) const { return states_[k].phase != Phase::kWaiting; }
  void JointDirection(const mjData* d, size_t k, Eigen::VectorXd& out) const;

 private:
  enum class Phase { kWaiting, kApproach, kFree, kHold, kWithdraw, kDone };
  struct State {
    Phase phase = Phase::kWaiting;
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();   // the surface at the start, W
    double x = 0.0, t_phase = 0.0;                      // along u from origin; phase start
    double v = 0.0;                                     // impact: the free hand's speed along u
    double force = 0.0;                                 // the contacts' normal forces, last step
    double depth = 0.0;                                 // their deepest penetration, last step
    Eigen::Vector3d on_link = Eigen::Vector3d::Zero();  // their sum on the links, W
    Eigen::Vector3d local = Eigen::Vector3d::Zero();    // the touched point, body frame
    std::vector<double> hold_t, hold_f;                 // the force during the hold
    ContactRecord record;
  };
  Eigen::Vector3d Point(const mjData* d, size_t k, const Eigen::Vector3d& local) const;
  // the point hand k touches, in the body frame, at the state d when it starts
  Eigen::Vector3d TouchedPoint(const mjData* d, size_t k) const;

  const mjModel* model_;
  std::vector<HandSpec> specs_;
  std::vector<int> bodies_;
  std::vector<int> mocap_, geoms_;  // the hands' mocap indices and spheres in the scene
  std::vector<State> states_;
  Jacobian jacp_;
  mutable Jacobian direction_jac_;  // JointDirection's scratch
};

}  // namespace sim
