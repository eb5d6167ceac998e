// The controller's model from the URDF against MuJoCo's model of the generated scene.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>

#include "controller/parameter_error.h"
#include "controller/rigid_body.h"
#include "sim/plant/plant_model.h"
#include "sim/plant/pushes.h"
#include "sim/plant/scene.h"
#include "support/process.h"
#include "support/source_paths.h"
#include "test_robot.h"

namespace sim {
namespace model_vs_mujoco_test {

using testing_support::Iiwa;
using testing_support::RandomConfiguration;
using testing_support::RandomVector;
using testing_support::SourcePath;

ModelPtr Scene() {
  return CompileXml(ComposeSceneXml(ReadPlantModel(SourcePath("models/iiwa14_pen.urdf"), "pen_tip"),
                                    SceneParams{}),
                    "scene");
}

TEST(ModelVsMuJoCo, SceneLoadsWithoutWarningsWithTheRobotCamerasAndBoard) {
  const ModelPtr m = Scene();
  EXPECT_EQ(m->nv, 7);
  EXPECT_EQ(m->nu, 0);  // the drives apply their torques (simulated_robot.h)
  for (const char* camera : {"overview", "side", "top"}) {
    EXPECT_GE(mj_name2id(m.get(), mjOBJ_CAMERA, camera), 0) << camera;
  }
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_GEOM, "whiteboard"), 0);
  EXPECT_GE(FindLink(m.get(), "pen_tip").body, 0);
  EXPECT_NEAR(m->dof_armature[0], Iiwa().armature(0), 1e-12);
}

// The scenes compile from a virtual file system on fresh zero pages (scene.cpp), not cleared by
// mj_defaultVFS: the same, as long as a cleared mjVFS is all zero bytes
TEST(Scene, MuJoCosEmptyVirtualFileSystemIsAllZeroBytes) {
  std::vector<unsigned char> bytes(sizeof(mjVFS), 0xab);
  mj_defaultVFS(reinterpret_cast<mjVFS*>(bytes.data()));
  EXPECT_EQ(std::count(bytes.begin(), bytes.end(), 0), static_cast<long>(bytes.size()));
  // and compiles from it, one after another, work
  const std::string urdf = std::string(testing_support::kSourceDir) + "/models/iiwa14_pen.urdf";
  for (int i = 0; i < 3; ++i) EXPECT_EQ(ReadPlantModel(urdf, "pen_tip").n(), 7);
}

// A scene no one renders is compiled without what only frames need (the textures, the visuals,
// the floor and the table, the lights and the cameras): the same physics, step for step, to the
// bit, under joint torques and under a push.
TEST(ModelVsMuJoCo, TheSceneNoOneDrawsSimulatesTheSame) {
  SceneParams bare;
  bare.drawn = false;
  const ModelPtr drawn = Scene();
  const ModelPtr plain = CompileXml(
      ComposeSceneXml(ReadPlantModel(SourcePath("models/iiwa14_pen.urdf"), "pen_tip"), bare),
      "scene");
  EXPECT_EQ(drawn->ntex, 2);
  EXPECT_EQ(plain->ntex, 0);
  EXPECT_EQ(plain->ncam, 0);
  EXPECT_EQ(plain->nlight, 0);
  EXPECT_EQ(plain->ngeom, 1);  // the board
  EXPECT_GT(drawn->ngeom, 20);
  const DataPtr a(mj_makeData(drawn.get())), b(mj_makeData(plain.get()));
  for (mjData* d : {a.get(), b.get()}) {
    const mjModel* m = d == a.get() ? drawn.get() : plain.get();
    for (int i = 0; i < m->nv; ++i) d->qfrc_applied[i] = 3.0 * std::sin(i + 1.0);
    const int elbow = mj_name2id(m, mjOBJ_BODY, "iiwa_link_4");
    for (int k = 0; k < 2000; ++k) {
      d->xfrc_applied[6 * elbow + 1] = k < 500 ? 40.0 : 0.0;
      mj_step(m, d);
    }
  }
  for (int i = 0; i < drawn->nq; ++i) {
    EXPECT_EQ(a->qpos[i], b->qpos[i]) << i;
    EXPECT_EQ(a->qvel[i], b->qvel[i]) << i;
  }
  EXPECT_GT(std::abs(a->qpos[0] - drawn->qpos0[0]), 1e-3);  // it moved
}

