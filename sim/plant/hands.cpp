#include "sim/plant/hands.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "controller/parameter_error.h"
#include "sim/plant/soft_contact.h"

namespace sim {

using controller::ParameterError;

using controller::MessageNumber;

void HandSpec::Validate() const {
  if (body.empty()) throw ParameterError("body", "expected the name of a link");
  if (!point_m.allFinite()) throw ParameterError("point_m", "expected a list of 3 numbers");
  if (!direction.allFinite() || std::abs(direction.norm() - 1.0) > 1e-9)
    throw ParameterError("direction", "expected a direction (3 numbers, not all 0)");
  if (!(radius_m >= 0.005 && radius_m <= 0.2))
    throw ParameterError("radius_m", "expected a hand's radius in [0.005, 0.2] m");
  if (!(start_s >= 0.0 && start_s <= 3600.0))
    throw ParameterError("start_s", "expected a time in [0, 3600] s");
  if (!(gap_m >= 0.0 && gap_m <= 0.5)) throw ParameterError("gap_m", "expected [0, 0.5] m");
  if (!(link_radius_m >= 0.0 && link_radius_m <= 0.5))
    throw ParameterError("link_radius_m", "expected [0, 0.5] m");
  if (!(speed_m_s > 0.0 && speed_m_s <= 2.0))
    throw ParameterError("speed_m_s", "expected a speed in (0, 2] m/s");
  // (a press's force and hold: an impact, thrown at its speed, has neither)
  if (kind == HandKind::kPress && !(force_n > 0.0 && force_n <= 1000.0))
    throw ParameterError("force_n", "expected a force in (0, 1000] N");
  if (kind == HandKind::kPress && !(hold_s >= 0.0 && hold_s <= 600.0))
    throw ParameterError("hold_s", "expected [0, 600] s");
  if (!(approach_limit_s > 0.0 && approach_limit_s <= 600.0))
    throw ParameterError("approach_limit_s", "expected (0, 600] s");
  if (!(stiffness_n_m > 0.0 && stiffness_n_m <= 1e7)) {
    throw ParameterError("stiffness_n_m", "expected a stiffness in (0, 1e7] N/m");
  }
  if (!(damping_n_s_m >= 0.0 && damping_n_s_m <= 1e5))
    throw ParameterError("damping_n_s_m", "expected [0, 1e5] N s/m");
  // a press no deeper than the hand can give: the force must come within 5 cm of its tissue
  if (kind == HandKind::kPress && force_n / stiffness_n_m > 0.05) {
    throw ParameterError("force_n",
                         "a press of " + MessageNumber(force_n) + " N into " +
                             MessageNumber(stiffness_n_m) + " N/m (stiffness_n_m) needs " +
                             MessageNumber(1000.0 * force_n / stiffness_n_m) +
                             " mm of the hand's tissue; at most 50 mm",
                         {"stiffness_n_m"});
  }
  if (!(mass_kg > 0.0 && mass_kg <= 100.0))
    throw ParameterError("mass_kg", "expected a mass in (0, 100] kg");
  // an impact no deeper than the hand can give: its kinetic energy into the spring
  if (kind == HandKind::kImpact && speed_m_s * std::sqrt(mass_kg / stiffness_n_m) > 0.05) {
    throw ParameterError("speed_m_s",
                         "an impact at " + MessageNumber(speed_m_s) + " m/s of " +
                             MessageNumber(mass_kg) + " kg (mass_kg) into " +
                             MessageNumber(stiffness_n_m) +
                             " N/m (stiffness_n_m) would go deeper than 50 mm into "
                             "the hand",
                         {"mass_kg", "stiffness_n_m"});
  }
  if (!(quasi_static_limit_n > 0.0))
    throw ParameterError("quasi_static_limit_n", "expected a limit > 0 N");
  if (!(transient_limit_n > 0.0))
    throw ParameterError("transient_limit_n", "expected a limit > 0 N");
}

namespace {

// hand k of the scene's mocap bodies (scene.h), -1: none
int SceneHand(const mjModel* m, size_t k) {
  const int body = mj_name2id(m, mjOBJ_BODY, HandName(k).c_str());
  return body < 0 ? -1 : m->body_mocapid[body];
}

}  // namespace

void CalibrateHandContacts(mjModel* m, const std::vector<HandSpec>& hands) {
  for (size_t k = 0; k < hands.size(); ++k) {
    const int geom = mj_name2id(m, mjOBJ_GEOM, HandName(k).c_str());
    if (SceneHand(m, k) < 0 || geom < 0) {
      throw std::runtime_error("the scene has no body for hand " + std::to_string(k) +
                               " (SceneParams::hands)");
    }
    for (int p : PairsOf(m, geom)) {
      SpringContactParameters(m, p, hands[k].stiffness_n_m, hands[k].damping_n_s_m,
                              m->pair_solref + mjNREF * p, m->pair_solimp + mjNIMP * p);
    }
  }
}

Hands::Hands(const mjModel* m, std::vector<HandSpec> specs)
    : model_(m),
      specs_(std::move(specs)),
      states_(specs_.size()),
      jacp_(3, m->nv),
      direction_jac_(3, m->nv) {
  for (size_t k = 0; k < specs_.size(); ++k) {
    // (a scene with hands keeps every link a body: scene.h)
    bodies_.push_back(LinkBody(m, specs_[k].body, k).body);
    const int geom = mj_name2id(m, mjOBJ_GEOM, HandName(k).c_str());
    if (SceneHand(m, k) < 0 || geom < 0 || m->geom_type[geom] != mjGEOM_SPHERE ||
        m->geom_size[3 * geom] != specs_[k].radius_m) {
      throw std::runtime_error("the scene's hand " + std::to_string(k) +
                               " is not the scenario's (SceneParams::hands)");
    }
    const std::vector<int> pairs = PairsOf(m, geom);
    for (int p : pairs) {
      if (!IsSpringContact(m, p, specs_[k].stiffness_n_m, specs_[k].damping_n_s_m)) {
        throw std::runtime_error(
            "hand " + std::to_string(k) +
            ": the scene's contacts are not calibrated (CalibrateHandContacts)");
      }
    }
    bool aimed = false;  // a pair with the link the hand aims at
    for (int p : pairs) {
      aimed = aimed || m->geom_bodyid[OtherGeom(m, p, geom)] == bodies_.back();
    }
    if (!aimed) {
      throw ParameterError(std::to_string(k) + ".body",
                           "'" + specs_[k].body +
                               "' has no collision geometry that a joint moves (the URDF's "
                               "<collision>): a hand cannot press it");
    }
    mocap_.push_back(SceneHand(m, k));
    geoms_.push_back(geom);
    ContactRecord& r = states_[k].record;
    r.kind = specs_[k].kind == HandKind::kPress ? "press" : "impact";
    r.body = specs_[k].body;
    r.region = specs_[k].region;
    r.start_s = specs_[k].start_s;
    r.quasi_static_limit_n = specs_[k].quasi_static_limit_n;
    r.transient_limit_n = specs_[k].transient_limit_n;
    // the hold's force, sampled every physics step, kept without a reallocation on the way
    if (specs_[k].kind == HandKind::kPress) {
      const size_t samples = static_cast<size_t>(std::ceil(specs_[k].hold_s / m->opt.timestep)) + 2;
      states_[k].hold_t.reserve(samples);
      states_[k].hold_f.reserve(samples);
    }
  }
}

Eigen::Vector3d Hands::TouchedPoint(const mjData* d, size_t k) const {
  const HandSpec& h = specs_[k];
  const int b = bodies_[k];
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->xmat + 9 * b);
  const Eigen::Vector3d u = h.direction;
  if (h.link_radius_m > 0.0) return h.point_m - h.link_radius_m * (R.transpose() * u);
  // where the hand's line through point_m, coming along u, first meets the link's collision
  // geometry (from a metre away: beyond any link)
  const Eigen::Vector3d target = Eigen::Vector3d(d->xpos + 3 * b) + R * h.point_m;
  const Eigen::Vector3d from = target - 1.0 * u;
  double nearest = -1.0;
  for (int g = model_->body_geomadr[b];
       g >= 0 && g < model_->body_geomadr[b] + model_->body_geomnum[b]; ++g) {
    if (model_->geom_group[g] != kCollisionGroup) continue;
    const double distance =
        mju_rayGeom(d->geom_xpos + 3 * g, d->geom_xmat + 9 * g, model_->geom_size + 3 * g,
                    from.data(), u.data(), model_->geom_type[g]);
    if (distance >= 0.0 && (nearest < 0.0 || distance < nearest)) nearest = distance;
  }
  if (nearest < 0.0) return h.point_m;  // the line misses the link: the point itself
  return R.transpose() * (from + nearest * u - Eigen::Vector3d(d->xpos + 3 * b));
}

