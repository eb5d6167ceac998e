// Runs the paper's cases through the whole testbed and checks their figures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "controller/rigid_body.h"
#include "sim/experiment/profile.h"
#include "sim/experiment/rollout.h"
#include "sim/experiment/run.h"
#include "sim/experiment/scenario_reader.h"
#include "sim/plant/plant_model.h"
#include "sim/plant/simulated_robot.h"
#include "support/allocations.h"
#include "support/process.h"
#include "support/source_paths.h"

namespace sim {
namespace case_test {

std::string Scenario(const std::string& name) {
  return std::string(testing_support::kSourceDir) + "/scenarios/" + name;
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CaseI, CommandLineRunWritesTheResultsAndIsBitIdenticalWhenRepeated) {
  const std::string out = testing_support::TempPath("case1");
  std::filesystem::remove_all(out);
  const std::string cmd = std::string(testing_support::kTestbedBinary) + " run " +
                          Scenario("case_1.yaml") + " --out " + out + " --quiet";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const std::string dir = out + "/case_I/rep_00";
  const std::string first = Slurp(dir + "/timeseries.csv");
  const nlohmann::json summary = testing_support::ReadJson(dir + "/summary.json");
  for (const char* key :
       {"case", "seed", "duration_s", "circle_error_rms_m", "circle_error_mean_m",
        "circle_error_max_m", "radial_error_rms_m", "max_velocity_ratio", "max_torque_ratio",
        "min_range_margin_rad", "wall_time_s", "realtime_factor"}) {
    EXPECT_TRUE(summary.contains(key)) << key;
  }
  EXPECT_EQ(first.substr(0, 8), "t,q1,q2,");
  EXPECT_GT(std::count(first.begin(), first.end(), '\n'), 8000);
  EXPECT_TRUE(std::filesystem::exists(dir + "/scenario.yaml"));

  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(Slurp(dir + "/timeseries.csv"), first);
  // nothing left behind: no staging directories
  for (const auto& e : std::filesystem::directory_iterator(out + "/case_I")) {
    EXPECT_EQ(e.path().filename().string().rfind(".", 0), std::string::npos) << e.path();
  }
}

// --no-timeseries (large sweeps): every other file, and the same figures, without the CSV
TEST(CommandLine, NoTimeseriesWritesTheSameFiguresWithoutTheCsv) {
  namespace fs = std::filesystem;
  const fs::path out = testing_support::TempPath("no_timeseries");
  fs::remove_all(out);
  const std::string run = std::string(testing_support::kTestbedBinary) + " run " +
                          Scenario("case_4.yaml") + " --quiet --out ";
  ASSERT_EQ(std::system((run + (out / "with").string()).c_str()), 0);
  ASSERT_EQ(std::system((run + (out / "without").string() + " --no-timeseries").c_str()), 0);
  const fs::path with = out / "with/case_IV/rep_00", without = out / "without/case_IV/rep_00";
  EXPECT_TRUE(fs::exists(with / "timeseries.csv"));
  EXPECT_FALSE(fs::exists(without / "timeseries.csv"));
  for (const char* file : {"summary.json", "scenario.yaml", "whiteboard.png"}) {
    EXPECT_TRUE(fs::exists(without / file)) << file;
  }
  nlohmann::json a = testing_support::ReadJson((with / "summary.json").string());
  nlohmann::json b = testing_support::ReadJson((without / "summary.json").string());
  for (nlohmann::json* j : {&a, &b}) {
    for (const std::string& timing : kTimingKeys) j->erase(timing);
  }
  EXPECT_EQ(a.dump(), b.dump());
  fs::remove_all(out);
}

// --no-push-free (the ablation): no push-free twin, so none of the figures against it (the run's
// and each push's displacements and responses: null or left out), every other figure the same;
// the batch passes it to its runs and its tables read such summaries
TEST(CommandLine, NoPushFreeLeavesOutTheFiguresAgainstItAndKeepsTheOthers) {
  namespace fs = std::filesystem;
  const fs::path out = testing_support::TempPath("no_push_free");
  fs::remove_all(out);
  const std::string testbed = testing_support::kTestbedBinary;
  const std::string run = testbed + " run " + Scenario("case_4.yaml") + " --quiet --out ";
  ASSERT_EQ(std::system((run + (out / "with").string() + " --no-timeseries").c_str()), 0);
  ASSERT_EQ(std::system((testbed + " batch " + Scenario("case_4.yaml") + " --reps 1 --out " +
                         (out / "without").string() + " --no-timeseries --no-push-free > /dev/null")
                            .c_str()),
            0);
  nlohmann::json a = testing_support::ReadJson((out / "with/case_IV/rep_00/summary.json").string());
  nlohmann::json b =
      testing_support::ReadJson((out / "without/case_IV/rep_00/summary.json").string());
  const std::vector<std::string> against = {"max_peak_displacement_rad",
                                            "max_settled_displacement_rad",
                                            "max_plastic_ratio",
                                            "response_delay_mean_s",
                                            "displacement_with_torque_fraction",
                                            "settled_with_torque_fraction"};
  for (const std::string& key : against) {
    ASSERT_TRUE(a.at(key).is_number()) << key;
    EXPECT_GT(a.at(key).get<double>(), 0.0) << key;
    EXPECT_TRUE(b.at(key).is_null()) << key;
  }
  const nlohmann::json peak = a.at("max_peak_displacement_rad");
  ASSERT_EQ(a.at("pushes").size(), b.at("pushes").size());
  ASSERT_GT(b.at("pushes").size(), 0u);
  for (const char* key : {"peak_displacement_rad", "settled_offset_rad", "response_delay_s",
                          "loaded_joint", "plastic_ratio"}) {
    EXPECT_TRUE(a.at("pushes")[0].contains(key)) << key;
    EXPECT_FALSE(b.at("pushes")[0].contains(key)) << key;
  }
  // the rest: the same figures, and each push's figures it has (the torques, the observer's
  // error) those of the run with its twin
  for (size_t p = 0; p < b.at("pushes").size(); ++p) {
    for (const auto& [key, value] : b.at("pushes")[p].items()) {
      EXPECT_EQ(value, a.at("pushes")[p].at(key)) << key;
    }
    EXPECT_TRUE(b.at("pushes")[p].contains("observer_rms_error_nm"));
  }
  for (nlohmann::json* j : {&a, &b}) {
    for (const std::string& timing : kTimingKeys) j->erase(timing);
    for (const std::string& key : against) j->erase(key);
    j->erase("pushes");
  }
  EXPECT_EQ(a.dump(), b.dump());
  // the batch's table has the run's other figures, and the cells of those against the push-free
  // run empty
  std::map<std::string, std::string> cell =
      testing_support::ReadCsvTable(out / "without/summary.csv").rows.at(0);
  ASSERT_TRUE(cell.count("circle_error_rms_m_mean"));
  EXPECT_NE(cell["circle_error_rms_m_mean"], "");
  for (const std::string& key : against) {
    ASSERT_TRUE(cell.count(key + "_mean")) << key;
    EXPECT_EQ(cell[key + "_mean"], "") << key;
  }
  // and a batch resumed without the flag runs it again, with its twin
  ASSERT_EQ(std::system((testbed + " batch " + Scenario("case_4.yaml") + " --reps 1 --out " +
                         (out / "without").string() + " --no-timeseries --resume > /dev/null")
                            .c_str()),
            0);
  const nlohmann::json again =
      testing_support::ReadJson((out / "without/case_IV/rep_00/summary.json").string());
  EXPECT_EQ(again.at("max_peak_displacement_rad"), peak);
  fs::remove_all(out);
}

// the same on the realistic robot (its latency, servo, elastic joints and offsets: what CI's
// second gate runs without the push-free twins): every figure not against the twin the same
TEST(CommandLine, NoPushFreeKeepsTheOtherFiguresOnTheRealisticRobot) {
  namespace fs = std::filesystem;
  const fs::path out = testing_support::TempPath("no_push_free_realistic");
  fs::remove_all(out);
  const std::string run = std::string(testing_support::kTestbedBinary) + " run " +
                          Scenario("case_5.yaml") + " --quiet --no-timeseries --profile " +
                          testing_support::kSourceDir + "/scenarios/profiles/realistic.yaml --out ";
  ASSERT_EQ(std::system((run + (out / "with").string()).c_str()), 0);
  ASSERT_EQ(std::system((run + (out / "without").string() + " --no-push-free").c_str()), 0);
  nlohmann::json a = testing_support::ReadJson((out / "with/case_V/rep_00/summary.json").string());
  nlohmann::json b =
      testing_support::ReadJson((out / "without/case_V/rep_00/summary.json").string());
  ASSERT_TRUE(a.at("max_peak_displacement_rad").is_number());
  ASSERT_TRUE(b.at("max_peak_displacement_rad").is_null());
  size_t compared = 0;
  for (const auto& [key, value] : a.items()) {
    if (b.at(key).is_null() || key == "pushes" ||
        std::find(kTimingKeys.begin(), kTimingKeys.end(), key) != kTimingKeys.end())
      continue;
    EXPECT_EQ(value, b.at(key)) << key;
    ++compared;
  }
  EXPECT_GT(compared, 20u);
  fs::remove_all(out);
}

TEST(CommandLine, BadScenarioExitsWithTwoAndWritesNothing) {
  const std::string out = testing_support::TempPath("bad");
  std::filesystem::remove_all(out);
  // a circle of 1.5 m: a valid radius that the arm cannot reach (found only with the robot)
  const auto o = testing_support::Shell(std::string(testing_support::kTestbedBinary) + " run " +
                                        Scenario("case_1.yaml") + " --out " + out +
                                        " --set circle.radius_m=1.5");
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find("'circle.radius_m': the circle leaves the robot's reach"),
            std::string::npos)
      << o.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Determinism, AnotherSeedGivesAnotherRun) {
  // the sensor noise and the pushes' jitter come from the seed: a different seed, a different run
  RunOptions options;
  options.write = false;
  const RunResult a = RunScenario(LoadScenario(Scenario("case_4.yaml")), options);
  const RunResult b =
      RunScenario(LoadScenario(Scenario("case_4.yaml"), {"simulation.seed=2"}), options);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_NE(a.summary.figures.circle_error_rms_m, b.summary.figures.circle_error_rms_m);
  EXPECT_NE(a.summary.pushes.at(0).start_s, b.summary.pushes.at(0).start_s);
  EXPECT_NE(a.summary.pushes.at(0).peak_force_n, b.summary.pushes.at(0).peak_force_n);
  EXPECT_NEAR(a.summary.figures.circle_error_rms_m, b.summary.figures.circle_error_rms_m,
              0.2 * a.summary.figures.circle_error_rms_m);  // and the same kind of run
}

}  // namespace case_test
}  // namespace sim

