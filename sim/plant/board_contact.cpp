#include "sim/plant/board_contact.h"

#include <cmath>
#include <stdexcept>

#include "controller/parameter_error.h"
#include "sim/plant/soft_contact.h"

namespace sim {

using controller::ParameterError;

void BoardContactParams::Validate() const {
  if (!(tip_stiffness_n_m > 0.0 && tip_stiffness_n_m <= 1e6))
    throw ParameterError("tip_stiffness_n_m", "expected a stiffness in (0, 1e6] N/m");
  if (!(tip_damping_n_s_m >= 0.0 && tip_damping_n_s_m <= 1e4))
    throw ParameterError("tip_damping_n_s_m", "expected [0, 1e4] N s/m");
  if (!(tip_radius_m >= 0.0005 && tip_radius_m <= 0.01))
    throw ParameterError("tip_radius_m", "expected a felt tip's radius in [0.0005, 0.01] m");
  if (!(friction >= 0.0 && friction <= 2.0))
    throw ParameterError("friction", "expected a friction coefficient in [0, 2]");
  if (friction > 0.0 && !(tip_damping_n_s_m > 0.0)) {
    throw ParameterError("tip_damping_n_s_m",
                         "expected > 0 with friction: MuJoCo's friction is regularized by it");
  }
  if (!(preload_m >= 0.0 && preload_m <= 0.01))
    throw ParameterError("preload_m", "expected [0, 0.01] m: a press into the tip's spring");
  if (!(slip_speed_m_s > 0.0 && slip_speed_m_s <= 0.1))
    throw ParameterError("slip_speed_m_s", "expected (0, 0.1] m/s");
}

namespace {

// the pen-board pair, -1: none
int PenPair(const mjModel* m) {
  const int tip = mj_name2id(m, mjOBJ_GEOM, kPenTipGeom);
  const std::vector<int> pairs = tip >= 0 ? PairsOf(m, tip) : std::vector<int>();
  return pairs.empty() ? -1 : pairs.front();
}

}  // namespace

void CalibrateBoardContact(mjModel* m, const BoardContactParams& params) {
  const int p = PenPair(m);
  if (p < 0) throw std::runtime_error("the scene has no pen-board contact (SceneParams)");
  SpringContactParameters(m, p, params.tip_stiffness_n_m, params.tip_damping_n_s_m,
                          m->pair_solref + mjNREF * p, m->pair_solimp + mjNIMP * p);
  m->pair_friction[5 * p] = m->pair_friction[5 * p + 1] = params.friction;
  // friction's viscous slope c impratio = mu N0 / v_s (soft_contact.h)
  m->opt.cone = mjCONE_ELLIPTIC;
  const double preload_force = params.tip_stiffness_n_m * params.preload_m;
  const double slope = params.friction * preload_force / params.slip_speed_m_s;
  m->opt.impratio =
      params.tip_damping_n_s_m > 0.0 && slope > 0.0 ? slope / params.tip_damping_n_s_m : 1.0;
}

BoardContact::BoardContact(const mjModel* m, const BoardContactParams& params, int tool)
    : model_(m), params_(params), tool_(tool), jacp_(3, m->nv) {
  if (!params_.contact) return;
  const int p = PenPair(m);
  if (p < 0 || !IsSpringContact(m, p, params.tip_stiffness_n_m, params.tip_damping_n_s_m) ||
      m->pair_friction[5 * p] != params.friction) {
    throw std::runtime_error(
        "the scene's pen-board contact is missing or not calibrated (CalibrateBoardContact)");
  }
  geom_ = mj_name2id(m, mjOBJ_GEOM, kPenTipGeom);
}

void BoardContact::Feel(const mjData* d, Eigen::VectorXd& tau, Eigen::Vector3d& total) {
  force_.setZero();
  if (!params_.contact) return;
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if ((con.geom1 != geom_ && con.geom2 != geom_) || con.efc_address < 0) continue;
    const Eigen::Vector3d F = ContactForceOn(model_, d, c, geom_);  // on the pen
    mj_jac(model_, d, jacp_.data(), nullptr, con.pos, tool_);
    tau.noalias() += jacp_.transpose() * F;
    force_ += F;
  }
  total += force_;
}

}  // namespace sim
