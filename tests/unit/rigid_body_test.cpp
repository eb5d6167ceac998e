#include "controller/rigid_body.h"

#include <gtest/gtest.h>

#include <cstring>

#include "test_robot.h"

namespace controller {
namespace rigid_body_test {

using testing_support::Iiwa;
using testing_support::RandomConfiguration;
using testing_support::RandomVector;

TEST(RigidBody, StraightUpPostureHasTheDatasheetFlangeHeight) {
  const RobotModel& m = Iiwa();
  RobotData d(m);
  ForwardKinematics(m, d, Eigen::VectorXd::Zero(m.n));
  // 0.36 + 0.42 + 0.40 + 0.126 = 1.306 m to the bare flange, + 0.026 media flange + 0.105 pen
  const Eigen::Vector3d tip = FramePose(d, m.tool).translation();
  EXPECT_NEAR(tip.x(), 0.0, 1e-15);
  EXPECT_NEAR(tip.y(), 0.0, 1e-15);
  EXPECT_NEAR(tip.z(), 1.306 + 0.026 + 0.105, 1e-12);
}

// Joint axes along a coordinate axis (either sign) and skewed ones give the poses of the rotation
// about them: the chain composed again here with Eigen's angle-axis rotation
TEST(RigidBody, EveryJointAxisDirectionGivesTheRotationAboutIt) {
  RobotModel m = Iiwa();
  const Eigen::Vector3d skew = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  const std::vector<Eigen::Vector3d> axes{
      Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitZ(), skew,
      Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ()};
  m.axis = axes;
  RobotData d(m);
  std::mt19937_64 rng(21);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(m, rng);
    ForwardKinematics(m, d, q);
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    for (int i = 0; i < m.n; ++i) {
      X = X * m.X_parent_joint[i] * Eigen::AngleAxisd(q(i), axes[i]);
      EXPECT_LT((d.X_WB[i + 1].matrix() - X.matrix()).norm(), 1e-12) << "body " << i + 1;
    }
  }
}

// The poses, motion axes and inertias as Eigen's expressions give them, the way ForwardKinematics
// computed them before its products were written out (rotations about coordinate axes as two
// columns mixed, others by Rodrigues' formula)
void EigenForwardKinematics(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q) {
  for (int i = 1; i <= model.n; ++i) {
    const Eigen::Vector3d& axis = model.axis[i - 1];
    Eigen::Isometry3d X_joint = model.X_parent_joint[i - 1];
    const Eigen::Matrix3d R = X_joint.linear();
    int k = 0;
    while (k < 3 &&
           (axis((k + 1) % 3) != 0.0 || axis((k + 2) % 3) != 0.0 || std::abs(axis(k)) != 1.0))
      ++k;
    if (k < 3) {
      const int a = (k + 1) % 3, b = (k + 2) % 3;
      const double s = axis(k) * std::sin(q(i - 1)), c = std::cos(q(i - 1));
      X_joint.linear().col(a) = c * R.col(a) + s * R.col(b);
      X_joint.linear().col(b) = c * R.col(b) - s * R.col(a);
    } else {
      X_joint.linear() = R * Eigen::AngleAxisd(q(i - 1), axis).toRotationMatrix();
    }
    data.X_WB[i] = data.X_WB[i - 1] * X_joint;
    const Eigen::Vector3d a = data.X_WB[i].linear() * axis;
    const Eigen::Vector3d p = data.X_WB[i].translation();
    data.S.col(i - 1).head<3>() = a;
    data.S.col(i - 1).tail<3>() = p.cross(a);
  }
  for (int i = 1; i <= model.n; ++i) {
    const Eigen::Matrix3d& R = data.X_WB[i].linear();
    const Eigen::Vector3d c = data.X_WB[i] * model.com[i];
    const double m = model.mass[i];
    data.I_W[i].m = m;
    data.I_W[i].h = m * c;
    data.I_W[i].I_O = R * model.inertia[i] * R.transpose() +
                      m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  }
}

// The momentum M qd, C^T qd and g as the Eigen expressions give them, the way MomentumAndCoriolis
// and Gravity computed them before their sums were written out
Vector6 EigenCrossForce(const Vector6& v, const Vector6& f) {
  Vector6 out;
  out.head<3>() = v.head<3>().cross(f.head<3>()) + v.tail<3>().cross(f.tail<3>());
  out.tail<3>() = v.head<3>().cross(f.tail<3>());
  return out;
}

void EigenMomentumCoriolisGravity(const RobotModel& model, const RobotData& data,
                                  Eigen::VectorXd& p, Eigen::VectorXd& coriolis_T_qd,
                                  Eigen::VectorXd& g) {
  Vector6 H = Vector6::Zero();
  for (int k = model.n; k >= 1; --k) {
    const SpatialInertia& I = data.I_W[k];
    const Eigen::Vector3d w = data.V[k].head<3>(), v = data.V[k].tail<3>();
    Vector6 IV;
    IV.head<3>() = I.I_O * w + I.h.cross(v);
    IV.tail<3>() = I.m * v - I.h.cross(w);
    H += IV;
    p(k - 1) = data.S.col(k - 1).dot(H);
    coriolis_T_qd(k - 1) = -data.S.col(k - 1).dot(EigenCrossForce(data.V[k], H));
  }
  const Eigen::Vector3d a0 = -model.gravity;
  for (int k = 1; k <= model.n; ++k) {
    const MassMoment& I = data.subtree_W[k];
    g(k - 1) =
        data.S.col(k - 1).head<3>().dot(I.h.cross(a0)) + data.S.col(k - 1).tail<3>().dot(I.m * a0);
  }
}

bool SameBits(const double* a, const double* b, size_t n) {
  return std::memcmp(a, b, n * sizeof(double)) == 0;
}

// Written out as plain loops, the kinematics, the inertias, the momentum, C^T qd and gravity are
// Eigen's to the bit: on the iiwa and on a chain with skewed, negative and every coordinate axis,
// at random configurations and speeds
TEST(RigidBody, KinematicsAndDynamicsAreEigensExpressionsToTheBit) {
  RobotModel skewed = Iiwa();
  skewed.axis = {Eigen::Vector3d::UnitX(),  -Eigen::Vector3d::UnitY(),
                 -Eigen::Vector3d::UnitZ(), Eigen::Vector3d(0.3, -0.5, 0.8).normalized(),
                 Eigen::Vector3d::UnitY(),  -Eigen::Vector3d::UnitX(),
                 Eigen::Vector3d::UnitZ()};
  for (const RobotModel* m : {&Iiwa(), static_cast<const RobotModel*>(&skewed)}) {
    RobotData ours(*m), eigen(*m);
    std::mt19937_64 rng(42);
    int differing = 0;
    Eigen::VectorXd p(m->n), c(m->n), g(m->n), p_eigen(m->n), c_eigen(m->n), g_eigen(m->n);
    for (int trial = 0; trial < 3000; ++trial) {
      const Eigen::VectorXd q = RandomConfiguration(*m, rng);
      const Eigen::VectorXd qd = RandomVector(m->n, 2.0, rng);
      ForwardKinematics(*m, ours, q);
      ForwardVelocities(*m, ours, qd);
      MomentumAndCoriolis(*m, ours, p, c);
      Gravity(*m, ours, g);
      EigenForwardKinematics(*m, eigen, q);
      eigen.subtree_W = ours.subtree_W;  // sums of the body masses and moments compared here
      ForwardVelocities(*m, eigen, qd);
      EigenMomentumCoriolisGravity(*m, eigen, p_eigen, c_eigen, g_eigen);
      bool same = SameBits(ours.S.data(), eigen.S.data(), ours.S.size()) &&
                  SameBits(p.data(), p_eigen.data(), m->n) &&
                  SameBits(c.data(), c_eigen.data(), m->n) &&
                  SameBits(g.data(), g_eigen.data(), m->n);
      for (int i = 1; i <= m->n; ++i) {
        same = same && SameBits(ours.X_WB[i].matrix().data(), eigen.X_WB[i].matrix().data(), 16) &&
               ours.I_W[i].m == eigen.I_W[i].m &&
               SameBits(ours.I_W[i].h.data(), eigen.I_W[i].h.data(), 3) &&
               SameBits(ours.I_W[i].I_O.data(), eigen.I_W[i].I_O.data(), 9);
      }
      differing += !same;
    }
    EXPECT_EQ(differing, 0) << "of 3000 configurations";
  }
}

TEST(RigidBody, JacobianMatchesFiniteDifferencesOfTheTipPose) {
  const RobotModel& m = Iiwa();
  RobotData d(m);
  std::mt19937_64 rng(3);
  Eigen::MatrixXd J(6, m.n);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(m, rng);
    ForwardKinematics(m, d, q);
    FrameJacobian(m, d, m.tool, J);
    const Eigen::Isometry3d X = FramePose(d, m.tool);
    const double h = 1e-7;
    for (int j = 0; j < m.n; ++j) {
      Eigen::VectorXd qp = q;
      qp(j) += h;
      ForwardKinematics(m, d, qp);
      const Eigen::Isometry3d Xp = FramePose(d, m.tool);
      const Eigen::Vector3d v = (Xp.translation() - X.translation()) / h;
      const Eigen::AngleAxisd w(Xp.linear() * X.linear().transpose());
      EXPECT_LT((v - J.col(j).head<3>()).norm(), 1e-6);
      EXPECT_LT((w.angle() / h * w.axis() - J.col(j).tail<3>()).norm(), 1e-6);
    }
  }
}