namespace sim {
namespace case_test {

RunResult RunQuietly(const std::string& path) {
  RunOptions options;
  options.write = false;
  return RunScenario(LoadScenario(path), options);
}

std::string Isolated(const std::string& law) {
  return std::string(testing_support::kSourceDir) + "/scenarios/isolated/" + law + ".yaml";
}

// One push, then settling: Voigt springs back, Maxwell keeps the offset its law predicts, in the
// direction the push drove it; the observer tracks the true torque and the pen keeps drawing.
void ExpectElasticAndPlastic(const std::string& voigt_file, const std::string& maxwell_file,
                             double min_voigt_peak_rad) {
  const RunResult voigt = RunQuietly(Isolated(voigt_file));
  const RunResult maxwell = RunQuietly(Isolated(maxwell_file));
  ASSERT_TRUE(voigt.ok()) << voigt.status;
  ASSERT_TRUE(maxwell.ok()) << maxwell.status;
  ASSERT_EQ(voigt.summary.pushes.size(), 1u);
  ASSERT_EQ(maxwell.summary.pushes.size(), 1u);
  const PushRecord& v = voigt.summary.pushes[0];
  const PushRecord& m = maxwell.summary.pushes[0];
  ASSERT_TRUE(v.displacement && v.plastic && m.displacement && m.plastic);
  // the push is of the paper's size: tens of newton-metres on the joint it torques most
  double peak = 0.0;
  for (double t : v.peak_tau_ext_true_nm) peak = std::max(peak, std::abs(t));
  EXPECT_GT(peak, 20.0);
  EXPECT_LT(peak, 60.0);
  // it moved the arm, and then: elastic return against plastic offset
  EXPECT_GT(v.displacement->peak_rad, min_voigt_peak_rad);
  EXPECT_LT(v.plastic->plastic_ratio, 0.1);
  EXPECT_GT(m.plastic->plastic_ratio, 0.8);
  EXPECT_LT(m.plastic->plastic_ratio, 1.2);
  const std::vector<double>& settled = m.displacement->settled_offset_rad;
  const std::vector<double>& predicted = m.plastic->predicted_offset_vector_rad;
  double dot = 0.0;
  for (size_t i = 0; i < settled.size(); ++i) dot += settled[i] * predicted[i];
  EXPECT_GT(dot, 0.0);
  EXPECT_LT(v.observer_rms_error_fraction, 0.10);
  EXPECT_LT(m.observer_rms_error_fraction, 0.10);
  EXPECT_LT(maxwell.summary.figures.circle_error_rms_m, 2e-4);
  EXPECT_LT(voigt.summary.figures.circle_error_rms_m, 2e-4);
}

TEST(IsolatedPush, TwoLevelsVoigtSpringsBackAndMaxwellKeepsThePredictedOffset) {
  ExpectElasticAndPlastic("voigt", "maxwell", 0.02);
}

// Three levels (cases V, VI): the law's null space turns with the wag; with a Kd that lets the
// law settle within a quarter of the wag's period the same holds (scenarios/isolated/*_wag.yaml).
TEST(IsolatedPush, UnderTheWagVoigtSpringsBackAndMaxwellKeepsThePredictedOffset) {
  ExpectElasticAndPlastic("voigt_wag", "maxwell_wag", 0.005);  // Kd 800: a stiffer law
}

TEST(Determinism, SameScenarioAndSeedGiveTheSameFiguresWithPushes) {
  const RunResult a = RunQuietly(Scenario("case_4.yaml"));
  const RunResult b = RunQuietly(Scenario("case_4.yaml"));
  EXPECT_EQ(a.summary.figures.circle_error_rms_m, b.summary.figures.circle_error_rms_m);
  RunSummary x = a.summary, y = b.summary;
  x.wall_time_s = y.wall_time_s = x.realtime_factor = y.realtime_factor = 0.0;
  x.render_wall_time_s = y.render_wall_time_s = 0.0;
  EXPECT_EQ(SummaryJson(x), SummaryJson(y));
}

}  // namespace case_test
}  // namespace sim