Eigen::Vector3d Hands::Point(const mjData* d, size_t k, const Eigen::Vector3d& local) const {
  const int b = bodies_[k];
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->xmat + 9 * b);
  return Eigen::Vector3d(d->xpos + 3 * b) + R * local;
}

void Hands::Move(mjData* d, double dt) {
  for (size_t k = 0; k < specs_.size(); ++k) {
    const HandSpec& h = specs_[k];
    State& s = states_[k];
    const Eigen::Vector3d& u = h.direction;
    switch (s.phase) {
      case Phase::kWaiting:
        if (d->time < h.start_s) break;
        s.local = TouchedPoint(d, k);
        s.origin = Point(d, k, s.local) - h.gap_m * u;
        s.x = 0.0;
        s.t_phase = d->time;
        s.phase = Phase::kApproach;
        break;
      case Phase::kApproach:
        s.x += h.speed_m_s * dt;
        break;
      case Phase::kFree:  // semi-implicit Euler of the free hand, with last step's force
        s.v -= s.on_link.dot(u) / h.mass_kg * dt;
        s.x += s.v * dt;
        break;
      case Phase::kWithdraw:
        s.x -= h.speed_m_s * dt;
        if (s.x <= 0.0) s.phase = Phase::kDone;
        break;
      case Phase::kHold:
      case Phase::kDone:
        break;
    }
    // the sphere behind the hand's surface; parked below the floor before and after
    const bool out = s.phase == Phase::kWaiting || s.phase == Phase::kDone;
    const Eigen::Vector3d centre = out ? Eigen::Vector3d(0.0, 0.0, kHandParkingZ)
                                       : Eigen::Vector3d(s.origin + (s.x - h.radius_m) * u);
    for (int i = 0; i < 3; ++i) d->mocap_pos[3 * mocap_[k] + i] = centre(i);
  }
}