TEST(PlantModel, ReadsTheSameDrivesAndLimitsAsTheControllersModelFromTheSameUrdf) {
  // the plant reads its URDF on its own; from the same file it must agree with the controller
  const controller::RobotModel& robot = Iiwa();
  const PlantModel plant = ReadPlantModel(SourcePath("models/iiwa14_pen.urdf"), "pen_tip");
  ASSERT_EQ(plant.n(), robot.n);
  for (int i = 0; i < robot.n; ++i) {
    const PlantJoint& j = plant.joints[i];
    EXPECT_EQ(j.name, robot.joint_names[i]);
    EXPECT_EQ(j.lower, robot.limits[i].lower) << j.name;
    EXPECT_EQ(j.upper, robot.limits[i].upper) << j.name;
    EXPECT_EQ(j.velocity, robot.limits[i].velocity) << j.name;
    EXPECT_EQ(j.effort, robot.limits[i].effort) << j.name;
    EXPECT_EQ(j.damping, robot.damping(i)) << j.name;
    EXPECT_EQ(j.friction, robot.friction(i)) << j.name;
    EXPECT_EQ(j.armature, robot.armature(i)) << j.name;
    EXPECT_GT(j.armature, 1.0) << j.name;  // the rotor inertias are there (1.16 to 3.38 kg m^2)
  }
}

TEST(ModelVsMuJoCo, KinematicsAndDynamicsAgreeAtSeededStates) {
  const controller::RobotModel& robot = Iiwa();
  const ModelPtr m = Scene();
  DataPtr d(mj_makeData(m.get()));
  controller::RobotData data(robot);
  const LinkFrame tip = FindLink(m.get(), "pen_tip");
  std::mt19937_64 rng(2022);
  Eigen::MatrixXd J(6, 7), M(7, 7);
  Eigen::VectorXd bias(7);
  Eigen::Matrix<double, 3, 7, Eigen::RowMajor> jacp, jacr;
  Eigen::Matrix<double, 7, 7, Eigen::RowMajor> M_mj;
  for (int trial = 0; trial < 120; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(robot, rng);
    const Eigen::VectorXd qd = RandomVector(7, 2.0, rng);
    for (int i = 0; i < 7; ++i) d->qpos[i] = q(i), d->qvel[i] = qd(i);
    mj_forward(m.get(), d.get());

    controller::ForwardKinematics(robot, data, q);
    controller::ForwardVelocities(robot, data, qd);
    const Eigen::Vector3d p = controller::FramePose(data, robot.tool).translation();
    EXPECT_LT((p - tip.position(d.get())).norm(), 1e-9);

    controller::FrameJacobian(robot, data, robot.tool, J);
    mj_jac(m.get(), d.get(), jacp.data(), jacr.data(), tip.position(d.get()).data(), tip.body);
    EXPECT_LT((J.topRows<3>() - jacp).norm(), 1e-9);
    EXPECT_LT((J.bottomRows<3>() - jacr).norm(), 1e-9);

    controller::MassMatrix(robot, data, M);
    M.diagonal() += robot.armature;
    mj_fullM(m.get(), M_mj.data(), d->qM);
    EXPECT_LT((M - M_mj).norm() / M_mj.norm(), 1e-8);

    controller::InverseDynamics(robot, data, qd, Eigen::VectorXd::Zero(7), true, bias);
    const Eigen::Map<const Eigen::VectorXd> bias_mj(d->qfrc_bias, 7);
    EXPECT_LT((bias - bias_mj).norm() / bias_mj.norm(), 1e-8);
  }
}