namespace sim {
namespace case_test {

std::string Case(const std::string& name) {
  return std::string(testing_support::kSourceDir) + "/scenarios/" + name;
}

RunResult RunWith(const std::string& file, const std::vector<std::string>& overrides) {
  RunOptions options;
  options.write = false;
  return RunScenario(LoadScenario(Case(file), overrides), options);
}

TEST(FailedRuns, AnUnstableServoStopsTheRunWithADiagnostic) {
  // an absurdly stiff servo: it asks for far more than its torque limit within the first period
  const RunResult r = RunWith("case_1.yaml", {"robot.servo.kp=1e9", "robot.servo.kd=1"});
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.status.rfind("limit_violation: t = ", 0), 0u) << r.status;
  EXPECT_NE(r.status.find("joint"), std::string::npos) << r.status;
  EXPECT_LT(r.summary.duration_s, 1.0);  // stopped, not run to the end
}

TEST(FailedRuns, ANonFiniteStateIsCaughtInThePeriodItAppears) {
  const sim::Scenario s = LoadScenario(Case("case_1.yaml"));
  const PlantModel model_of_plant = ReadPlantModel(s.robot.urdf, s.robot.tool_link);
  const ModelPtr model = CompileXml(ComposeSceneXml(model_of_plant, SceneParams{}), s.robot.urdf);
  SimulatedRobot plant(model.get(), model_of_plant, s.plant_settings(), {}, 1);
  plant.Reset(s.robot.start_q);
  const controller::Command hold{s.robot.start_q, Eigen::VectorXd::Zero(7)};
  ASSERT_TRUE(plant.Advance(hold));
  const_cast<mjData*>(plant.data())->qvel[2] = std::nan("");  // something went wrong
  EXPECT_FALSE(plant.Advance(hold));
  EXPECT_EQ(plant.failure().rfind("unstable: t = ", 0), 0u) << plant.failure();
  EXPECT_LT(plant.time(), 0.0041);
}

TEST(FailedRuns, ASaturatedServoIsAFailedRunNotASilentClamp) {
  // 1500 N on the wrist: joints 6 and 7 have 40 N m
  const RunResult r =
      RunWith("case_4.yaml", {"pushes.0.body=iiwa_link_6", "pushes.0.force_n=[0, 1500, 0]"});
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.status.rfind("limit_violation: t = ", 0), 0u) << r.status;
  EXPECT_NE(r.status.find("servo needs"), std::string::npos) << r.status;
  const double stop = r.summary.duration_s;
  EXPECT_GT(stop, 1.8);  // during the first push (about 2.01 s, jittered), within a period
  EXPECT_LT(stop, 2.6);
  EXPECT_EQ(r.summary.status, r.status);
}

TEST(FailedRuns, TheCommandLineExitsWithThreeAndKeepsTheFailedSummary) {
  const std::string out = testing_support::TempPath("failed");
  std::filesystem::remove_all(out);
  const std::string cmd = std::string(testing_support::kTestbedBinary) + " run " +
                          Case("case_1.yaml") + " --out " + out +
                          " --quiet --set robot.servo.kp=1e9 --set robot.servo.kd=1 > /dev/null";
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 3);
  const nlohmann::json j = testing_support::ReadJson(out + "/case_I/rep_00/summary.json");
  EXPECT_EQ(j["status"].get<std::string>().rfind("limit_violation", 0), 0u);
}

}  // namespace case_test
}  // namespace sim

