#include "sim/plant/soft_contact.h"

#include <algorithm>

namespace sim {
namespace {

// the pair's w: its two bodies' translational invweight0
double InverseMass(const mjModel* m, int p) {
  return m->body_invweight0[2 * m->geom_bodyid[m->pair_geom1[p]]] +
         m->body_invweight0[2 * m->geom_bodyid[m->pair_geom2[p]]];
}

}  // namespace

void SpringContactParameters(const mjModel* m, int p, double k, double c, mjtNum solref[mjNREF],
                             mjtNum solimp[mjNIMP]) {
  const double d = kContactImpedance, w = InverseMass(m, p);
  solref[0] = -k * (1.0 - d) * w;
  solref[1] = -c * (1.0 - d) * w;
  const mjtNum impedance[mjNIMP] = {d, d, 0.001, 0.5, 2.0};
  for (int i = 0; i < mjNIMP; ++i) solimp[i] = impedance[i];
}

bool IsSpringContact(const mjModel* m, int p, double k, double c) {
  mjtNum solref[mjNREF], solimp[mjNIMP];
  SpringContactParameters(m, p, k, c, solref, solimp);
  for (int i = 0; i < mjNREF; ++i) {
    if (m->pair_solref[mjNREF * p + i] != solref[i]) return false;
  }
  for (int i = 0; i < mjNIMP; ++i) {
    if (m->pair_solimp[mjNIMP * p + i] != solimp[i]) return false;
  }
  return true;
}

std::vector<int> PairsOf(const mjModel* m, int g) {
  std::vector<int> pairs;
  for (int p = 0; p < m->npair; ++p) {
    if (m->pair_geom1[p] == g || m->pair_geom2[p] == g) pairs.push_back(p);
  }
  return pairs;
}

int OtherGeom(const mjModel* m, int p, int g) {
  return m->pair_geom1[p] == g ? m->pair_geom2[p] : m->pair_geom1[p];
}

Eigen::Vector3d ContactForceOn(const mjModel* m, const mjData* d, int c, int g) {
  const mjContact& con = d->contact[c];
  mjtNum local[6];
  mj_contactForce(m, d, c, local);
  Eigen::Vector3d F = Eigen::Vector3d::Zero();
  for (int r = 0; r < std::min(con.dim, 3); ++r) {
    F += local[r] * Eigen::Vector3d(con.frame[3 * r], con.frame[3 * r + 1], con.frame[3 * r + 2]);
  }
  return con.geom2 == g ? F : Eigen::Vector3d(-F);
}

double ContactAddedMass(const mjModel* m, int p) {
  const double d = kContactImpedance;
  return d / ((1.0 - d) * InverseMass(m, p));
}

}  // namespace sim
