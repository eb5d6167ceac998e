// Kinematics and dynamics of a RobotModel, as free functions on a preallocated RobotData.
//
// Everything is expressed in the world frame W with Plücker coordinates at W's origin:
// a motion vector is [w; v_O] (angular velocity; velocity of the body point at W's origin),
// a force vector is [n_O; f]. Joint i's motion axis is S_i = [a_i; p_i x a_i] for the world
// axis a_i through the world point p_i. Then the spatial velocity of body i is
// V_i = sum_{j<=i} S_j qd_j, the joint-space mass matrix is M_ij = S_i^T Ic_max(i,j) S_j with the
// composite inertia Ic_k = sum_{j>=k} I_j, and Newton-Euler runs without frame changes.
//
// Dynamics equation (link side, no rotor inertia, no friction):
//   M(q) qdd + C(q, qd) qd + g(q) = tau_joint + tau_ext,
// where tau_joint is the torque the drives apply to the links (what joint torque sensors read)
// and tau_ext the joint-space image J^T F of forces the environment applies (SPEC section 4).
// Add diag(armature) to M for the motor-side mass matrix that MuJoCo simulates.
//
// After ForwardKinematics(q) (and, for velocity terms, ForwardVelocities(qd)) the other functions
// may be called in any order. None allocates.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "controller/robot_model.h"

namespace controller {

using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

// Spatial inertia about W's origin in additive form: mass, first moment h = m c, and rotational
// inertia about W's origin I_O = I_c + m [c]x [c]x^T.
struct SpatialInertia {
  double m = 0.0;
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  Eigen::Matrix3d I_O = Eigen::Matrix3d::Zero();

  // momentum of motion [w; v]: [I_O w + h x v; m v - h x w]
  Vector6 operator*(const Vector6& motion) const;
  SpatialInertia& operator+=(const SpatialInertia& other);
};

// The mass m and first moment h = m c of a set of bodies (what gravity acts on).
struct MassMoment {
  double m = 0.0;
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
};

// The state of the model it was made from (sizes, and which joint axes are coordinate axes).
struct RobotData {
  explicit RobotData(const RobotModel& model);

  std::vector<int> coordinate_axis;  // joint i's axis as coordinate axis 0, 1, 2 (x, y, z), or -1

  std::vector<Eigen::Isometry3d> X_WB;  // pose of body i in W (index 0 = root)
  Matrix6X S;                           // world motion axes, 6 x n
  std::vector<SpatialInertia> I_W;      // body inertias in W
  std::vector<MassMoment> subtree_W;    // of bodies i..n, the subtree joint i carries, in W
  std::vector<Vector6> V;               // body spatial velocities (after ForwardVelocities)
  std::vector<Vector6> A;               // Newton-Euler workspace
  std::vector<Vector6> F;               // Newton-Euler workspace
};

// Poses, motion axes, world inertias and the subtrees' masses and moments at q.
void ForwardKinematics(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q);

// Body spatial velocities at qd (needs ForwardKinematics).
void ForwardVelocities(const RobotModel& model, RobotData& data, const Eigen::VectorXd& qd);

// Pose of a frame in W.
Eigen::Isometry3d FramePose(const RobotData& data, const FrameRef& frame);

// Geometric Jacobian of a frame: rows 0-2 the velocity of its origin, rows 3-5 its angular
// velocity, both in W. J must be 6 x n.
void FrameJacobian(const RobotModel& model, const RobotData& data, const FrameRef& frame,
                   Eigen::Ref<Eigen::MatrixXd> J);

// Jacobian of the velocity of a world point moving with body `body` (3 x n).
void PointJacobian(const RobotModel& model, const RobotData& data, int body,
                   const Eigen::Vector3d& p_W, Eigen::Ref<Eigen::MatrixXd> J);

// Link-side mass matrix M(q) (n x n), without armature.
void MassMatrix(const RobotModel& model, const RobotData& data, Eigen::Ref<Eigen::MatrixXd> M);

// Gravity torques g(q).
void Gravity(const RobotModel& model, const RobotData& data, Eigen::Ref<Eigen::VectorXd> g);

// Inverse dynamics M qdd + C qd + g (needs ForwardVelocities); with qdd = 0 the bias forces.
void InverseDynamics(const RobotModel& model, RobotData& data, const Eigen::VectorXd& qd,
                     const Eigen::VectorXd& qdd, bool with_gravity,
                     Eigen::Ref<Eigen::VectorXd> tau);

// The generalized momentum p = M(q) qd and C(q, qd)^T qd, in one pass tip to root (needs
// ForwardVelocities): with H_k = sum_{i>=k} I_i V_i, p_k = S_k^T H_k, and for the
// Christoffel-consistent C (dM/dt = C + C^T) C^T qd is the gradient of the kinetic energy dT/dq,
// (C^T qd)_k = -S_k^T (V_k x* H_k). These are the terms the momentum observer (13) needs.
void MomentumAndCoriolis(const RobotModel& model, RobotData& data, Eigen::Ref<Eigen::VectorXd> p,
                         Eigen::Ref<Eigen::VectorXd> coriolis_T_qd);

}  // namespace controller