namespace sim {
namespace case_test {

// The stress set (tests/stress/): pushes three times the paper's, pushes on the wrist, a start
// near a singularity and one 10 deg from a joint limit. Every run keeps every limit, its joints
// stay at or below their speed limits, the acceleration limits are never overridden, and the pen
// still draws the circle (measured: RMS 1.3e-5 to 4.7e-5 m, largest error 1.8e-4 m).
TEST(Stress, EveryRunKeepsEveryLimitAndDrawsTheCircle) {
  namespace fs = std::filesystem;
  int runs = 0;
  for (const auto& e :
       fs::directory_iterator(fs::path(testing_support::kSourceDir) / "tests" / "stress")) {
    RunOptions options;
    options.write = false;
    const RunResult r = RunScenario(LoadScenario(e.path().string()), options);
    ++runs;
    ASSERT_TRUE(r.ok()) << e.path() << ": " << r.status;
    const RunFigures& f = r.summary.figures;
    EXPECT_LE(f.max_velocity_ratio, 1.0) << e.path();
    EXPECT_LE(f.max_measured_velocity_ratio, 1.0) << e.path();
    EXPECT_LE(f.max_torque_ratio, 1.0) << e.path();
    EXPECT_GT(f.min_range_margin_rad, 0.0) << e.path();
    EXPECT_EQ(f.acceleration_overridden_periods, 0.0) << e.path();
    EXPECT_DOUBLE_EQ(f.main_task_min_scale, 1.0) << e.path();
    EXPECT_LT(f.circle_error_rms_m, 1e-4) << e.path();
    EXPECT_GT(f.circle_error_rms_m, 5e-6) << e.path();
    EXPECT_LT(f.circle_error_max_m, 4e-4) << e.path();
  }
  EXPECT_EQ(runs, 6);
}

}  // namespace case_test
}  // namespace sim

namespace sim {
namespace case_test {

// runs a scenario and keeps its trace in memory (full precision, before the CSV's rounding)
TraceSink RolloutOf(const std::string& file) {
  const auto s = LoadScenario(std::string(testing_support::kSourceDir) + "/" + file);
  const controller::RobotModel robot = controller::LoadUrdf(s.robot.urdf, s.robot.tool_link);
  const Plant plant = BuildPlant(s, robot, SceneFor(s, robot));
  TraceSink sink(s, robot.n);
  EXPECT_EQ(RunRollout(s, robot, plant, JitteredPushes(s, s.simulation.seed), {}, s.simulation.seed,
                       {&sink}),
            "ok");
  return sink;
}

// The simulated tip of every row is where the row's true joint positions put it: no lag of a
// physics step between the two (it was 20 to 35 um at the circle's speed, ten times case I's
// error).
TEST(Trace, EveryRowsTrueTipIsTheForwardKinematicsOfItsTrueJointPositions) {
  const controller::RobotModel robot = controller::LoadUrdf(
      std::string(testing_support::kSourceDir) + "/models/iiwa14_pen.urdf", "pen_tip");
  controller::RobotData data(robot);
  for (const char* file : {"scenarios/case_4.yaml", "scenarios/case_6.yaml"}) {
    const TraceSink sink = RolloutOf(file);
    const Trace& tr = sink.trace;
    ASSERT_GT(tr.size, 8000) << file;
    double worst = 0.0;
    for (int k = 0; k < tr.size; ++k) {
      controller::ForwardKinematics(robot, data, tr.q_true.row(k).transpose());
      const Eigen::Vector3d p = controller::FramePose(data, robot.tool).translation();
      worst = std::max(worst, (p - tr.p_true.row(k).transpose()).norm());
    }
    EXPECT_LT(worst, 1e-9) << file;
  }
}

// Next to joint 1's limit under the wag (tests/stress/near_joint_limit.yaml) the spring (28) is
// pressed hard while the wag holds the joint at its limit: the Maxwell law's integral moves only
// while a push acts (it integrates tau_ext, not the spring), so it cannot wind up.
TEST(Trace, TheMaxwellLawsIntegralMovesOnlyUnderAPushNotUnderTheSpring) {
  const TraceSink sink = RolloutOf("tests/stress/near_joint_limit.yaml");
  const Trace& tr = sink.trace;
  const double dt = tr.t(1) - tr.t(0);
  int quiet = 0, at_limit = 0;
  Eigen::VectorXd drift = Eigen::VectorXd::Zero(tr.law_integral.cols());  // net, over quiet periods
  double largest = 0.0;
  int since_push = 1 << 20;
  for (int k = 1; k < tr.size; ++k) {
    since_push = tr.push_force.row(k).norm() > 0.0 ? 0 : since_push + 1;
    largest = std::max(largest, tr.law_integral.row(k).cwiseAbs().maxCoeff());
    if (since_push * dt < 0.3) continue;  // a push, and the observer's lag after it
    ++quiet;
    at_limit += tr.q_true(k, 0) > 169.0 * M_PI / 180.0;
    drift += (tr.law_integral.row(k) - tr.law_integral.row(k - 1)).transpose();
  }
  EXPECT_GT(at_limit, 1000) << "the wag holds joint 1 at its limit, the spring pressed";
  EXPECT_GT(quiet * dt, 8.0) << "s without a push";
  // the observer's noise and lag only: a few hundredths of a N m s (the spring: hundreds)
  EXPECT_LT(drift.cwiseAbs().maxCoeff(), 0.5) << "N m s of the law's integral without a push";
  EXPECT_LT(largest, 20.0) << "N m s: of the pushes' size, not the spring's (320 N m for seconds)";
}

}  // namespace case_test
}  // namespace sim

