// The controller's model from the URDF against MuJoCo's model of the generated scene.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "controller/rigid_body.h"
#include "sim/plant/plant_model.h"
#include "sim/plant/scene.h"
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
  EXPECT_EQ(m->nu, 7);
  for (const char* camera : {"overview", "side", "top"}) {
    EXPECT_GE(mj_name2id(m.get(), mjOBJ_CAMERA, camera), 0) << camera;
  }
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_GEOM, "whiteboard"), 0);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_BODY, "pen_tip"), 0);
  EXPECT_NEAR(m->actuator_ctrlrange[2 * 5 + 1], 40.0, 1e-12);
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
// bit, under the motors and under a push.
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
    for (int i = 0; i < m->nu; ++i) d->ctrl[i] = 3.0 * std::sin(i + 1.0);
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
  const int tip = mj_name2id(m.get(), mjOBJ_BODY, "pen_tip");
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
    EXPECT_LT((p - Eigen::Vector3d(d->xpos + 3 * tip)).norm(), 1e-9);

    controller::FrameJacobian(robot, data, robot.tool, J);
    mj_jac(m.get(), d.get(), jacp.data(), jacr.data(), d->xpos + 3 * tip, tip);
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

TEST(ModelVsMuJoCo, ImportedUrdfKeepsEveryLinkAsABody) {
  const std::shared_ptr<const mjModel> m = ImportUrdf(SourcePath("models/iiwa14_pen.urdf"));
  for (const char* body : {"iiwa_link_7", "media_flange", "pen_holder", "marker", "pen_tip"}) {
    EXPECT_GE(mj_name2id(m.get(), mjOBJ_BODY, body), 0) << body;
  }
}

}  // namespace model_vs_mujoco_test
}  // namespace sim
