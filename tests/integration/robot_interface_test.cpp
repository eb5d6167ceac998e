// The realistic robot interface, one effect at a time (sim/plant/simulated_robot.h): each changes
// what it must and nothing else. And the profiles that switch them on (sim/experiment/profile.h).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "controller/damped_least_squares.h"
#include "sim/experiment/profile.h"
#include "sim/experiment/rollout.h"
#include "sim/experiment/run.h"
#include "sim/experiment/scenario_reader.h"
#include "sim/plant/plant_model.h"
#include "sim/plant/simulated_robot.h"
#include "support/process.h"
#include "support/source_paths.h"

namespace sim {
namespace robot_interface_test {

const std::string kSource = testing_support::kSourceDir;

// case I with exact sensors (no noise, no quantization), and the given settings
Scenario Quiet(std::vector<std::string> settings) {
  for (const char* s : {"simulation.noise.q_std_rad=0", "simulation.noise.q_quantum_rad=0",
                        "simulation.noise.qd_std_rad_s=0", "simulation.noise.tau_std_nm=0",
                        "simulation.noise.tau_quantum_nm=0"}) {
    settings.push_back(s);
  }
  return LoadScenario(kSource + "/scenarios/case_1.yaml", settings);
}

// the plant of a scenario, held at its start posture or moved by `commands`
struct Bench {
  explicit Bench(const Scenario& scenario)
      : s(scenario),
        robot(controller::LoadUrdf(s.robot.urdf, s.robot.tool_link)),
        plant(BuildPlant(s, robot, SceneFor(s, robot))),
        sim(plant.scene.get(), plant.model, s.plant_settings(), {}, 1, plant.own.get()) {
    sim.Reset(s.robot.start_q);
  }
  controller::Command Hold() const { return {sim.motor_q(), Eigen::VectorXd::Zero(robot.n)}; }
  Scenario s;
  controller::RobotModel robot;
  Plant plant;
  SimulatedRobot sim;
};

// joint 4 commanded to move at 0.02 rad/s from period 10 on; its true positions, period by period
std::vector<double> StepResponse(const Scenario& s, int periods) {
  Bench b(s);
  controller::Command c = b.Hold();
  std::vector<double> q4;
  for (int k = 0; k < periods; ++k) {
    if (k >= 10) {
      c.qd(3) = 0.02;
      c.q(3) += 0.02 * s.simulation.control_period_s;
    }
    EXPECT_TRUE(b.sim.Advance(c)) << b.sim.failure();
    q4.push_back(b.sim.q()(3));
  }
  return q4;
}

TEST(Latency, DelaysTheJointsResponseByItsWholePeriods) {
  const std::vector<double> now = StepResponse(Quiet({}), 60);
  for (int delay : {1, 3}) {
    const std::vector<double> later =
        StepResponse(Quiet({"interface.command_delay_periods=" + std::to_string(delay)}), 60);
    // the same motion, `delay` periods later; nothing moves before
    for (int k = 0; k + delay < 60; ++k) {
      EXPECT_NEAR(later[k + delay] - later[0], now[k] - now[0], 1e-9) << "period " << k;
    }
    EXPECT_GT(std::abs(now[30] - now[0]), 2e-4);
  }
}

TEST(Latency, DelaysTheResponseToAPushByItsPeriods) {
  // case III's pushes: the time from each push's start to the joints' response, as in the paper
  auto delay = [](int periods) {
    const Scenario s = LoadScenario(kSource + "/scenarios/case_3.yaml",
                                    {"interface.command_delay_periods=" + std::to_string(periods)});
    RunOptions o;
    o.write = false;
    return RunScenario(s, o).summary.figures.response_delay_mean_s;
  };
  const double now = delay(0), later = delay(10);
  EXPECT_GT(now, 0.0);
  // the law's motion comes 10 periods later; the servo's own give (the push bends the arm
  // against its stiffness at once) does not wait, so the delay grows by a little less
  EXPECT_GT(later - now, 0.5 * 10 * 0.002);
  EXPECT_LT(later - now, 10 * 0.002 + 0.004);
}

TEST(ElasticJoints, MotorAndLinkDifferByTheSpringsTorqueOverItsStiffness) {
  const double K = 10000.0;
  Bench b(Quiet({"interface.joint_stiffness_nm_rad=" + std::to_string(K)}));
  const controller::Command hold = b.Hold();
  for (int k = 0; k < 500; ++k) ASSERT_TRUE(b.sim.Advance(hold)) << b.sim.failure();
  controller::Measurement m{0.0, Eigen::VectorXd(7), Eigen::VectorXd(7), Eigen::VectorXd(7)};
  b.sim.Measure(&m);
  const Eigen::VectorXd twist = b.sim.motor_q() - b.sim.q();
  for (int i = 0; i < 7; ++i) {
    EXPECT_NEAR(twist(i), m.tau(i) / K, 1e-9) << "joint " << i + 1;
    EXPECT_DOUBLE_EQ(m.q(i), b.sim.motor_q()(i));  // the encoders are on the motors
  }
  // gravity winds joints 2 and 4 up by a measurable angle: tens of N m over 1e4 N m/rad
  EXPECT_GT(std::abs(twist(1)), 1e-3);
  EXPECT_GT(std::abs(twist(3)), 1e-3);
  // and the link carries its weight through the spring: the sensor reads the bias forces
  const mjData* d = b.sim.data();
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(m.tau(i), d->qfrc_bias[i], 1e-3) << "joint " << i + 1;
}

TEST(ElasticJoints, TheMotorsMoveAsTheirEquationSays) {
  // one physics step a period, so that each period shows one step of the motors: the encoders'
  // positions and speeds, the servo's torque and the spring's (the sensor) must satisfy
  // theta' = theta + h thetad' and B (thetad' - thetad) / h = tau_m - tau_s - d thetad' - f(thetad)
  // (D below is the springs' damping)
  const double h = 0.0005;
  const Scenario s =
      Quiet({"interface.joint_stiffness_nm_rad=10000", "interface.joint_damping_nm_s_rad=20",
             "simulation.control_period_s=0.0005"});
  Bench b(s);
  const Eigen::VectorXd B = b.plant.model.Column(&PlantJoint::armature);
  const Eigen::VectorXd d = b.plant.model.Column(&PlantJoint::damping);
  const Eigen::VectorXd f = b.plant.model.Column(&PlantJoint::friction);
  const double D = 20.0;
  controller::Command c = b.Hold();
  Eigen::VectorXd link_qd = b.sim.qd();
  controller::Measurement before{0.0, Eigen::VectorXd(7), Eigen::VectorXd(7), Eigen::VectorXd(7)};
  controller::Measurement after = before;
  b.sim.Measure(&before);
  double largest_motion = 0.0;
  for (int k = 0; k < 400; ++k) {
    c.qd.setConstant(k < 200 ? 0.05 : -0.05);  // the motors driven, and the links swinging
    c.q += h * c.qd;
    ASSERT_TRUE(b.sim.Advance(c)) << b.sim.failure();
    b.sim.Measure(&after);
    for (int i = 0; i < 7; ++i) {
      EXPECT_NEAR(after.q(i) - before.q(i), h * after.qd(i), 1e-12) << "joint " << i + 1;
      const double friction = -d(i) * after.qd(i) - f(i) * std::tanh(before.qd(i) / 0.01);
      // the motor feels the spring at the link's speed before the step, the link (and the
      // sensor) after it: MuJoCo integrates the link's share of the damping implicitly
      const double spring = after.tau(i) + D * (b.sim.qd()(i) - link_qd(i));
      const double balance = b.sim.tau_motor()(i) - spring + friction;
      EXPECT_NEAR(B(i) * (after.qd(i) - before.qd(i)) / h, balance,
                  1e-6 * (1.0 + std::abs(balance)))
          << "joint " << i + 1 << ", step " << k;
    }
    largest_motion = std::max(largest_motion, (b.sim.motor_q() - b.sim.q()).cwiseAbs().maxCoeff());
    before = after;
    link_qd = b.sim.qd();
  }
  EXPECT_GT(largest_motion, 1e-4);  // the springs did work
}

TEST(ElasticJoints, NeedTheRotorsInertia) {
  Scenario s = Quiet({"interface.joint_stiffness_nm_rad=10000"});
  const controller::RobotModel robot = controller::LoadUrdf(s.robot.urdf, s.robot.tool_link);
  SceneParams rigid = SceneFor(s, robot);
  rigid.rotor_on_link = true;  // the rotors on the links and on the motors: twice
  const Plant plant = BuildPlant(s, robot, rigid);
  EXPECT_THROW(SimulatedRobot(plant.scene.get(), plant.model, s.plant_settings(), {}, 1),
               std::runtime_error);
}

TEST(TorqueOffset, ShowsInTheSensorsAndInTheObserversEstimate) {
  const Eigen::VectorXd offset =
      (Eigen::VectorXd(7) << 0.64, -0.64, 0.35, -0.35, 0.22, -0.08, 0.08).finished();
  const Scenario s =
      Quiet({"simulation.noise.tau_offset_nm=[0.64, -0.64, 0.35, -0.35, 0.22, "
             "-0.08, 0.08]",
             "simulation.duration_s=2"});
  const Scenario clean = Quiet({"simulation.duration_s=2"});
  const controller::RobotModel robot = controller::LoadUrdf(s.robot.urdf, s.robot.tool_link);
  auto estimate = [&](const Scenario& sc) {
    const Plant plant = BuildPlant(sc, robot, SceneFor(sc, robot));
    TraceSink sink(sc, robot.n);
    EXPECT_EQ(RunRollout(sc, robot, plant, {}, {}, 1, {&sink}), "ok");
    const int n = sink.trace.size;
    return Eigen::VectorXd(sink.trace.tau_ext_hat.middleRows(n / 2, n / 2).colwise().mean());
  };
  // the link's dynamics are unchanged, the sensors read tau + offset: the observer sees -offset
  const Eigen::VectorXd shift = estimate(s) - estimate(clean);
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(shift(i), -offset(i), 0.02) << "joint " << i + 1;
}

TEST(OwnModelFeedforward, LeavesTheModelErrorToTheServosStiffness) {
  // a plant 10 % heavier than the URDF: the servo's own model feeds forward the URDF's gravity,
  // and the servo's stiffness takes the rest: q sags by (g_true - g_own) / kp
  const Scenario exact = Quiet({"plant.link_mass_scale=1.1"});
  const Scenario own = Quiet({"plant.link_mass_scale=1.1", "interface.feedforward=own_model"});
  Bench a(exact), b(own);
  const controller::Command hold = a.Hold();
  for (int k = 0; k < 1000; ++k) {
    ASSERT_TRUE(a.sim.Advance(hold));
    ASSERT_TRUE(b.sim.Advance(hold));
  }
  const Eigen::VectorXd g_true = Eigen::Map<const Eigen::VectorXd>(b.sim.data()->qfrc_bias, 7);
  const Eigen::VectorXd sag = b.sim.q() - hold.q;
  for (int i : {1, 3}) {  // the joints gravity loads
    const double predicted = -(g_true(i) - g_true(i) / 1.1) / b.s.robot.servo.kp(i);
    EXPECT_NEAR(sag(i), predicted, 0.1 * std::abs(predicted)) << "joint " << i + 1;
    EXPECT_GT(std::abs(predicted), 1e-5);
    EXPECT_LT(std::abs(a.sim.q()(i) - hold.q(i)), 0.02 * std::abs(predicted));  // exact: none
  }
}

TEST(ModelMismatch, ScalesTheLinksTheToolAndTheFriction) {
  const Scenario base = Quiet({});
  const Scenario changed = Quiet({"plant.link_mass_scale=[1, 1.1, 1, 1, 1, 1, 0.9]",
                                  "plant.tool_mass_scale=1.2", "plant.friction_scale=1.5"});
  const controller::RobotModel robot = controller::LoadUrdf(base.robot.urdf, base.robot.tool_link);
  const Plant a = BuildPlant(base, robot, SceneFor(base, robot));
  const Plant b = BuildPlant(changed, robot, SceneFor(changed, robot));
  auto mass = [](const Plant& p, const char* body) {
    return p.scene->body_mass[mj_name2id(p.scene.get(), mjOBJ_BODY, body)];
  };
  EXPECT_NEAR(mass(b, "iiwa_link_2") / mass(a, "iiwa_link_2"), 1.1, 1e-12);
  EXPECT_NEAR(mass(b, "iiwa_link_1") / mass(a, "iiwa_link_1"), 1.0, 1e-12);
  // the tool's links are folded into the last link's body (scene.h): the link's mass scaled by
  // 0.9, the tool's by 1.2
  const std::shared_ptr<const mjModel> urdf = ImportUrdf(base.plant.urdf);
  auto link = [&](const char* body) {
    return urdf->body_mass[mj_name2id(urdf.get(), mjOBJ_BODY, body)];
  };
  const double tool = link("media_flange") + link("pen_holder") + link("marker") + link("pen_tip");
  EXPECT_GT(tool, 0.4);
  EXPECT_NEAR(mass(a, "iiwa_link_7"), link("iiwa_link_7") + tool, 1e-12);
  EXPECT_NEAR(mass(b, "iiwa_link_7"), 0.9 * link("iiwa_link_7") + 1.2 * tool, 1e-12);
  for (int i = 0; i < 7; ++i) {
    EXPECT_NEAR(b.model.joints[i].damping, 1.5 * a.model.joints[i].damping, 1e-12);
    EXPECT_NEAR(b.model.joints[i].friction, 1.5 * a.model.joints[i].friction, 1e-12);
  }
  // the controller's own model, which the servo's feedforward uses, is the URDF's
  const Scenario own = Quiet({"plant.link_mass_scale=1.1", "interface.feedforward=own_model"});
  const Plant c = BuildPlant(own, robot, SceneFor(own, robot));
  ASSERT_NE(c.own, nullptr);
  EXPECT_NEAR(
      mass(c, "iiwa_link_2") / c.own->body_mass[mj_name2id(c.own.get(), mjOBJ_BODY, "iiwa_link_2")],
      1.1, 1e-12);
}

// the paper's variant (scenarios/profiles/paper_variants.yaml:constant_dls) damps by its constant
// alone, far from a singularity and near one (where the schedule, were it left on, would add to it)
TEST(ConstantDamping, ThePapersVariantIsTheDampedInverseOf27Everywhere) {
  const Scenario s = LoadScenario(
      kSource + "/scenarios/case_3.yaml",
      WithProfile(ReadProfile(kSource + "/scenarios/profiles/paper_variants.yaml:constant_dls"),
                  {}));
  const controller::DlsParams& p = s.controller.dls;
  ASSERT_DOUBLE_EQ(p.lambda, 0.04);
  ASSERT_GT(p.epsilon, 0.01);  // (the cases' threshold: the near case below is under it)
  // J = diag(1, 0.5, sigma) times three orthonormal rows
  Eigen::MatrixXd A(7, 7);
  for (int i = 0; i < 7; ++i) {
    for (int j = 0; j < 7; ++j) A(i, j) = std::sin(1.0 + 3.0 * i + 7.0 * j);
  }
  const Eigen::MatrixXd V = Eigen::HouseholderQR<Eigen::MatrixXd>(A).householderQ();
  for (const double sigma : {0.3, 0.01}) {
    const Eigen::MatrixXd J =
        Eigen::Vector3d(1.0, 0.5, sigma).asDiagonal() * V.leftCols(3).transpose();
    controller::DampedPseudoInverse dls(3);
    Eigen::MatrixXd J_star(7, 3);
    const controller::DlsInfo info = dls.Compute(J, p, J_star);
    const Eigen::MatrixXd expected =
        J.transpose() *
        (J * J.transpose() + 0.04 * 0.04 * Eigen::MatrixXd::Identity(3, 3)).inverse();
    EXPECT_LT((J_star - expected).norm(), 1e-10) << "sigma_min " << sigma;
    EXPECT_NEAR(info.sigma_min, sigma, 1e-12);
    EXPECT_DOUBLE_EQ(info.lambda, 0.04) << "sigma_min " << sigma;
  }
}

std::string WriteFile(const std::string& name, const std::string& text) {
  const std::string path = testing_support::TempPath(name).string();
  std::ofstream(path) << text;
  return path;
}

TEST(Profiles, ApplyTheirGroupsBeforeTheCommandLine) {
  const std::string file = kSource + "/scenarios/profiles/realistic.yaml";
  const Profile all = ReadProfile(file);
  EXPECT_EQ(all.groups,
            (std::vector<std::string>{"latency", "servo", "elasticity", "mismatch", "sensors"}));
  const Profile one = ReadProfile(file + ":latency");
  ASSERT_EQ(one.assignments, (std::vector<std::string>{"interface.command_delay_periods=1"}));
  EXPECT_EQ(one.name, "realistic:latency");
  // the command line's setting of a key wins
  const std::vector<std::string> merged =
      WithProfile(one, {"interface.command_delay_periods=2", "simulation.seed=3"});
  EXPECT_EQ(merged,
            (std::vector<std::string>{"interface.command_delay_periods=2", "simulation.seed=3"}));
  const Scenario s = LoadScenario(kSource + "/scenarios/case_3.yaml", WithProfile(all, {}));
  EXPECT_EQ(s.interface.command_delay_periods, 1);
  EXPECT_EQ(s.interface.feedforward, Feedforward::kOwnModel);
  EXPECT_TRUE(s.interface.elastic());
  EXPECT_DOUBLE_EQ(s.plant.tool_mass_scale, 1.2);
  EXPECT_DOUBLE_EQ(s.simulation.noise.tau_offset_nm(0), 0.64);
}

TEST(Profiles, RefuseWhatTheyCannotApply) {
  auto message = [](const std::string& spec) {
    try {
      ReadProfile(spec);
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string file = kSource + "/scenarios/profiles/realistic.yaml";
  EXPECT_NE(message(file + ":latenc").find("no group 'latenc' (the groups: latency, servo"),
            std::string::npos);
  EXPECT_NE(message("/nonexistent/profile.yaml").find("cannot open"), std::string::npos);
  EXPECT_NE(message(kSource + "/scenarios/profiles/realistic.yaml:latency,latency")
                .find("group 'latency' named twice"),
            std::string::npos);
  const std::string twice = WriteFile("profile_twice.yaml",
                                      "a:\n  simulation.seed: 1\nb:\n"
                                      "  simulation.seed: 2\n");
  EXPECT_NE(message(twice).find("profile_twice.yaml:4: 'simulation.seed': set twice"),
            std::string::npos)
      << message(twice);
  const std::string flat = WriteFile("profile_flat.yaml", "simulation.seed: 1\n");
  EXPECT_NE(message(flat).find("group 'simulation.seed': expected a mapping"), std::string::npos);
  // a key the scenario does not have is the scenario reader's refusal, as with --set
  const Profile bad{"x", "x.yaml", {"g"}, {"interface.delay=1"}};
  EXPECT_THROW(LoadScenario(kSource + "/scenarios/case_3.yaml", WithProfile(bad, {})),
               ScenarioError);
  // a value out of range names the profile that gave it, not a --set
  const std::string late =
      WriteFile("profile_late.yaml", "latency:\n  interface.command_delay_periods: -2\n");
  std::string refused;
  try {
    LoadScenario(kSource + "/scenarios/case_3.yaml", WithProfile(ReadProfile(late), {}));
  } catch (const ScenarioError& e) {
    refused = e.what();
  }
  // a number in quotes is text, refused as in a scenario (not read as the number); quoted text
  // stays text
  const std::string quoted =
      WriteFile("profile_quoted.yaml",
                "law:\n  tasks.1.Cd: \"60\"\n  interface.feedforward: \"own_model\"\n"
                "list:\n  plant.link_mass_scale: [1, \"1.1\", 1, 1, 1, 1, 1]\n");
  for (const auto& [group, key] :
       {std::pair{"law", "tasks.1.Cd"}, std::pair{"list", "plant.link_mass_scale"}}) {
    std::string said;
    try {
      LoadScenario(kSource + "/scenarios/case_3.yaml",
                   WithProfile(ReadProfile(quoted + ":" + group), {}));
    } catch (const ScenarioError& e) {
      said = e.what();
    }
    EXPECT_NE(said.find(std::string("'") + key + "': expected"), std::string::npos) << said;
    EXPECT_NE(said.find("in quotes, which YAML reads as text"), std::string::npos) << said;
  }
  const Profile text = ReadProfile(quoted + ":law");
  EXPECT_EQ(text.assignments.back(), "interface.feedforward=own_model");
  // (its file, line and group)
  EXPECT_NE(refused.find("case_3.yaml: profile " + late +
                         ":2, group 'latency': 'interface.command_delay_periods': expected a "
                         "whole number"),
            std::string::npos)
      << refused;
  EXPECT_EQ(refused.find("--set"), std::string::npos) << refused;
}

TEST(InterfaceSettings, OutOfRangeValuesAreRefusedWithTheirKey) {
  auto message = [](const std::string& setting) {
    try {
      LoadScenario(kSource + "/scenarios/case_3.yaml", {setting});
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("interface.feedforward=ideal").find("expected exact or own_model"),
            std::string::npos);
  EXPECT_NE(message("interface.command_delay_periods=-1").find("command_delay_periods"),
            std::string::npos);
  EXPECT_NE(message("interface.joint_stiffness_nm_rad=-5").find("stiffnesses > 0"),
            std::string::npos);
  EXPECT_NE(message("interface.joint_damping_nm_s_rad=3").find("needs joint_stiffness_nm_rad"),
            std::string::npos);
  EXPECT_NE(message("plant.link_mass_scale=[1, 1]").find("one per joint"), std::string::npos);
  EXPECT_NE(message("plant.friction_scale=-1").find("friction_scale"), std::string::npos);
  EXPECT_NE(message("plant.urdf=missing.urdf").find("does not exist"), std::string::npos);
  EXPECT_NE(message("simulation.noise.tau_offset_nm=1000").find("tau_offset_nm"),
            std::string::npos);
}

}  // namespace robot_interface_test
}  // namespace sim