// The observer's own terms against MuJoCo: the momentum p = M q̇, C(q, q̇)ᵀ q̇ (the gradient of the
// kinetic energy ½ q̇ᵀ M(q) q̇ in q, from MuJoCo's mass matrix by central differences) and g (the
// bias forces at rest); the link-side M, without the rotors' armature, whose energy does not
// depend on q
TEST(ModelVsMuJoCo, TheObserversMomentumCoriolisAndGravityAgreeAtSeededStates) {
  const controller::RobotModel& robot = Iiwa();
  const ModelPtr m = Scene();
  DataPtr d(mj_makeData(m.get()));
  controller::RobotData data(robot);
  std::mt19937_64 rng(2023);
  Eigen::Matrix<double, 7, 7, Eigen::RowMajor> M_mj;
  Eigen::VectorXd p(7), coriolis_T_qd(7), g(7);
  auto mass_matrix = [&](const Eigen::VectorXd& q) {
    for (int i = 0; i < 7; ++i) d->qpos[i] = q(i), d->qvel[i] = 0.0;
    mj_forward(m.get(), d.get());
    mj_fullM(m.get(), M_mj.data(), d->qM);
    return Eigen::MatrixXd(M_mj);
  };
  for (int trial = 0; trial < 30; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(robot, rng);
    const Eigen::VectorXd qd = RandomVector(7, 2.0, rng);
    controller::ForwardKinematics(robot, data, q);
    controller::ForwardVelocities(robot, data, qd);
    controller::MomentumAndCoriolis(robot, data, p, coriolis_T_qd);
    controller::Gravity(robot, data, g);

    const Eigen::MatrixXd M = mass_matrix(q);  // (q̇ = 0: the bias forces are g alone)
    const Eigen::Map<const Eigen::VectorXd> g_mj(d->qfrc_bias, 7);
    EXPECT_LT((g - g_mj).norm() / g_mj.norm(), 1e-8) << trial;
    const Eigen::VectorXd p_mj = (M - Eigen::MatrixXd(robot.armature.asDiagonal())) * qd;
    EXPECT_LT((p - p_mj).norm() / p_mj.norm(), 1e-8) << trial;

    Eigen::VectorXd dT_dq(7);
    const double h = 1e-5;
    for (int k = 0; k < 7; ++k) {
      Eigen::VectorXd up = q, down = q;
      up(k) += h, down(k) -= h;
      const double T_up = 0.5 * qd.dot(mass_matrix(up) * qd);
      const double T_down = 0.5 * qd.dot(mass_matrix(down) * qd);
      dT_dq(k) = (T_up - T_down) / (2.0 * h);
    }
    EXPECT_LT((coriolis_T_qd - dT_dq).norm(), 1e-6 * std::max(1.0, dT_dq.norm())) << trial;
  }
}