bool Hands::Parked() const {
  return std::all_of(states_.begin(), states_.end(), [](const State& s) {
    return s.phase == Phase::kWaiting || s.phase == Phase::kDone;
  });
}

void Hands::Feel(const mjData* d, double dt, Eigen::VectorXd& tau_hands, Eigen::Vector3d& total) {
  const double t = d->time - dt;  // the contacts are those of the step's state
  for (size_t k = 0; k < specs_.size(); ++k) {
    const HandSpec& h = specs_[k];
    State& s = states_[k];
    ContactRecord& r = s.record;
    const Eigen::Vector3d& u = h.direction;
    s.force = 0.0;
    s.depth = 0.0;
    s.on_link.setZero();
    if (s.phase == Phase::kWaiting || s.phase == Phase::kDone) continue;

    // MuJoCo's contacts of the hand's sphere: their normal forces f, and their forces on the links
    double delta = 0.0;
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& con = d->contact[c];
      const int hand = geoms_[k];
      if ((con.geom1 != hand && con.geom2 != hand) || con.efc_address < 0) continue;
      const double f = d->efc_force[con.efc_address];
      delta = std::max(delta, -con.dist);
      if (f == 0.0) continue;
      const Eigen::Vector3d F = -ContactForceOn(model_, d, c, hand);
      mj_jac(model_, d, jacp_.data(), nullptr, con.pos,
             model_->geom_bodyid[con.geom1 == hand ? con.geom2 : con.geom1]);
      tau_hands.noalias() += jacp_.transpose() * F;
      s.force += f;
      s.on_link += F;
    }
    total += s.on_link;
    s.depth = delta;
    const double f = s.force;
    const double along = s.on_link.dot(u);  // the force along the hand's path
    r.max_penetration_m = std::max(r.max_penetration_m, delta);
    if (f > r.peak_force_n) {
      r.peak_force_n = f;
      r.peak_time_s = t;
      r.impulse_after_peak_n_s = 0.0;
    }
    r.impulse_after_peak_n_s += f * dt;

    // the path's next phase
    switch (s.phase) {
      case Phase::kApproach: {
        const bool there = h.kind == HandKind::kPress ? f >= h.force_n : f > 0.0;
        if (there) r.reached = true;
        if (there && h.kind == HandKind::kPress) {
          s.phase = Phase::kHold;
          r.hold_start_force_n = f;
        } else if (there) {
          s.phase = Phase::kFree;
          s.v = h.speed_m_s;
        } else if (t - s.t_phase > h.approach_limit_s) {
          s.phase = Phase::kWithdraw;
        }
        if (s.phase != Phase::kApproach) s.t_phase = t;
        break;
      }
      case Phase::kFree:
        if (s.v < 0.0) r.energy_returned_j += along * -s.v * dt;  // thrown back
        if (f == 0.0 && s.v < 0.0) {
          s.phase = Phase::kWithdraw;
          s.t_phase = t;
        }
        break;
      case Phase::kHold:
        s.hold_t.push_back(t - s.t_phase);
        s.hold_f.push_back(f);
        if (t - s.t_phase >= h.hold_s) {
          r.hold_end_force_n = f;
          s.phase = Phase::kWithdraw;
          s.t_phase = t;
        }
        break;
      case Phase::kWithdraw:
        r.energy_returned_j += along * h.speed_m_s * dt;
        break;
      default:
        break;
    }
  }
}

