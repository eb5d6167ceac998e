// MuJoCo's soft contact made a spring and damper of stated N/m and N s/m (the hands' contacts,
// hands.h, and the pen's on the board, board_contact.h).
//
// MuJoCo 2.2 gives a contact row's force f from (A + R) f = aref - a0, with A = J M^-1 J^T, a0
// the gap's acceleration without the contact, R = w (1 - d) / d its regularizer, w the row's
// approximate inverse mass (efc_diagApprox: the two bodies' invweight0, a constant of the model,
// 0 for the world and a mocap body), d the impedance (solimp; constant with dmin = dmax), and,
// for a solref (-s0, -s1), the reference aref = -(s1 / d) v - (s0 / d) r, r the contact's
// distance (< 0 in penetration), v its rate. The gap's acceleration with the contact is
// a1 = a0 + A f, so
//   f = (aref - a1) / R.
// With s0 = k (1 - d) w and s1 = c (1 - d) w, and delta = -r, this is
//   f = k delta + c delta_dot - m_a a1,        m_a = d / ((1 - d) w):
// the spring and the damper, less an added mass m_a that moves with the gap. With d =
// kContactImpedance (1e-4, MuJoCo's least) m_a is 1e-4 of the bodies' approximate mass (at the
// elbow: 11 g). A contact's friction rows (the pen's) share its damping and are regularized
// impratio times less (MuJoCo's elliptic cone): below the cone |F_t| <= mu f their force is
// viscous, F_t = -c impratio v_t, and on it Coulomb's. (hand_test holds MuJoCo's forces to these
// laws.)
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <vector>

namespace sim {

constexpr double kContactImpedance = 1e-4;  // mjMINIMP: the least added mass

// the solref and solimp that make contact pair p of the model the spring k (N/m) and damper c
// (N s/m)
void SpringContactParameters(const mjModel* m, int p, double k, double c, mjtNum solref[mjNREF],
                             mjtNum solimp[mjNIMP]);

// whether pair p has them
bool IsSpringContact(const mjModel* m, int p, double k, double c);

// the added mass m_a of pair p's contact, kg
double ContactAddedMass(const mjModel* m, int p);

// the contact pairs geom g is one of (MuJoCo orders a pair's two geoms as it likes), and the
// other geom of pair p
std::vector<int> PairsOf(const mjModel* m, int g);
int OtherGeom(const mjModel* m, int p, int g);

// the force (W) that contact c of d exerts on the side of geom g, one of its two geoms: MuJoCo's
// force in the contact frame (normal, then the tangents) acts on geom2, its opposite on geom1
Eigen::Vector3d ContactForceOn(const mjModel* m, const mjData* d, int c, int g);

}  // namespace sim