// Where nothing touches the robot, the links fixed to another (the base, the flange, the pen
// holder, the marker, the pen tip) are folded into its body, each a site of its name at its frame,
// the body's inertia their sum: the same rigid bodies as the scene that keeps every link a body
// (a hand's, the pen's on the board), the same frames, mass matrix and bias forces to rounding.
TEST(ModelVsMuJoCo, LinksFixedToAnotherAreFoldedIntoItsBodyWithTheSameDynamics) {
  const PlantModel plant = ReadPlantModel(SourcePath("models/iiwa14_pen.urdf"), "pen_tip");
  SceneParams read, with_hand;
  read.link_sites = {"iiwa_link_0", "media_flange", "pen_holder", "marker"};
  with_hand.hands = {{0.04, "iiwa_link_4"}};
  const ModelPtr folded = CompileXml(ComposeSceneXml(plant, read), "scene");
  const ModelPtr kept = CompileXml(ComposeSceneXml(plant, with_hand), "scene");
  EXPECT_EQ(folded->nbody, 8);     // the world and the 7 links that joints move
  EXPECT_EQ(kept->nbody, 12 + 2);  // the world, the 12 links, the hand
  const std::vector<const char*> fixed = {"iiwa_link_0", "media_flange", "pen_holder", "marker",
                                          "pen_tip"};
  for (const char* link : fixed) {
    EXPECT_EQ(mj_name2id(folded.get(), mjOBJ_BODY, link), -1) << link;
    EXPECT_GE(FindLink(folded.get(), link).site, 0) << link;
    EXPECT_EQ(FindLink(kept.get(), link).site, -1) << link;
  }
  EXPECT_EQ(FindLink(folded.get(), "iiwa_link_0").body, 0);
  EXPECT_EQ(FindLink(folded.get(), "marker").body,
            mj_name2id(folded.get(), mjOBJ_BODY, "iiwa_link_7"));

  EXPECT_EQ(FindLink(folded.get(), "iiwa_link_9").body, -1);
  EXPECT_NEAR(folded->body_mass[FindLink(folded.get(), "marker").body],
              kept->body_mass[mj_name2id(kept.get(), mjOBJ_BODY, "iiwa_link_7")] +
                  kept->body_mass[mj_name2id(kept.get(), mjOBJ_BODY, "media_flange")] +
                  kept->body_mass[mj_name2id(kept.get(), mjOBJ_BODY, "pen_holder")] +
                  kept->body_mass[mj_name2id(kept.get(), mjOBJ_BODY, "marker")] +
                  kept->body_mass[mj_name2id(kept.get(), mjOBJ_BODY, "pen_tip")],
              1e-12);
  SceneParams on_board;
  on_board.pen_tip_radius_m = 0.0025;
  EXPECT_EQ(CompileXml(ComposeSceneXml(plant, on_board), "scene")->nbody, 12 + 1);
  // a folded link whose frame is not read has no site; the tool's always has one
  const ModelPtr plain = Scene();
  EXPECT_EQ(plain->nsite, 1);
  EXPECT_GE(FindLink(plain.get(), "pen_tip").site, 0);
  EXPECT_EQ(FindLink(plain.get(), "marker").body, -1);

  const DataPtr a(mj_makeData(folded.get())), b(mj_makeData(kept.get()));
  std::mt19937_64 rng(7);
  Eigen::Matrix<double, 7, 7, Eigen::RowMajor> Ma, Mb;
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(Iiwa(), rng);
    const Eigen::VectorXd qd = RandomVector(7, 2.0, rng);
    for (mjData* d : {a.get(), b.get()}) {
      for (int i = 0; i < 7; ++i) d->qpos[i] = q(i), d->qvel[i] = qd(i);
    }
    mj_forward(folded.get(), a.get());
    mj_forward(kept.get(), b.get());
    for (const char* link : fixed) {
      const LinkFrame fa = FindLink(folded.get(), link), fb = FindLink(kept.get(), link);
      EXPECT_LT((fa.position(a.get()) - fb.position(b.get())).norm(), 1e-14) << link;
      EXPECT_LT((fa.rotation(a.get()) - fb.rotation(b.get())).norm(), 1e-14) << link;
    }
    mj_fullM(folded.get(), Ma.data(), a->qM);
    mj_fullM(kept.get(), Mb.data(), b->qM);
    EXPECT_LT((Ma - Mb).norm() / Mb.norm(), 1e-13);
    const Eigen::Map<const Eigen::VectorXd> ba(a->qfrc_bias, 7), bb(b->qfrc_bias, 7);
    EXPECT_LT((ba - bb).norm() / bb.norm(), 1e-13);
  }
}

