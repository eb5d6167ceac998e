#include "sim/plant/hands.h"

#include <algorithm>
#include <cmath>

#include "controller/parameter_error.h"

namespace sim {

using controller::ParameterError;

void HandSpec::Validate() const {
  if (body.empty()) throw ParameterError("body", "expected the name of a link");
  if (!point_m.allFinite()) throw ParameterError("point_m", "expected a list of 3 numbers");
  if (!direction.allFinite() || std::abs(direction.norm() - 1.0) > 1e-9)
    throw ParameterError("direction", "expected a direction (3 numbers, not all 0)");
  if (!(start_s >= 0.0 && start_s <= 3600.0))
    throw ParameterError("start_s", "expected a time in [0, 3600] s");
  if (!(gap_m >= 0.0 && gap_m <= 0.5)) throw ParameterError("gap_m", "expected [0, 0.5] m");
  if (!(link_radius_m >= 0.0 && link_radius_m <= 0.5))
    throw ParameterError("link_radius_m", "expected [0, 0.5] m");
  if (!(speed_m_s > 0.0 && speed_m_s <= 2.0))
    throw ParameterError("speed_m_s", "expected a speed in (0, 2] m/s");
  if (!(force_n > 0.0 && force_n <= 1000.0))
    throw ParameterError("force_n", "expected a force in (0, 1000] N");
  if (!(hold_s >= 0.0 && hold_s <= 600.0)) throw ParameterError("hold_s", "expected [0, 600] s");
  if (!(approach_limit_s > 0.0 && approach_limit_s <= 600.0))
    throw ParameterError("approach_limit_s", "expected (0, 600] s");
  if (!(stiffness_n_m > 0.0 && stiffness_n_m <= 1e7)) {
    throw ParameterError("stiffness_n_m", "expected a stiffness in (0, 1e7] N/m");
  }
  if (!(damping_n_s_m >= 0.0 && damping_n_s_m <= 1e5))
    throw ParameterError("damping_n_s_m", "expected [0, 1e5] N s/m");
  // a press no deeper than the hand can give: the force must come within 5 cm of its tissue
  if (kind == HandKind::kPress && force_n / stiffness_n_m > 0.05) {
    throw ParameterError("force_n", "a press of " + std::to_string(force_n) + " N needs " +
                                        std::to_string(1000.0 * force_n / stiffness_n_m) +
                                        " mm of the hand's tissue; at most 50 mm");
  }
  if (!(mass_kg > 0.0 && mass_kg <= 100.0))
    throw ParameterError("mass_kg", "expected a mass in (0, 100] kg");
  // an impact no deeper than the hand can give: its kinetic energy into the spring
  if (kind == HandKind::kImpact && speed_m_s * std::sqrt(mass_kg / stiffness_n_m) > 0.05) {
    throw ParameterError("speed_m_s", "an impact at " + std::to_string(speed_m_s) +
                                          " m/s would go deeper than 50 mm into the hand");
  }
  if (!(quasi_static_limit_n > 0.0) || !(transient_limit_n > 0.0))
    throw ParameterError("quasi_static_limit_n", "expected limits > 0 N");
}

Hands::Hands(const mjModel* m, std::vector<HandSpec> specs)
    : model_(m), specs_(std::move(specs)), states_(specs_.size()), jacp_(3, m->nv) {
  for (size_t k = 0; k < specs_.size(); ++k) {
    bodies_.push_back(LinkBody(m, specs_[k].body, k));
    ContactRecord& r = states_[k].record;
    r.kind = specs_[k].kind == HandKind::kPress ? "press" : "impact";
    r.body = specs_[k].body;
    r.region = specs_[k].region;
    r.start_s = specs_[k].start_s;
    r.quasi_static_limit_n = specs_[k].quasi_static_limit_n;
    r.transient_limit_n = specs_[k].transient_limit_n;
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

void Hands::Apply(mjData* d, double dt, Eigen::VectorXd& tau_ext, Eigen::Vector3d& total) {
  const double t = d->time;
  for (size_t k = 0; k < specs_.size(); ++k) {
    const HandSpec& h = specs_[k];
    State& s = states_[k];
    ContactRecord& r = s.record;
    const Eigen::Vector3d& u = h.direction;
    if (s.phase == Phase::kWaiting) {
      if (t < h.start_s) continue;
      s.local = TouchedPoint(d, k);
    }
    const Eigen::Vector3d p = Point(d, k, s.local);
    s.point = p;
    switch (s.phase) {
      case Phase::kWaiting:
        s.origin = p - h.gap_m * u;
        s.x = 0.0;
        s.t_phase = t;
        s.phase = Phase::kApproach;
        break;
      case Phase::kApproach:
        s.x += h.speed_m_s * dt;
        break;
      case Phase::kFree:  // semi-implicit Euler of the free hand, with last step's force
        s.v -= s.force / h.mass_kg * dt;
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
    if (s.phase == Phase::kDone) {
      s.force = 0.0;
      continue;
    }

    // the contact
    const double delta = (s.origin + s.x * u - p).dot(u);
    const double rate = (delta - s.delta_prev) / dt;
    s.delta_prev = delta;
    s.force = delta > 0.0 ? std::max(0.0, h.stiffness_n_m * delta + h.damping_n_s_m * rate) : 0.0;
    const double f = s.force;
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
        const bool there = h.kind == HandKind::kPress ? f >= h.force_n : delta > 0.0;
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
        if (s.v < 0.0) r.energy_returned_j += f * -s.v * dt;  // thrown back
        if (delta <= 0.0 && s.v < 0.0) {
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
        r.energy_returned_j += f * h.speed_m_s * dt;
        break;
      default:
        break;
    }
    if (f == 0.0) continue;

    // onto the link, as a push: the force at p, and its joint-space image
    const Eigen::Vector3d F = f * u;
    ApplyPointForce(model_, d, bodies_[k], p, F, jacp_, tau_ext);
    total += F;
  }
}

Eigen::VectorXd Hands::JointDirection(const mjData* d, size_t k) const {
  const Eigen::Vector3d p = Point(d, k, states_[k].local);
  Jacobian jac(3, model_->nv);
  mj_jac(model_, d, jac.data(), nullptr, p.data(), bodies_[k]);
  return jac.transpose() * specs_[k].direction;
}

std::vector<Hands::View> Hands::Views() const {
  std::vector<View> views;
  for (size_t k = 0; k < specs_.size(); ++k) {
    const State& s = states_[k];
    if (s.phase == Phase::kWaiting || s.phase == Phase::kDone) continue;
    const Eigen::Vector3d& u = specs_[k].direction;
    views.push_back({s.origin + s.x * u, s.force * u, u});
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
