#include "sim/plant/pushes.h"

#include <cmath>

#include "controller/parameter_error.h"

namespace sim {

using controller::ParameterError;

double PushSpec::Profile(double t) const {
  const double u = (t - start_s) / duration_s;
  if (u < 0.0 || u > 1.0) return 0.0;
  return profile == PushProfile::kConstant ? 1.0 : std::sin(M_PI * u);
}

void PushSpec::Validate() const {
  if (!(start_s >= 0.0 && start_s <= 3600.0))
    throw ParameterError("start_s", "expected a time in [0, 3600] s");
  if (!(duration_s >= 1e-3 && duration_s <= 60.0)) {
    throw ParameterError("duration_s", "expected a duration in (0, 60] s");
  }
  if (body.empty()) throw ParameterError("body", "expected the name of a link");
  if (!point_m.allFinite()) throw ParameterError("point_m", "expected a list of 3 numbers");
  // (in the link's frame: a point metres away is a typing error, not a place on the arm)
  if (point_m.norm() > 2.0)
    throw ParameterError("point_m", "expected a point within 2 m of the link's frame");
  if (!force_n.allFinite()) throw ParameterError("force_n", "expected a list of 3 numbers");
  if (force_n.norm() > 2000.0)
    throw ParameterError("force_n", "expected a force of at most 2000 N");
}

LinkFrame LinkBody(const mjModel* m, const std::string& name, size_t k) {
  const LinkFrame link = FindLink(m, name);
  if (link.body < 0 || m->body_mocapid[link.body] >= 0) {  // (a mocap body is a hand)
    std::string links;
    for (const std::string& l : LinkNames(m)) links += (links.empty() ? "" : ", ") + l;
    throw ParameterError(std::to_string(k) + ".body",
                         "'" + name + "' is not a link of the robot; links: " + links);
  }
  return link;
}

void ApplyPointForce(const mjModel* m, mjData* d, int b, const Eigen::Vector3d& point,
                     const Eigen::Vector3d& F, Jacobian& jacp, Eigen::VectorXd& tau_ext) {
  // a pure force at `point` is the force plus the torque (point - com) x F at the body's com
  const Eigen::Vector3d com(d->xipos + 3 * b);
  const Eigen::Vector3d torque = (point - com).cross(F);
  for (int i = 0; i < 3; ++i) {
    d->xfrc_applied[6 * b + i] += F(i);
    d->xfrc_applied[6 * b + 3 + i] += torque(i);
  }
  mj_jac(m, d, jacp.data(), nullptr, point.data(), b);
  tau_ext.noalias() += jacp.transpose() * F;
}

Pushes::Pushes(const mjModel* m, std::vector<PushSpec> specs)
    : model_(m), specs_(std::move(specs)), jacp_(3, m->nv) {
  for (size_t k = 0; k < specs_.size(); ++k) {
    links_.push_back(LinkBody(m, specs_[k].body, k));
    // (a link welded to the world, the base: the push would move nothing, and be seen by nothing)
    if (m->body_weldid[links_.back().body] == 0) {
      throw ParameterError(std::to_string(k) + ".body",
                           "'" + specs_[k].body +
                               "' is fixed to the world (no joint moves it): a push on it "
                               "does nothing");
    }
  }
}

Eigen::Vector3d Pushes::PointOfApplication(const mjData* d, size_t k) const {
  return links_[k].position(d) + links_[k].rotation(d) * specs_[k].point_m;
}

std::vector<AppliedForce> Pushes::Active(const mjData* d) const {
  std::vector<AppliedForce> active;
  for (size_t k = 0; k < specs_.size(); ++k) {
    const double a = specs_[k].Profile(d->time);
    if (a == 0.0) continue;
    active.push_back({PointOfApplication(d, k), a * specs_[k].force_n});
  }
  return active;
}

void Pushes::Apply(mjData* d, Eigen::VectorXd& tau_ext, Eigen::Vector3d& total) {
  mju_zero(d->xfrc_applied, 6 * model_->nbody);
  tau_ext.setZero();
  total.setZero();
  for (size_t k = 0; k < specs_.size(); ++k) {
    const double a = specs_[k].Profile(d->time);
    if (a == 0.0) continue;
    const int b = links_[k].body;
    const Eigen::Vector3d F = a * specs_[k].force_n;
    ApplyPointForce(model_, d, b, PointOfApplication(d, k), F, jacp_, tau_ext);
    total += F;
  }
}

}  // namespace sim
