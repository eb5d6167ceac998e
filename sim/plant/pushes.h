// Scripted human pushes: a Cartesian force on a body at a point, with a time profile, applied
// through MuJoCo's xfrc_applied. Their true joint-space image tau_ext = Jc^T F is computed at
// every physics step, since MuJoCo does not keep it.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "sim/plant/scene.h"

namespace sim {

enum class PushProfile { kHalfSine, kConstant };

// One push as a scenario writes it (`pushes:`).
struct PushSpec {
  double start_s = 0.0;
  double duration_s = 0.45;
  std::string body;                                   // MuJoCo body = URDF link name
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();  // point of application, body frame
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();  // peak force, world frame
  PushProfile profile = PushProfile::kHalfSine;

  double Profile(double t) const;  // 0 outside [start, start + duration]
  void Validate() const;           // throws controller::ParameterError naming the key
};

struct AppliedForce {
  Eigen::Vector3d point;  // W
  Eigen::Vector3d force;  // N, W
};

// The link a scenario's list entry k names (the base's is carried by the world, body 0: a force
// on it moves nothing); throws controller::ParameterError ("<k>.body", listing the links) when
// the scene has none.
LinkFrame LinkBody(const mjModel* m, const std::string& name, size_t k);

using Jacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>;  // mj_jac's layout

// A pure force F (W) at a world point of body b: the force and its torque about the body's com
// into d->xfrc_applied, its joint-space image Jc^T F added to tau_ext (jacp: 3 x nv storage).
void ApplyPointForce(const mjModel* m, mjData* d, int b, const Eigen::Vector3d& point,
                     const Eigen::Vector3d& F, Jacobian& jacp, Eigen::VectorXd& tau_ext);

class Pushes {
 public:
  // Throws controller::ParameterError ("<k>.body") for a body the scene does not have.
  Pushes(const mjModel* m, std::vector<PushSpec> specs);

  // the pushes acting at the state d: where and how hard
  std::vector<AppliedForce> Active(const mjData* d) const;
  // writes them into d->xfrc_applied; tau_ext = sum of Jc^T F, total = sum of F
  void Apply(mjData* d, Eigen::VectorXd& tau_ext, Eigen::Vector3d& total);

  const std::vector<PushSpec>& specs() const { return specs_; }

 private:
  Eigen::Vector3d PointOfApplication(const mjData* d, size_t k) const;

  const mjModel* model_;
  std::vector<PushSpec> specs_;
  std::vector<LinkFrame> links_;
  Jacobian jacp_;
};

}  // namespace sim
