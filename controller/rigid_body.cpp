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

// The small products below are written out in the order of Eigen's own evaluation of the same
// expressions (3.4, SSE2), so that they give its values to the bit (the golden digests; the test
// RigidBody.KinematicsAndDynamicsAreEigensExpressionsToTheBit compares them with the Eigen
// expressions at random configurations and speeds, and fails first should another Eigen sum in
// another order): a 3 x 3 product's or a 3 x 3 matrix-vector product's rows 0 and 1 as one
// packet, summed k = 0, 1, 2, its row 2 as a coefficient, summed e0 + (e1 + e2). A matrix A is
// column-major with leading dimension lda.
inline double RowSum(int row, double e0, double e1, double e2) {
  return row < 2 ? (e0 + e1) + e2 : e0 + (e1 + e2);
}

// s . f of two 6-vectors (a motion axis and a force) as Eigen's packet reduction sums it: the
// even and the odd entries apart, then the two sums
inline double Dot6(const double* s, const double* f) {
  return (s[0] * f[0] + (s[2] * f[2] + s[4] * f[4])) + (s[1] * f[1] + (s[3] * f[3] + s[5] * f[5]));
}

// out = a x b
inline void Cross(const double* a, const double* b, double* out) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

// out = A x (3 x 3 times 3), as Eigen evaluates a product alone
template <int lda>
inline void Product3(const double* A, const double* x, double* out) {
  for (int r = 0; r < 3; ++r)
    out[r] = RowSum(r, A[r] * x[0], A[r + lda] * x[1], A[r + 2 * lda] * x[2]);
}

// C = A B (3 x 3), as Eigen evaluates a product alone; the leading dimensions fixed, so that it
// unrolls
template <int lda, int ldb, int ldc>
inline void Product33(const double* A, const double* B, double* C) {
  for (int j = 0; j < 3; ++j) {
    for (int r = 0; r < 3; ++r) {
      C[r + j * ldc] = RowSum(r, A[r] * B[j * ldb], A[r + lda] * B[1 + j * ldb],
                              A[r + 2 * lda] * B[2 + j * ldb]);
    }
  }
}

// the coordinate axis (0, 1, 2: x, y, z, of either sign) a joint axis is, or -1
int CoordinateAxis(const Eigen::Vector3d& axis) {
  for (int k = 0; k < 3; ++k) {
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    if (axis(a) == 0.0 && axis(b) == 0.0 && std::abs(axis(k)) == 1.0) return k;
  }
  return -1;
}