void Hands::JointDirection(const mjData* d, size_t k, Eigen::VectorXd& out) const {
  const Eigen::Vector3d p = Point(d, k, states_[k].local);
  mj_jac(model_, d, direction_jac_.data(), nullptr, p.data(), bodies_[k]);
  out.noalias() = direction_jac_.transpose() * specs_[k].direction;
}

std::vector<Hands::View> Hands::Views() const {
  std::vector<View> views;
  for (size_t k = 0; k < specs_.size(); ++k) {
    const State& s = states_[k];
    if (s.phase == Phase::kWaiting || s.phase == Phase::kDone) continue;
    const Eigen::Vector3d& u = specs_[k].direction;
    views.push_back({s.origin + s.x * u, s.on_link, u});
  }
  return views;
}

std::vector<ContactRecord> Hands::Records() const {
  std::vector<ContactRecord> out;
  for (size_t k = 0; k < states_.size(); ++k) {
    const State& s = states_[k];
    ContactRecord r = s.record;
    // the hold's decay: the time to come 1/e of the way from the start force to the end force
    if (!s.hold_f.empty()) {
      const double f0 = s.hold_f.front(), f_end = s.hold_f.back();
      const double press = specs_[k].force_n;
      bool low = false;
      for (double f : s.hold_f) {
        if (f < 0.1 * press) low = true;
        if (low && f > 0.5 * press) {
          ++r.returns;
          low = false;
        }
      }
      if (r.hold_end_force_n == 0.0) r.hold_end_force_n = f_end;
      if (f0 - f_end > 0.05 * f0) {
        const double target = f_end + (f0 - f_end) / std::exp(1.0);
        for (size_t i = 0; i < s.hold_f.size(); ++i) {
          if (s.hold_f[i] <= target) {
            r.decay_time_s = s.hold_t[i];
            break;
          }
        }
      }
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace sim