namespace sim {
namespace case_test {

TEST(CommandLine, NoJitterRunsThePushesAsTheFileWritesThemInEveryRepetition) {
  const std::string out = (testing_support::TempPath("no_jitter")).string();
  std::filesystem::remove_all(out);
  const std::string base = std::string(testing_support::kTestbedBinary) + " run " +
                           Scenario("case_3.yaml") + " --out " + out;
  ASSERT_EQ(testing_support::Shell(base + " --rep 3 --no-jitter --quiet").code, 0);
  const nlohmann::json exact =
      testing_support::ReadJson(out + "/case_III/rep_03/summary.json")["pushes"][0];
  EXPECT_DOUBLE_EQ(exact["start_s"].get<double>(), 2.18);  // case_3.yaml's first push
  EXPECT_NEAR(exact["peak_force_n"].get<double>(), 90.0, 1e-9);
  // jittered, as before (into a folder of its own: the same one holds the other scenario now)
  ASSERT_EQ(testing_support::Shell(base + "_jittered --rep 3 --quiet").code, 0);
  const nlohmann::json jittered =
      testing_support::ReadJson(out + "_jittered/case_III/rep_03/summary.json")["pushes"][0];
  EXPECT_NE(jittered["start_s"].get<double>(), 2.18);
  std::filesystem::remove_all(out);
  std::filesystem::remove_all(out + "_jittered");
}

// a run shorter than its scenario's pushes (case IV's six, from 2 to 15 s, in 3 s) records only
// those that started before it ended: the others never acted, and are not rows of zeros
TEST(CommandLine, AShortRunRecordsOnlyThePushesThatStartedBeforeItEnded) {
  const std::string out = (testing_support::TempPath("short_pushes")).string();
  std::filesystem::remove_all(out);
  ASSERT_EQ(testing_support::Shell(std::string(testing_support::kTestbedBinary) + " run " +
                                   Scenario("case_4.yaml") + " --out " + out +
                                   " --no-jitter --quiet --set simulation.duration_s=3 --set "
                                   "circle.duration_s=3")
                .code,
            0);
  const nlohmann::json summary = testing_support::ReadJson(out + "/case_IV/rep_00/summary.json");
  const YAML::Node scenario = YAML::LoadFile(out + "/case_IV/rep_00/scenario.yaml");
  size_t started = 0;
  for (const YAML::Node& push : scenario["pushes"])
    started += push["start_s"].as<double>() < 3.0 ? 1 : 0;
  ASSERT_GT(started, 0u);
  ASSERT_LT(started, scenario["pushes"].size());
  ASSERT_EQ(summary["pushes"].size(), started) << summary["pushes"].dump();
  for (const nlohmann::json& push : summary["pushes"]) {
    EXPECT_LT(push["start_s"].get<double>(), 3.0);
    EXPECT_GT(push["observer_rms_error_fraction"].get<double>(), 0.0);
  }
  std::filesystem::remove_all(out);
}

// the pushes act at their times whatever their order in the file: the run, its figures and the
// pushes' records (in time order) are the same for a file that lists them the other way round
// (each push's settling and its predicted offset end at the next push in time, and its projector
// is taken at its own end)
TEST(CommandLine, PushesListedOutOfTimeOrderGiveTheSameRunAndFigures) {
  const std::string early =
      "{start_s: 0.4, duration_s: 0.3, body: iiwa_link_4, force_n: [0, 60, 0]}";
  const std::string late =
      "{start_s: 1.2, duration_s: 0.3, body: iiwa_link_3, force_n: [40, 0, 0]}";
  auto run = [](const std::string& pushes) {
    RunOptions options;
    options.write = false;
    const RunResult r =
        RunScenario(LoadScenario(Scenario("case_3.yaml"),
                                 {"simulation.duration_s=2.4",
                                  "repetitions.jitter={time_s: 0, amplitude_fraction: 0, "
                                  "direction_deg: 0}",
                                  "pushes=[" + pushes + "]"}),
                    options);
    EXPECT_EQ(r.status, "ok");
    nlohmann::json j = nlohmann::json::parse(SummaryJson(r.summary));
    for (const char* timing : {"wall_time_s", "realtime_factor"}) j.erase(timing);
    return j;
  };
  const nlohmann::json in_order = run(early + ", " + late), reversed = run(late + ", " + early);
  ASSERT_EQ(in_order["pushes"].size(), 2u);
  EXPECT_EQ(in_order["pushes"][0]["start_s"].get<double>(), 0.4);
  EXPECT_EQ(reversed, in_order) << reversed.dump(1) << "\n" << in_order.dump(1);
}

// a push that starts at or after the run's end never acts: a run says so (the run's line aside,
// on standard error), naming each such push by its key, and a batch says it once for all its
// repetitions; a run whose pushes all act says nothing of them
TEST(CommandLine, PushesThatStartAfterTheRunsEndAreSaid) {
  const std::string out = (testing_support::TempPath("pushes_after_the_end")).string();
  std::filesystem::remove_all(out);
  const std::string testbed = testing_support::kTestbedBinary, file = Scenario("case_4.yaml");
  const std::string quick = " --no-timeseries --no-push-free --no-jitter";
  const testing_support::Outcome four =
      testing_support::Shell(testbed + " run " + file + " --out " + out +
                             "/run --set simulation.duration_s=5 --quiet" + quick);
  EXPECT_EQ(four.code, 0) << four.output;
  EXPECT_NE(four.output.find("note: " + file +
                             ": pushes.2, pushes.3, pushes.4 and pushes.5 start at or after the "
                             "run's end (simulation.duration_s: 5 s): they never act\n"),
            std::string::npos)
      << four.output;
  const testing_support::Outcome one =
      testing_support::Shell(testbed + " run " + file + " --out " + out +
                             "/one --set simulation.duration_s=15.08 --quiet" + quick);
  EXPECT_NE(one.output.find(": pushes.5 starts at or after the run's end (simulation.duration_s: "
                            "15.08 s): it never acts\n"),
            std::string::npos)
      << one.output;
  EXPECT_EQ(one.output.find("pushes.4"), std::string::npos) << one.output;
  // (the scenario as given, here by a relative path: the runs read it by its absolute one)
  const testing_support::Outcome batch =
      testing_support::Shell("cd " + std::string(testing_support::kSourceDir) + " && " + testbed +
                             " batch scenarios/case_4.yaml --reps 3 --jobs 2 --out " + out +
                             "/batch --set simulation.duration_s=5" + quick);
  EXPECT_EQ(batch.code, 0) << batch.output;
  const size_t first = batch.output.find("note: scenarios/case_4.yaml: pushes.2, ");
  ASSERT_NE(first, std::string::npos) << batch.output;
  EXPECT_EQ(batch.output.find("note: ", first + 1), std::string::npos) << batch.output;
  const testing_support::Outcome all =
      testing_support::Shell(testbed + " run " + file + " --out " + out +
                             "/all --set simulation.duration_s=15.1 --quiet" + quick);
  EXPECT_EQ(all.code, 0) << all.output;
  EXPECT_EQ(all.output.find("never act"), std::string::npos) << all.output;
  std::filesystem::remove_all(out);
}

// the pushes' figures are null where no push gave them, not 0: a run whose pushes all come after
// its end, one whose only push is still acting at its end (it has no settled figures: what
// follows it was not seen), one whose push moved no joint 1 mrad (no response delay); and the
// tables leave their cells empty
TEST(CommandLine, APushesFigureIsNullWhereNoPushGaveIt) {
  const std::string out = (testing_support::TempPath("null_pushes")).string();
  std::filesystem::remove_all(out);
  auto run = [&](const std::string& name, const std::string& settings) {
    const std::string dir = out + "/" + name;
    EXPECT_EQ(testing_support::Shell(std::string(testing_support::kTestbedBinary) + " run " +
                                     Scenario("case_4.yaml") + " --out " + dir +
                                     " --no-jitter --quiet --no-timeseries " + settings)
                  .code,
              0);
    return testing_support::ReadJson(dir + "/case_IV/rep_00/summary.json");
  };
  const std::vector<std::string> push_figures = {"max_peak_displacement_rad",
                                                 "max_settled_displacement_rad",
                                                 "max_plastic_ratio",
                                                 "response_delay_mean_s",
                                                 "displacement_with_torque_fraction",
                                                 "settled_with_torque_fraction"};
  // no push started (the first at 2.01 s)
  const nlohmann::json none = run("none", "--set simulation.duration_s=1.5");
  EXPECT_TRUE(none["pushes"].empty());
  for (const std::string& key : push_figures) EXPECT_TRUE(none[key].is_null()) << key;
  for (const char* key : {"max_observer_rms_error_fraction", "push_tau_ext_hat_min_nm"})
    EXPECT_TRUE(none[key].is_null()) << key;
  // and, alike, the figures of a hand's contact without hands and the board's without its
  // contact (board.contact false): none, not 0 N or a contact share of 0
  for (const char* key :
       {"contact_peak_force_max_n", "contact_hold_end_force_max_n", "contact_limit_ratio_max",
        "board_contact_fraction", "board_lift_offs", "board_normal_force_mean_n"})
    EXPECT_TRUE(none[key].is_null()) << key;
  // the first push (2.01 s, 0.41 s long) still acting at the end
  const nlohmann::json cut = run("cut", "--set simulation.duration_s=2.2");
  ASSERT_EQ(cut["pushes"].size(), 1u);
  const nlohmann::json& push = cut["pushes"][0];
  EXPECT_FALSE(push["ended"].get<bool>());
  for (const char* key : {"settled_displacement_rad", "settle_time_s", "plastic_ratio",
                          "ringing_ratio", "commanded_ratio", "response_delay_s"})
    EXPECT_FALSE(push.contains(key)) << key;
  for (const std::string& key : push_figures) EXPECT_TRUE(cut[key].is_null()) << key;
  EXPECT_GT(cut["max_observer_rms_error_fraction"].get<double>(), 0.0) << "(it acted)";
  EXPECT_LT(cut["push_tau_ext_hat_min_nm"].get<double>(), 0.0);
  // a push too weak to move a joint 1 mrad: its delay -1 (never), the run's mean none
  const nlohmann::json weak = run("weak",
                                  "--set simulation.duration_s=3 --set 'pushes=[{start_s: 1, "
                                  "duration_s: 0.2, body: iiwa_link_4, point_m: [0, 0, 0], "
                                  "force_n: [0, -0.2, 0], profile: half_sine}]'");
  ASSERT_EQ(weak["pushes"].size(), 1u);
  EXPECT_TRUE(weak["pushes"][0]["ended"].get<bool>());
  EXPECT_EQ(weak["pushes"][0]["response_delay_s"].get<double>(), -1.0);
  EXPECT_TRUE(weak["response_delay_mean_s"].is_null());
  EXPECT_GE(weak["max_settled_displacement_rad"].get<double>(), 0.0) << "(it settled)";
  // the table, beside a case with the figures: empty cells
  ASSERT_EQ(testing_support::Shell(std::string(testing_support::kTestbedBinary) + " run " +
                                   Scenario("case_3.yaml") + " --out " + out +
                                   "/none --quiet --no-timeseries && " +
                                   testing_support::kTestbedBinary + " summary " + out + "/none")
                .code,
            0);
  const testing_support::CsvTable table = testing_support::ReadCsvTable(out + "/none/summary.csv");
  ASSERT_EQ(table.rows.size(), 2u);
  ASSERT_EQ(table.rows[0].at("case"), "III");
  ASSERT_EQ(table.rows[1].at("case"), "IV");
  ASSERT_TRUE(table.rows[1].count("max_plastic_ratio_mean"));
  EXPECT_EQ(table.rows[1].at("max_plastic_ratio_mean"), "");
  // and a table of runs none of which gave the figure has its columns all the same, empty: the
  // columns do not depend on which runs a table holds
  ASSERT_EQ(testing_support::Shell(std::string(testing_support::kTestbedBinary) + " summary " +
                                   out + "/cut")
                .code,
            0);
  const testing_support::CsvTable cut_table =
      testing_support::ReadCsvTable(out + "/cut/summary.csv");
  EXPECT_EQ(cut_table.header, table.header);
  ASSERT_EQ(cut_table.rows.size(), 1u);
  ASSERT_EQ(cut_table.rows[0].at("case"), "IV");
  EXPECT_EQ(cut_table.rows[0].at("max_plastic_ratio_mean"), "");
  std::filesystem::remove_all(out);
}

TEST(CommandLine, ResultsNeverLandWhereTheyWouldReplaceOrMixWithOthers) {
  namespace fs = std::filesystem;
  const std::string out = (testing_support::TempPath("safe_out")).string();
  fs::remove_all(out);
  const std::string testbed = std::string(testing_support::kTestbedBinary);
  // no default folder: --out is required
  const testing_support::Outcome none =
      testing_support::Shell(testbed + " run " + Scenario("case_1.yaml") + " --quiet");
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.output.find("--out"), std::string::npos) << none.output;
  // a run of another scenario where one is: refused, the first left as it was
  const std::string run = testbed + " run " + Scenario("case_1.yaml") + " --quiet --out " + out;
  ASSERT_EQ(testing_support::Shell(run).code, 0);
  const std::string first = Slurp(out + "/case_I/rep_00/summary.json");
  ASSERT_EQ(testing_support::Shell(run).code, 0);  // the same scenario again: allowed
  const testing_support::Outcome other =
      testing_support::Shell(run + " --set tasks.0.gain_per_s=20");
  EXPECT_EQ(other.code, 2);
  EXPECT_NE(other.output.find("holds a run of another scenario"), std::string::npos)
      << other.output;
  EXPECT_EQ(Slurp(out + "/case_I/rep_00/summary.json").substr(0, 400), first.substr(0, 400));
  EXPECT_EQ(testing_support::Shell(run + " --set tasks.0.gain_per_s=20 --force").code, 0);
  // a batch of fewer repetitions than the folder holds: refused (the tables would count them)
  const std::string batch = testbed + " batch " + Scenario("case_1.yaml") +
                            " --jobs 2 --no-timeseries --set tasks.0.gain_per_s=20 --out " + out;
  ASSERT_EQ(testing_support::Shell(batch + " --reps 2 --force 2>/dev/null").code, 0);
  const testing_support::Outcome fewer = testing_support::Shell(batch + " --reps 1");
  EXPECT_EQ(fewer.code, 2);
  EXPECT_NE(fewer.output.find("is not one of this batch's repetitions"), std::string::npos)
      << fewer.output;
  EXPECT_TRUE(fs::exists(out + "/case_I/rep_01/summary.json"));
  fs::remove_all(out);
}

TEST(CommandLine, TheScenarioCommandPrintsEveryValueThatRuns) {
  const testing_support::Outcome o = testing_support::Shell(
      std::string(testing_support::kTestbedBinary) + " scenario " + Scenario("case_3.yaml") +
      " --no-jitter --set interface.command_delay_periods=2");
  ASSERT_EQ(o.code, 0) << o.output;
  for (const char* text : {"command_delay_periods: 2", "feedforward: exact", "time_s: 0",
                           "observer_gain_per_s: 100", "friction_scale: 1", "contact: false"}) {
    EXPECT_NE(o.output.find(text), std::string::npos) << text;
  }
  // and what it prints runs as it is: the same scenario
  const std::string file = (testing_support::TempPath("resolved.yaml")).string();
  std::ofstream(file) << o.output;
  const sim::Scenario again = LoadScenario(file);
  EXPECT_EQ(again.interface.command_delay_periods, 2);
  EXPECT_EQ(again.jitter.time_s, 0.0);
}

}  // namespace case_test
}  // namespace sim