// A push on a folded link (the pen holder) acts where it acts on the link's own body: the same
// point, the same joint torques, the same accelerations
TEST(ModelVsMuJoCo, APushOnAFoldedLinkIsThePushOnItsOwnBody) {
  const PlantModel plant = ReadPlantModel(SourcePath("models/iiwa14_pen.urdf"), "pen_tip");
  SceneParams read, with_hand;
  read.link_sites = {"pen_holder"};
  with_hand.hands = {{0.04, "iiwa_link_4"}};
  const ModelPtr folded = CompileXml(ComposeSceneXml(plant, read), "scene");
  const ModelPtr kept = CompileXml(ComposeSceneXml(plant, with_hand), "scene");
  PushSpec push;
  push.body = "pen_holder";
  push.point_m = Eigen::Vector3d(0.01, -0.02, 0.03);
  push.force_n = Eigen::Vector3d(20.0, -35.0, 10.0);
  push.start_s = 0.0;
  push.duration_s = 1.0;
  push.profile = PushProfile::kConstant;
  Pushes on_folded(folded.get(), {push}), on_kept(kept.get(), {push});
  const DataPtr a(mj_makeData(folded.get())), b(mj_makeData(kept.get()));
  for (mjData* d : {a.get(), b.get()}) {
    for (int i = 0; i < 7; ++i) d->qpos[i] = 0.3 * std::sin(i + 1.0), d->qvel[i] = 0.1 * i;
    d->time = 0.5;
  }
  mj_forward(folded.get(), a.get());
  mj_forward(kept.get(), b.get());
  Eigen::VectorXd tau_a(7), tau_b(7);
  Eigen::Vector3d total_a, total_b;
  on_folded.Apply(a.get(), tau_a, total_a);
  on_kept.Apply(b.get(), tau_b, total_b);
  EXPECT_LT((on_folded.Active(a.get())[0].point - on_kept.Active(b.get())[0].point).norm(), 1e-14);
  EXPECT_GT(tau_b.norm(), 1.0);
  EXPECT_LT((tau_a - tau_b).norm(), 1e-12 * tau_b.norm());
  mj_forward(folded.get(), a.get());
  mj_forward(kept.get(), b.get());
  const Eigen::Map<const Eigen::VectorXd> qacc_a(a->qacc, 7), qacc_b(b->qacc, 7);
  EXPECT_LT((qacc_a - qacc_b).norm(), 1e-10 * qacc_b.norm());
  EXPECT_GT(qacc_b.norm(), 0.0);
  // a folded link no push names has no frame to push at
  const ModelPtr plain = Scene();
  const std::vector<PushSpec> pushes = {push};
  EXPECT_THROW(Pushes(plain.get(), pushes), controller::ParameterError);
}