TEST(RigidBody, InverseDynamicsIsMassMatrixTimesAccelerationPlusBias) {
  const RobotModel& m = Iiwa();
  RobotData d(m);
  std::mt19937_64 rng(5);
  Eigen::MatrixXd M(m.n, m.n);
  Eigen::VectorXd tau(m.n), bias(m.n), g(m.n), g_id(m.n);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(m, rng);
    const Eigen::VectorXd qd = RandomVector(m.n, 2.0, rng);
    const Eigen::VectorXd qdd = RandomVector(m.n, 5.0, rng);
    ForwardKinematics(m, d, q);
    ForwardVelocities(m, d, qd);
    MassMatrix(m, d, M);
    InverseDynamics(m, d, qd, qdd, true, tau);
    InverseDynamics(m, d, qd, Eigen::VectorXd::Zero(m.n), true, bias);
    EXPECT_LT((tau - M * qdd - bias).norm(), 1e-10 * (1.0 + tau.norm()));
    EXPECT_LT((M - M.transpose()).norm(), 1e-14);
    EXPECT_GT(M.llt().info() == Eigen::Success, 0);
    // g(q) from the composite inertias equals Newton-Euler at rest
    Gravity(m, d, g);
    ForwardVelocities(m, d, Eigen::VectorXd::Zero(m.n));
    InverseDynamics(m, d, Eigen::VectorXd::Zero(m.n), Eigen::VectorXd::Zero(m.n), true, g_id);
    EXPECT_LT((g - g_id).norm(), 1e-10 * (1.0 + g.norm()));
  }
}

