// A human hand that touches the robot (a scenario's `hands:` list): a body moved along a scripted
// path that meets a point on a link through a soft contact standing for the body region it is.
//
// The contact is the body model of ISO/TS 15066 (Annex A): a linear spring of the region's
// effective stiffness (the hand: 75 N/mm), here with an optional damper,
//   f = max(0, k delta + c delta_dot),    delta = (s(t) - p(t)) . u,
// with u the hand's direction of motion (into the link), s(t) the hand's surface on its path and
// p(t) the touched point of the link, which the hand holds (no sliding). The link feels +f u at
// p, the hand -f u. MuJoCo's own soft contacts are not used for it: their stiffness is set per
// unit of the contact's effective mass, which changes with the arm's posture, so they cannot
// stand for a body region of stated N/mm.
//
// The path, along u, from the hand's surface `gap_m` short of the point at `start_s`:
//   press  (push and hold): approach at speed_m_s until the force reaches force_n, stay where it
//          is for hold_s, withdraw at speed_m_s;
//   impact: approach at speed_m_s; from the first touch the hand is a free mass (the region's
//          effective mass, ISO/TS 15066 Table A.3: the hand 0.6 kg) that the contact stops and
//          throws back; once it has left the link it withdraws at speed_m_s. Against a rigid,
//          immovable link the peak force would be v sqrt(k m) (0.25 m/s: 53 N).
// A hand that has not reached its force (or touched) after `approach_limit_s` withdraws (the arm
// yielded away from it); the record says so.
//
// Every physics step the contact force is applied (xfrc_applied, added to the pushes'), its true
// joint-space image Jc^T f u is added to tau_ext, and the contact's figures are accumulated.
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
  std::string body;                                      // the link touched (URDF link name)
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();     // the point touched, body frame
  Eigen::Vector3d direction = Eigen::Vector3d::UnitY();  // the hand's motion, world (normalized)
  // where the hand touches, fixed on the link from its start: 0 (the default) where its line
  // through point_m, coming along its direction, meets the link's collision geometry (the
  // URDF's <collision>; point_m itself if the line misses it); > 0: this far short of point_m
  // along its direction (a link's radius given by hand)
  double link_radius_m = 0.0;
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

class Hands {
 public:
  // Throws controller::ParameterError ("<k>.body") for a body the scene does not have.
  Hands(const mjModel* m, std::vector<HandSpec> specs);

  // one physics step at the state d (after mj_step1): adds the contact forces to
  // d->xfrc_applied, their Jc^T F to tau_ext and F to total, and records the contacts
  void Apply(mjData* d, double timestep, Eigen::VectorXd& tau_ext, Eigen::Vector3d& total);

  // the hands' surfaces (W) and the force on the link (W), for frames
  struct View {
    Eigen::Vector3d surface, force, direction;
  };
  std::vector<View> Views() const;
  std::vector<ContactRecord> Records() const;  // with the press decay times computed
  const std::vector<HandSpec>& specs() const { return specs_; }
  // whether hand k has started (its touched point is fixed on the link), and then the contact's
  // joint-space direction Jc^T u at the state d
  bool Started(size_t k) const { return states_[k].phase != Phase::kWaiting; }
  Eigen::VectorXd JointDirection(const mjData* d, size_t k) const;

 private:
  enum class Phase { kWaiting, kApproach, kFree, kHold, kWithdraw, kDone };
  struct State {
    Phase phase = Phase::kWaiting;
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // the surface at the start, W
    double x = 0.0, t_phase = 0.0;                     // along u from origin; phase start
    double v = 0.0;                                    // impact: the free hand's speed along u
    double delta_prev = 0.0, force = 0.0;
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    Eigen::Vector3d local = Eigen::Vector3d::Zero();  // the touched point, body frame
    std::vector<double> hold_t, hold_f;               // the force during the hold
    ContactRecord record;
  };
  Eigen::Vector3d Point(const mjData* d, size_t k, const Eigen::Vector3d& local) const;
  // the point hand k touches, in the body frame, at the state d when it starts
  Eigen::Vector3d TouchedPoint(const mjData* d, size_t k) const;

  const mjModel* model_;
  std::vector<HandSpec> specs_;
  std::vector<int> bodies_;
  std::vector<State> states_;
  Jacobian jacp_;
};

}  // namespace sim