// R Rot(axis, angle) into out (3 x 3, leading dimension ldo): about a coordinate axis k (as URDFs
// mostly give them) two columns mix; about any other (k = -1), Rodrigues' rotation
void RotatedAbout(const Eigen::Matrix3d& R, const Eigen::Vector3d& axis, int k, double angle,
                  double* out, int ldo) {
  if (k >= 0) {
    const int a = (k + 1) % 3, b = (k + 2) % 3;  // the plane the rotation turns
    const double s = axis(k) * std::sin(angle), c = std::cos(angle);
    for (int r = 0; r < 3; ++r) {
      out[r + k * ldo] = R(r, k);
      out[r + a * ldo] = c * R(r, a) + s * R(r, b);
      out[r + b * ldo] = c * R(r, b) - s * R(r, a);
    }
    return;
  }
  const Eigen::Matrix3d rotated = R * Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  for (int j = 0; j < 3; ++j) {
    for (int r = 0; r < 3; ++r) out[r + j * ldo] = rotated(r, j);
  }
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
      subtree_W(model.n + 1),
      V(model.n + 1, Vector6::Zero()),
      A(model.n + 1, Vector6::Zero()),
      F(model.n + 1, Vector6::Zero()) {
  for (const Eigen::Vector3d& a : model.axis) coordinate_axis.push_back(CoordinateAxis(a));
}

void ForwardKinematics(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q) {
  // poses and world motion axes, root to tip: X_WB[i] = X_WB[i - 1] X_joint, as plain loops over
  // the poses' storage (under the sanitizers, Eigen's temporaries here were a fifth of a run)
  for (int i = 1; i <= model.n; ++i) {
    const Eigen::Vector3d& axis = model.axis[i - 1];
    const Eigen::Isometry3d& X_pj = model.X_parent_joint[i - 1];
    double R_joint[9];
    RotatedAbout(X_pj.linear(), axis, data.coordinate_axis[i - 1], q(i - 1), R_joint, 3);
    const double* parent = data.X_WB[i - 1].matrix().data();  // 4 x 4, column-major
    double* X = data.X_WB[i].matrix().data();
    Product33<4, 3, 4>(parent, R_joint, X);
    double* p = X + 12;
    Product3<4>(parent, X_pj.translation().data(), p);
    for (int r = 0; r < 3; ++r) p[r] += parent[r + 12];
    double* S = data.S.col(i - 1).data();
    Product3<4>(X, axis.data(), S);  // the world axis a, then p x a
    Cross(p, S, S + 3);
  }

  // body inertias in W: I_O = R I R^T + m (|c|^2 1 - c c^T) about W's origin, c the centre of mass
  for (int i = 1; i <= model.n; ++i) {
    const double* X = data.X_WB[i].matrix().data();
    const double* com = model.com[i].data();
    double c[3];
    for (int r = 0; r < 3; ++r) {  // X c: each row summed k = 0, 1, 2, then the translation
      c[r] = ((X[r] * com[0] + X[r + 4] * com[1]) + X[r + 8] * com[2]) + X[r + 12];
    }
    const double m = model.mass[i];
    SpatialInertia& I = data.I_W[i];
    I.m = m;
    for (int r = 0; r < 3; ++r) I.h(r) = m * c[r];
    // (R I) R^T: the outer product, inside the sum, coefficient by coefficient in every row
    double RI[9];
    Product33<4, 3, 3>(X, model.inertia[i].data(), RI);
    const double c2 = (c[0] * c[0] + c[1] * c[1]) + c[2] * c[2];
    double* I_O = I.I_O.data();
    for (int j = 0; j < 3; ++j) {
      for (int r = 0; r < 3; ++r) {
        const double RIRt = RI[r] * X[j] + (RI[r + 3] * X[j + 4] + RI[r + 6] * X[j + 8]);
        I_O[r + 3 * j] = RIRt + m * ((r == j ? c2 : 0.0) - c[r] * c[j]);
      }
    }
  }

  // the subtrees' masses and moments, tip to root (the composite inertias' rotational parts only
  // the mass matrix needs, which sums them itself)
  data.subtree_W[model.n] = {data.I_W[model.n].m, data.I_W[model.n].h};
  for (int i = model.n - 1; i >= 1; --i) {
    const MassMoment& outer = data.subtree_W[i + 1];
    data.subtree_W[i].m = data.I_W[i].m + outer.m;
    for (int r = 0; r < 3; ++r) data.subtree_W[i].h(r) = data.I_W[i].h(r) + outer.h(r);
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
  // v_p = v_O + w x p for every joint that moves the body (plain loops: each entry its own
  // sum, as Eigen's expression of it, without its per-column set-up)
  const double* p = p_W.data();
  for (int j = 0; j < model.n; ++j) {
    double* out = J.col(j).data();
    if (j < body) {
      const double* S = data.S.col(j).data();
      double wxp[3];
      Cross(S, p, wxp);
      for (int r = 0; r < 3; ++r) out[r] = S[r + 3] + wxp[r];
    } else {
      for (int r = 0; r < 3; ++r) out[r] = 0.0;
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
  // M_ij = S_i^T Ic_j S_j for i <= j, the composite inertia Ic_j = I_j + Ic_{j+1} summed tip to
  // root
  SpatialInertia Ic = data.I_W[model.n];
  for (int j = model.n; j >= 1; --j) {
    if (j < model.n) Ic += data.I_W[j];
    const Vector6 Fj = Ic * Vector6(data.S.col(j - 1));
    for (int i = 1; i <= j; ++i) {
      M(i - 1, j - 1) = data.S.col(i - 1).dot(Fj);
      M(j - 1, i - 1) = M(i - 1, j - 1);
    }
  }
}

void Gravity(const RobotModel& model, const RobotData& data, Eigen::Ref<Eigen::VectorXd> g) {
  // a static arm in gravity is a fixed base accelerating upwards: tau_k = S_k^T Ic_k [0; -g],
  // with Ic [0; a] = [h x a; m a]
  const double a0[3] = {-model.gravity(0), -model.gravity(1), -model.gravity(2)};
  for (int k = 1; k <= model.n; ++k) {
    const MassMoment& I = data.subtree_W[k];
    const double* S = data.S.col(k - 1).data();
    double n[3];
    Cross(I.h.data(), a0, n);
    const double ma[3] = {I.m * a0[0], I.m * a0[1], I.m * a0[2]};
    g(k - 1) = ((S[0] * n[0] + S[1] * n[1]) + S[2] * n[2]) +
               ((S[3] * ma[0] + S[4] * ma[1]) + S[5] * ma[2]);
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
  // (C^T qd)_k = -S_k^T (V_k x* H_k); as plain loops in the order of Eigen's evaluation of
  // SpatialInertia's product, CrossForce and the dot products (the same values to the bit)
  double H[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  for (int k = model.n; k >= 1; --k) {
    const SpatialInertia& I = data.I_W[k];
    const double* w = data.V[k].data();
    const double* v = w + 3;
    double hv[3], hw[3];
    Cross(I.h.data(), v, hv);
    Cross(I.h.data(), w, hw);
    double Iw[3];
    Product3<3>(I.I_O.data(), w, Iw);
    for (int r = 0; r < 3; ++r) {
      H[r] += Iw[r] + hv[r];
      H[r + 3] += I.m * v[r] - hw[r];
    }
    const double* S = data.S.col(k - 1).data();
    p(k - 1) = Dot6(S, H);
    // V x* H = [w x n + v x f; w x f], H = [n; f]
    double wn[3], vf[3], cross[6];
    Cross(w, H, wn);
    Cross(v, H + 3, vf);
    Cross(w, H + 3, cross + 3);
    for (int r = 0; r < 3; ++r) cross[r] = wn[r] + vf[r];
    coriolis_T_qd(k - 1) = -Dot6(S, cross);
  }
}

}  // namespace controller