TEST(RigidBody, GravityIsTheGradientOfThePotentialEnergy) {
  const RobotModel& m = Iiwa();
  RobotData d(m);
  std::mt19937_64 rng(9);
  auto potential = [&](const Eigen::VectorXd& q) {
    ForwardKinematics(m, d, q);
    double V = 0.0;
    for (int i = 1; i <= m.n; ++i) V -= d.I_W[i].h.dot(m.gravity);  // -m g . c
    return V;
  };
  Eigen::VectorXd g(m.n);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(m, rng);
    ForwardKinematics(m, d, q);
    Gravity(m, d, g);
    for (int j = 0; j < m.n; ++j) {
      Eigen::VectorXd qp = q, qm = q;
      qp(j) += 1e-6;
      qm(j) -= 1e-6;
      EXPECT_NEAR((potential(qp) - potential(qm)) / 2e-6, g(j), 1e-6);
    }
  }
}

TEST(RigidBody, CoriolisTransposeEqualsMdotQdMinusCQd) {
  // dM/dt = C + C^T, so C^T qd = dM/dt qd - C qd, with dM/dt from central differences along qd
  const RobotModel& m = Iiwa();
  RobotData d(m);
  std::mt19937_64 rng(13);
  Eigen::MatrixXd Mp(m.n, m.n), Mm(m.n, m.n);
  Eigen::VectorXd Cqd(m.n), CTqd(m.n), p(m.n);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(m, rng);
    const Eigen::VectorXd qd = RandomVector(m.n, 2.0, rng);
    const double h = 1e-6;
    ForwardKinematics(m, d, q + h * qd);
    MassMatrix(m, d, Mp);
    ForwardKinematics(m, d, q - h * qd);
    MassMatrix(m, d, Mm);
    const Eigen::MatrixXd Mdot = (Mp - Mm) / (2.0 * h);
    ForwardKinematics(m, d, q);
    ForwardVelocities(m, d, qd);
    InverseDynamics(m, d, qd, Eigen::VectorXd::Zero(m.n), false, Cqd);
    MomentumAndCoriolis(m, d, p, CTqd);
    EXPECT_LT((CTqd - (Mdot * qd - Cqd)).norm(), 1e-6 * (1.0 + CTqd.norm()));
    EXPECT_GT(CTqd.norm(), 1e-3);  // not trivially zero
    // and the momentum of the same pass is M qd
    Eigen::MatrixXd M(m.n, m.n);
    MassMatrix(m, d, M);
    EXPECT_LT((p - M * qd).norm(), 1e-12 * (1.0 + p.norm()));
  }
}

