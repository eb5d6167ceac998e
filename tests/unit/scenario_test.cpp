#include "sim/scenario.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "test_robot.h"

namespace sim {
namespace {

using testing_support::SourcePath;

std::string Case1() { return SourcePath("scenarios/case_1.yaml"); }

// writes `text` as a scenario next to the real ones (so the model path resolves)
std::string Write(const std::string& name, const std::string& text) {
  const std::string dir = std::filesystem::temp_directory_path() / "testbed_scenarios";
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string Minimal(const std::string& extra = "") {
  return "case: T\nrobot:\n  urdf: " + SourcePath("models/iiwa14_pen.urdf") +
         "\n  start_q_deg: [0, 58.9, 0, -82.35, 0, 38.75, 0]\ntasks:\n  - type: tip_position\n" +
         extra;
}

void ExpectError(const std::string& path, const std::vector<std::string>& overrides,
                 const std::vector<std::string>& words) {
  try {
    LoadScenario(path, overrides);
    ADD_FAILURE() << "no error; expected: " << words[0];
  } catch (const ScenarioError& e) {
    for (const std::string& w : words) {
      EXPECT_NE(std::string(e.what()).find(w), std::string::npos) << e.what() << "\n  lacks: " << w;
    }
  }
}

TEST(Scenario, CaseOneReadsWithItsValues) {
  const Scenario s = LoadScenario(Case1());
  EXPECT_EQ(s.case_name, "I");
  EXPECT_EQ(s.q0.size(), 7);
  EXPECT_DOUBLE_EQ(s.controller.period_s, 0.002);
  EXPECT_DOUBLE_EQ(s.duration_s, 17.3);
  ASSERT_EQ(s.controller.tasks.size(), 1u);
  EXPECT_TRUE(std::filesystem::exists(s.urdf));
  // the resolved scenario holds defaults that the file leaves out
  EXPECT_TRUE(s.resolved["repetitions"]["jitter"]["time_s"]);
}

TEST(Scenario, SetOverridesAValueAndGoesThroughTheChecks) {
  const Scenario s = LoadScenario(Case1(), {"tasks.0.gain_per_s=5", "simulation.seed=42"});
  EXPECT_DOUBLE_EQ(s.controller.tasks[0].gain_per_s, 5.0);
  EXPECT_EQ(s.seed, 42u);
  ExpectError(Case1(), {"simulation.sead=3"}, {"simulation.sead", "did you mean 'simulation.seed'"});
  ExpectError(Case1(), {"tasks.4.gain_per_s=3"}, {"--set", "index"});
  ExpectError(Case1(), {"simulation.control_period_s=-1"}, {"control_period_s", "expected"});
}

TEST(Scenario, BadInputNamesTheFileTheLineAndTheKey) {
  ExpectError(Write("unknown.yaml", Minimal("    gain_per_sec: 3\n")),
              {}, {"unknown.yaml:7", "tasks.0.gain_per_sec", "did you mean 'tasks.0.gain_per_s'"});
  ExpectError(Write("missing.yaml", "case: T\ntasks: []\n"), {}, {"missing.yaml", "'robot.urdf'", "required"});
  ExpectError(Write("type.yaml", Minimal("simulation:\n  duration_s: long\n")),
              {}, {"type.yaml:8", "simulation.duration_s", "a number"});
  ExpectError(Write("range.yaml", Minimal("simulation:\n  control_period_s: -0.002\n")),
              {}, {"range.yaml:8", "control_period_s"});
  ExpectError(Write("malformed.yaml", "case: [\n"), {}, {"malformed.yaml", "malformed YAML"});
  ExpectError(Write("nomodel.yaml", "case: T\nrobot:\n  urdf: nowhere.urdf\n"), {},
              {"nomodel.yaml:3", "robot.urdf", "does not exist"});
  ExpectError(Write("cd.yaml", Minimal("  - type: maxwell\n    Cd: 0\n")), {},
              {"cd.yaml", "tasks.1.Cd", "> 0"});
  ExpectError(Write("order.yaml", Minimal("  - type: voigt\n  - type: joint_tracking\n    joint: 1\n")),
              {}, {"order.yaml", "last level"});
  ExpectError(Write("joint.yaml", Minimal("  - type: joint_tracking\n    joint: 9\n")), {},
              {"joint.yaml:8", "tasks.1.joint", "1 to 7"});
}

}  // namespace
}  // namespace sim