// The same on a chain whose fixed links are turned and offset from one another (the iiwa's tool
// links only move along the last axis): a fixed mount on the base, two joints, then two fixed
// links, each with a mass.
TEST(ModelVsMuJoCo, TurnedFixedLinksAreFoldedWithTheirFramesAndInertia) {
  auto link = [](const std::string& name, double mass, const std::string& com) {
    return "<link name='" + name + "'><inertial><origin xyz='" + com + "' rpy='0.3 -0.2 0.5'/>" +
           "<mass value='" + std::to_string(mass) + "'/><inertia ixx='0.02' iyy='0.03' " +
           "izz='0.015' ixy='0.001' ixz='-0.002' iyz='0.0005'/></inertial>" +
           (name == "b" ? "<collision><geometry><box size='0.05 0.05 0.2'/></geometry></collision>"
                        : "") +
           "</link>";
  };
  auto joint = [](const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child, const std::string& origin) {
    return "<joint name='" + name + "' type='" + type + "'><parent link='" + parent +
           "'/><child link='" + child + "'/><origin " + origin + "/><axis xyz='0 0 1'/>" +
           (type == "revolute"
                ? "<limit lower='-2' upper='2' effort='100' velocity='2'/><dynamics damping='0.1'/>"
                : "") +
           "</joint>";
  };
  const std::string urdf =
      "<robot name='turned'>" + link("base", 2.0, "0 0 0.05") + link("mount", 0.5, "0 0 0.02") +
      link("a", 1.5, "0.02 0 0.1") + link("b", 1.0, "0 0.03 0.12") +
      link("holder", 0.4, "0.01 0.02 0.03") + link("tool", 0.2, "0 0 0.04") +
      joint("f0", "fixed", "base", "mount", "xyz='0.1 0 0.05' rpy='0 0 0.8'") +
      joint("j1", "revolute", "mount", "a", "xyz='0 0 0.1' rpy='0.2 0 0'") +
      joint("j2", "revolute", "a", "b", "xyz='0 0.05 0.2' rpy='1.2 0 0.3'") +
      joint("f1", "fixed", "b", "holder", "xyz='0.03 -0.02 0.25' rpy='0.4 0.7 -0.2'") +
      joint("f2", "fixed", "holder", "tool", "xyz='0.01 0.05 0.08' rpy='-0.6 0.1 0.9'") +
      "</robot>";
  const std::string path = testing_support::TempPath("turned.urdf").string();
  std::ofstream(path) << urdf;
  const PlantModel plant = ReadPlantModel(path, "tool");
  SceneParams drawn, with_hand;
  drawn.link_sites = {"mount", "holder"};
  with_hand.hands = {{0.04, "b"}};
  const ModelPtr folded = CompileXml(ComposeSceneXml(plant, drawn), "scene");
  const ModelPtr kept = CompileXml(ComposeSceneXml(plant, with_hand), "scene");
  EXPECT_EQ(folded->nbody, 3);  // the world (with the base and the mount), a, b
  ASSERT_EQ(folded->nv, 2);
  ASSERT_EQ(kept->nv, 2);
  const DataPtr a(mj_makeData(folded.get())), b(mj_makeData(kept.get()));
  Eigen::Matrix<double, 2, 2, Eigen::RowMajor> Ma, Mb;
  for (int trial = 0; trial < 20; ++trial) {
    for (mjData* d : {a.get(), b.get()}) {
      d->qpos[0] = std::sin(1.0 + trial), d->qpos[1] = std::cos(2.0 * trial);
      d->qvel[0] = 0.3 * trial - 2.0, d->qvel[1] = 1.5 - 0.2 * trial;
    }
    mj_forward(folded.get(), a.get());
    mj_forward(kept.get(), b.get());
    for (const char* name : {"mount", "holder", "tool"}) {
      const LinkFrame fa = FindLink(folded.get(), name), fb = FindLink(kept.get(), name);
      ASSERT_GE(fa.site, 0) << name;
      EXPECT_LT((fa.position(a.get()) - fb.position(b.get())).norm(), 1e-14) << name;
      EXPECT_LT((fa.rotation(a.get()) - fb.rotation(b.get())).norm(), 1e-14) << name;
    }
    mj_fullM(folded.get(), Ma.data(), a->qM);
    mj_fullM(kept.get(), Mb.data(), b->qM);
    EXPECT_LT((Ma - Mb).norm() / Mb.norm(), 1e-13);
    const Eigen::Map<const Eigen::Vector2d> ba(a->qfrc_bias), bb(b->qfrc_bias);
    EXPECT_LT((ba - bb).norm() / bb.norm(), 1e-13);
  }
}

TEST(ModelVsMuJoCo, ImportedUrdfKeepsEveryLinkAsABody) {
  const std::shared_ptr<const mjModel> m = ImportUrdf(SourcePath("models/iiwa14_pen.urdf"));
  for (const char* body : {"iiwa_link_7", "media_flange", "pen_holder", "marker", "pen_tip"}) {
    EXPECT_GE(mj_name2id(m.get(), mjOBJ_BODY, body), 0) << body;
  }
}

}  // namespace model_vs_mujoco_test
}  // namespace sim