TEST(RobotModel, ReadsLimitsDrivesAndTheMergedToolFromTheUrdf) {
  const RobotModel& m = Iiwa();
  ASSERT_EQ(m.n, 7);
  EXPECT_NEAR(m.limits[0].upper, 170.0 * M_PI / 180.0, 1e-9);
  EXPECT_NEAR(m.limits[6].upper, 175.0 * M_PI / 180.0, 1e-9);
  EXPECT_NEAR(m.limits[3].velocity, 75.0 * M_PI / 180.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.limits[5].effort, 40.0);
  EXPECT_NEAR(m.armature(0), 160.0 * 160.0 * 1.321e-4, 1e-12);
  EXPECT_NEAR(m.armature(4), 100.0 * 100.0 * 1.321e-4, 1e-12);
  // link 7 (1.2 kg) carries the media flange, the holder and the marker
  EXPECT_NEAR(m.mass[7], 1.2 + 0.35 + 0.06 + 0.015, 1e-12);
  EXPECT_EQ(m.tool.body, 7);
}

TEST(RobotModel, BrokenUrdfsGetMessagesNamingTheProblem) {
  const std::string base =
      "<robot name='r'><link name='a'><inertial><mass value='1'/>"
      "<inertia ixx='1' iyy='1' izz='1' ixy='0' ixz='0' iyz='0'/></inertial></link>"
      "<joint name='j' type='revolute'><parent link='a'/><child link='b'/><axis xyz='0 0 1'/>"
      "<limit lower='-1' upper='1' velocity='1' effort='1'/></joint>";
  auto expect_error = [](const std::string& xml, const std::string& tool,
                         const std::string& words) {
    try {
      ParseUrdf(xml, tool, "test.urdf");
      ADD_FAILURE() << "no error for " << words;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("test.urdf"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  expect_error(base + "<link name='b'/></robot>", "b", "no mass");
  expect_error(base +
                   "<link name='b'><inertial><mass value='1'/><inertia ixx='1' iyy='1' izz='3' "
                   "ixy='0' ixz='0' iyz='0'/></inertial></link></robot>",
               "b", "triangle inequality");
  expect_error(base +
                   "<link name='b'><inertial><mass value='1'/><inertia ixx='1' iyy='1' izz='1' "
                   "ixy='0' ixz='0' iyz='0'/></inertial></link></robot>",
               "tip", "tool link 'tip'");
  expect_error("<robot name='r'><link name='a'></robot>", "a", "urdfdom");
}

}  // namespace rigid_body_test
}  // namespace controller