namespace sim {
namespace case_test {

TEST(Tracking, ARunThatKeptItsLimitsButDidNotDrawItsPathSaysSo) {
  RunOptions o;
  o.write = false;
  // the main task open loop under the wag: 14 mm of error, every limit kept
  const RunResult open =
      RunScenario(LoadScenario(Scenario("case_5.yaml"), {"tasks.0.gain_per_s=0"}), o);
  EXPECT_TRUE(open.ok()) << open.status;
  EXPECT_EQ(open.summary.tracking.rfind("tracking_failed: RMS circle error", 0), 0u)
      << open.summary.tracking;
  // a 3 s circle with the tip's pose as the main task, under the wag: the main task scaled (to 0)
  // with every limit kept, and the error bound out of the way
  const RunResult fast =
      RunScenario(LoadScenario(Scenario("case_2.yaml"),
                               {"circle.duration_s=3", "simulation.duration_s=3",
                                "tasks.0.type=tip_pose", "simulation.max_circle_error_m=1"}),
                  o);
  EXPECT_TRUE(fast.ok()) << fast.status;
  EXPECT_LT(fast.summary.figures.main_task_min_scale, 1.0);
  EXPECT_EQ(fast.summary.tracking.rfind("tracking_failed: the main task was scaled", 0), 0u)
      << fast.summary.tracking;
  // and the paper's case the usual way
  EXPECT_EQ(RunScenario(LoadScenario(Scenario("case_5.yaml")), o).summary.tracking, "ok");
}

TEST(Tracking, TheBatchCountsTheRunsThatDidNotTrack) {
  const std::string out = (testing_support::TempPath("tracking")).string();
  std::filesystem::remove_all(out);
  ASSERT_EQ(testing_support::Shell(std::string(testing_support::kTestbedBinary) + " batch " +
                                   Scenario("case_5.yaml") + " --reps 2 --jobs 2 --no-timeseries " +
                                   "--set tasks.0.gain_per_s=0 --out " + out + " 2>/dev/null")
                .code,
            0);  // the limits were kept: a batch of runs that ran
  const std::string csv = Slurp(out + "/summary.csv");
  EXPECT_NE(csv.find("case,reps,failed,tracking_failed,"), std::string::npos);
  EXPECT_NE(csv.find("\nV,2,0,2,"), std::string::npos) << csv.substr(0, 200);
  EXPECT_NE(csv.find("rep_00: tracking_failed: RMS circle error"), std::string::npos);
  std::filesystem::remove_all(out);
}

// The push-free run a run is compared with (the displacement figures, the q_ref columns) is
// forked from the run where the first push or hand may act. Forked, it must be the push-free
// run simulated from the start, to the bit, on every plant: pushes and hands, latency (a queue of
// commands), elastic joints (the motors' state), the pen on the board (its contact); and the run
// going on with its pushes must leave it alone.
// every plant, 4 s of it (past the first push and the hand's start): pushes, a hand, the
// realistic robot (latency, elastic joints), the pen on the board
std::vector<sim::Scenario> EveryPlant() {
  const std::string real =
      std::string(testing_support::kSourceDir) + "/scenarios/profiles/realistic.yaml";
  const std::vector<std::pair<std::string, std::vector<std::string>>> variants = {
      {"case_4.yaml", {}},
      {"human/press_maxwell.yaml", {}},
      {"case_6.yaml", WithProfile(ReadProfile(real), {})},
      {"case_3.yaml", {"board.contact=true"}},
  };
  std::vector<sim::Scenario> out;
  for (auto [file, overrides] : variants) {
    overrides.push_back("simulation.duration_s=4");
    out.push_back(LoadScenario(Scenario(file), overrides));
  }
  return out;
}

// what a run of a scenario needs: its robot, its (drawn) plant, the first repetition's seed and
// jittered pushes
struct RunParts {
  explicit RunParts(const sim::Scenario& s)
      : robot(controller::LoadUrdf(s.robot.urdf, s.robot.tool_link)),
        plant(BuildPlant(s, robot, SceneFor(s, robot))),
        seed(s.simulation.seed + 1),
        pushes(JitteredPushes(s, seed)) {}
  controller::RobotModel robot;
  Plant plant;
  uint64_t seed;
  std::vector<PushSpec> pushes;
};

TEST(PushFreeRun, ForkedBeforeTheFirstPushItIsThePushFreeRunFromTheStart) {
  for (const sim::Scenario& s : EveryPlant()) {
    SCOPED_TRACE(s.file);
    const RunParts parts(s);
    const controller::RobotModel& robot = parts.robot;
    const Plant& plant = parts.plant;
    const uint64_t seed = parts.seed;
    const std::vector<PushSpec>& pushes = parts.pushes;

    TraceSink whole(s, robot.n);
    ASSERT_EQ(RunRollout(s, robot, plant, {}, {}, seed, {&whole}), "ok");

    Rollout run(s, robot, plant, pushes, s.hands, seed);
    TraceSink pushed(s, robot.n);
    const int fork = FirstActingPeriod(s, pushes, s.hands);
    ASSERT_GT(fork, 100);
    ASSERT_LT(fork, run.periods() - 100);
    run.RunTo(fork, {&pushed});
    Rollout twin = run.PushFree();
    TraceSink forked(pushed);
    run.RunTo(run.periods(), {&pushed});
    run.Finish({&pushed});
    twin.RunTo(twin.periods(), {&forked});
    twin.Finish({&forked});
    ASSERT_EQ(twin.status(), "ok");

    const Trace &a = whole.trace, &b = forked.trace;
    ASSERT_EQ(a.size, b.size);
    const std::vector<std::pair<const Trace::Matrix*, const Trace::Matrix*>> columns = {
        {&a.q, &b.q},
        {&a.qd, &b.qd},
        {&a.q_cmd, &b.q_cmd},
        {&a.qd_cmd, &b.qd_cmd},
        {&a.tau, &b.tau},
        {&a.tau_ext_true, &b.tau_ext_true},
        {&a.tau_ext_hat, &b.tau_ext_hat},
        {&a.q_true, &b.q_true},
        {&a.p_tip, &b.p_tip},
        {&a.p_true, &b.p_true},
        {&a.push_force, &b.push_force},
        {&a.scale, &b.scale},
        {&a.law_motion, &b.law_motion},
        {&a.law_dq, &b.law_dq},
        {&a.law_integral, &b.law_integral},
        {&a.hand_force, &b.hand_force},
        {&a.hand_depth, &b.hand_depth}};
    for (size_t c = 0; c < columns.size(); ++c) {
      EXPECT_TRUE(*columns[c].first == *columns[c].second) << "column group " << c;
    }
    EXPECT_TRUE(a.t == b.t);
    EXPECT_TRUE(a.error == b.error);
    std::ostringstream text_a, text_b;  // and every column the files have
    a.WriteCsv(text_a);
    b.WriteCsv(text_b);
    EXPECT_TRUE(text_a.str() == text_b.str());
    EXPECT_EQ(whole.acceleration_limited_periods, forked.acceleration_limited_periods);
    EXPECT_EQ(whole.contacts.size(), forked.contacts.size());
    EXPECT_EQ(whole.monitor.min_range_margin_rad, forked.monitor.min_range_margin_rad);
    EXPECT_EQ(whole.monitor.max_torque_ratio, forked.monitor.max_torque_ratio);
    // and the pushes did act on the run after the fork
    EXPECT_GT((pushed.trace.q_true - a.q_true).cwiseAbs().maxCoeff(), 1e-4);
  }
}

// A control period allocates nothing on any plant (the controller, the drives, the commands in
// flight, the pushes, a hand's contact, the pen's, the trace), before the first push or hand
// acts and while it acts.
TEST(Rollout, AControlPeriodAllocatesNothing) {
  for (const sim::Scenario& s : EveryPlant()) {
    SCOPED_TRACE(s.file);
    const RunParts p(s);
    const int acting = FirstActingPeriod(s, p.pushes, s.hands);
    Rollout run(s, p.robot, p.plant, p.pushes, s.hands, p.seed);
    TraceSink sink(s, p.robot.n);
    const std::vector<RolloutSink*> sinks{&sink};
    run.RunTo(acting - 200, sinks);
    // 0.3 s into the push (before it ends: its end keeps the law's projector, once), or 1.2 s
    // into the hand's approach and press (its gap closes in 0.4 s)
    const int end = acting + (s.hands.empty() ? 150 : 600);
    testing_support::StartCountingAllocations();
    run.RunTo(end, sinks);
    EXPECT_EQ(testing_support::StopCountingAllocations(), 0);
    ASSERT_EQ(run.status(), "ok");
    const Eigen::MatrixXd window = sink.trace.push_force.middleRows(acting, end - acting);
    EXPECT_GT(window.rowwise().norm().maxCoeff(), 5.0);  // it acted
  }
}

// A run that renders nothing simulates a scene without what only frames need (visuals, floor,
// lights, cameras, textures; the robot's collision geometry unless hands touch it). Its run must
// be the drawn scene's, to the bit, on every plant.
TEST(UndrawnScene, ARunWithoutFramesIsTheRunOfTheDrawnScene) {
  for (const sim::Scenario& s : EveryPlant()) {
    SCOPED_TRACE(s.file);
    const controller::RobotModel robot = controller::LoadUrdf(s.robot.urdf, s.robot.tool_link);
    SceneParams drawn = SceneFor(s, robot), bare = drawn;
    bare.drawn = false;
    const Plant a = BuildPlant(s, robot, drawn), b = BuildPlant(s, robot, bare);
    EXPECT_LT(b.scene->ngeom, a.scene->ngeom);
    EXPECT_EQ(b.scene->ncam, 0);
    EXPECT_EQ(b.scene->nlight, 0);
    const uint64_t seed = s.simulation.seed + 1;
    const std::vector<PushSpec> pushes = JitteredPushes(s, seed);
    TraceSink on_a(s, robot.n), on_b(s, robot.n);
    ASSERT_EQ(RunRollout(s, robot, a, pushes, s.hands, seed, {&on_a}), "ok");
    ASSERT_EQ(RunRollout(s, robot, b, pushes, s.hands, seed, {&on_b}), "ok");
    std::ostringstream text_a, text_b;
    on_a.trace.WriteCsv(text_a);
    on_b.trace.WriteCsv(text_b);
    EXPECT_TRUE(text_a.str() == text_b.str());
    EXPECT_TRUE(on_a.trace.q_true == on_b.trace.q_true);
    EXPECT_TRUE(on_a.trace.tau_ext_true == on_b.trace.tau_ext_true);
    EXPECT_TRUE(on_a.trace.hand_force == on_b.trace.hand_force);
    EXPECT_EQ(on_a.contacts.size(), on_b.contacts.size());
  }
}

}  // namespace case_test
}  // namespace sim
