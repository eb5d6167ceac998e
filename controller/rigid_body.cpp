#include "controller/rigid_body.h"

#include <cmath>

namespace controller {
namespace {

// motion x motion: [w1 x w2; w1 x v2 + v1 x w2]
Vector6 CrossMotion(const Vector6& a, const Vector6& b) {
  Vector6 out;
  out.head<3>() = a.head<3>().cross(b.head<3>());
  out.tail<3>() = a.head<3>().cross(b.tail<3>()) + a.tail<3>().cross(b.head<3>());
  return out;
}

// motion x* force: [w x n + v x f; w x f]
Vector6 CrossForce(const Vector6& v, const Vector6& f) {
  Vector6 out;
  out.head<3>() = v.head<3>().cross(f.head<3>()) + v.tail<3>().cross(f.tail<3>());
  out.tail<3>() = v.head<3>().cross(f.tail<3>());
  return out;
}

// R Rot(axis, angle): about a coordinate axis (as URDFs mostly give them) two columns mix;
// about any other, Rodrigues' rotation
Eigen::Matrix3d RotatedAbout(const Eigen::Matrix3d& R, const Eigen::Vector3d& axis, double angle) {
  for (int k = 0; k < 3; ++k) {
    const int a = (k + 1) % 3, b = (k + 2) % 3;  // the plane the rotation turns
    if (axis(a) != 0.0 || axis(b) != 0.0 || std::abs(axis(k)) != 1.0) continue;
    const double s = axis(k) * std::sin(angle), c = std::cos(angle);
    Eigen::Matrix3d out;
    out.col(k) = R.col(k);
    out.col(a) = c * R.col(a) + s * R.col(b);
    out.col(b) = c * R.col(b) - s * R.col(a);
    return out;
  }
  return R * Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

}  // namespace

Vector6 SpatialInertia::operator*(const Vector6& motion) const {
  const Eigen::Vector3d w = motion.head<3>();
  const Eigen::Vector3d v = motion.tail<3>();
  Vector6 out;
  out.head<3>() = I_O * w + h.cross(v);
  out.tail<3>() = m * v - h.cross(w);
  return out;
}

SpatialInertia& SpatialInertia::operator+=(const SpatialInertia& other) {
  m += other.m;
  h += other.h;
  I_O += other.I_O;
  return *this;
}

RobotData::RobotData(const RobotModel& model)
    : X_WB(model.n + 1, Eigen::Isometry3d::Identity()),
      S(Matrix6X::Zero(6, model.n)),
      I_W(model.n + 1),
      Ic_W(model.n + 1),
      V(model.n + 1, Vector6::Zero()),
      A(model.n + 1, Vector6::Zero()),
      F(model.n + 1, Vector6::Zero()) {}

void ForwardKinematics(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q) {
  // poses and world motion axes, root to tip
  for (int i = 1; i <= model.n; ++i) {
    const Eigen::Vector3d& axis = model.axis[i - 1];
    Eigen::Isometry3d X_joint = model.X_parent_joint[i - 1];
    X_joint.linear() = RotatedAbout(X_joint.linear(), axis, q(i - 1));
    data.X_WB[i] = data.X_WB[i - 1] * X_joint;
    const Eigen::Vector3d a = data.X_WB[i].linear() * axis;
    const Eigen::Vector3d p = data.X_WB[i].translation();
    data.S.col(i - 1).head<3>() = a;
    data.S.col(i - 1).tail<3>() = p.cross(a);
  }

  // body inertias in W
  for (int i = 1; i <= model.n; ++i) {
    const Eigen::Matrix3d& R = data.X_WB[i].linear();
    const Eigen::Vector3d c = data.X_WB[i] * model.com[i];
    const double m = model.mass[i];
    SpatialInertia& I = data.I_W[i];
    I.m = m;
    I.h = m * c;
    I.I_O = R * model.inertia[i] * R.transpose() +
            m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  }

  // composite inertias, tip to root
  data.Ic_W[model.n] = data.I_W[model.n];
  for (int i = model.n - 1; i >= 1; --i) {
    data.Ic_W[i] = data.I_W[i];
    data.Ic_W[i] += data.Ic_W[i + 1];
  }
}

void ForwardVelocities(const RobotModel& model, RobotData& data, const Eigen::VectorXd& qd) {
  data.V[0].setZero();
  for (int i = 1; i <= model.n; ++i) data.V[i] = data.V[i - 1] + data.S.col(i - 1) * qd(i - 1);
}

Eigen::Isometry3d FramePose(const RobotData& data, const FrameRef& frame) {
  return data.X_WB[frame.body] * frame.X_body_frame;
}

void PointJacobian(const RobotModel& model, const RobotData& data, int body,
                   const Eigen::Vector3d& p_W, Eigen::Ref<Eigen::MatrixXd> J) {
  // v_p = v_O + w x p for every joint that moves the body
  for (int j = 0; j < model.n; ++j) {
    if (j < body) {
      J.col(j) = data.S.col(j).tail<3>() + data.S.col(j).head<3>().cross(p_W);
    } else {
      J.col(j).setZero();
    }
  }
}

void FrameJacobian(const RobotModel& model, const RobotData& data, const FrameRef& frame,
                   Eigen::Ref<Eigen::MatrixXd> J) {
  const Eigen::Vector3d p = FramePose(data, frame).translation();
  PointJacobian(model, data, frame.body, p, J.topRows<3>());
  for (int j = 0; j < model.n; ++j) {
    if (j < frame.body) {
      J.col(j).tail<3>() = data.S.col(j).head<3>();
    } else {
      J.col(j).tail<3>().setZero();
    }
  }
}

void MassMatrix(const RobotModel& model, const RobotData& data, Eigen::Ref<Eigen::MatrixXd> M) {
  // M_ij = S_i^T Ic_j S_j for i <= j
  for (int j = 1; j <= model.n; ++j) {
    const Vector6 Fj = data.Ic_W[j] * Vector6(data.S.col(j - 1));
    for (int i = 1; i <= j; ++i) {
      M(i - 1, j - 1) = data.S.col(i - 1).dot(Fj);
      M(j - 1, i - 1) = M(i - 1, j - 1);
    }
  }
}

void Gravity(const RobotModel& model, const RobotData& data, Eigen::Ref<Eigen::VectorXd> g) {
  // a static arm in gravity is a fixed base accelerating upwards: tau_k = S_k^T Ic_k [0; -g],
  // with Ic [0; a] = [h x a; m a]
  const Eigen::Vector3d a0 = -model.gravity;
  for (int k = 1; k <= model.n; ++k) {
    const SpatialInertia& I = data.Ic_W[k];
    g(k - 1) =
        data.S.col(k - 1).head<3>().dot(I.h.cross(a0)) + data.S.col(k - 1).tail<3>().dot(I.m * a0);
  }
}

void InverseDynamics(const RobotModel& model, RobotData& data, const Eigen::VectorXd& qd,
                     const Eigen::VectorXd& qdd, bool with_gravity,
                     Eigen::Ref<Eigen::VectorXd> tau) {
  // forward pass: accelerations and body forces
  data.A[0].setZero();
  if (with_gravity) data.A[0].tail<3>() = -model.gravity;
  for (int i = 1; i <= model.n; ++i) {
    const Vector6 S = data.S.col(i - 1);
    data.A[i] = data.A[i - 1] + S * qdd(i - 1) + CrossMotion(data.V[i], S * qd(i - 1));
    data.F[i] = data.I_W[i] * data.A[i] + CrossForce(data.V[i], data.I_W[i] * data.V[i]);
  }

  // backward pass: accumulate forces, project on the axes
  for (int i = model.n; i >= 1; --i) {
    tau(i - 1) = data.S.col(i - 1).dot(data.F[i]);
    if (i > 1) data.F[i - 1] += data.F[i];
  }
}

void MomentumAndCoriolis(const RobotModel& model, RobotData& data, Eigen::Ref<Eigen::VectorXd> p,
                         Eigen::Ref<Eigen::VectorXd> coriolis_T_qd) {
  // H_k = sum_{i>=k} I_i V_i, accumulated tip to root: p_k = S_k^T H_k,
  // (C^T qd)_k = -S_k^T (V_k x* H_k)
  Vector6 H = Vector6::Zero();
  for (int k = model.n; k >= 1; --k) {
    H += data.I_W[k] * data.V[k];
    p(k - 1) = data.S.col(k - 1).dot(H);
    coriolis_T_qd(k - 1) = -data.S.col(k - 1).dot(CrossForce(data.V[k], H));
  }
}

}  // namespace controller
