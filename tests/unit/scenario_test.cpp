#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sim/app/sweep.h"
#include "sim/experiment/scenario_reader.h"
#include "support/process.h"
#include "test_robot.h"

namespace sim {
namespace scenario_test {

using testing_support::SourcePath;

std::string Case1() { return SourcePath("scenarios/case_1.yaml"); }

// writes `text` as a scenario next to the real ones (so the model path resolves)
std::string Write(const std::string& name, const std::string& text) {
  const std::string dir = testing_support::TempPath("scenarios");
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
  EXPECT_EQ(s.robot.start_q.size(), 7);
  EXPECT_DOUBLE_EQ(s.simulation.control_period_s, 0.002);
  EXPECT_DOUBLE_EQ(s.simulation.duration_s, 17.3);
  ASSERT_EQ(s.tasks.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<controller::TipPositionParams>(s.tasks[0]));
  EXPECT_TRUE(std::holds_alternative<controller::CircleParams>(s.reference));
  EXPECT_TRUE(std::filesystem::exists(s.robot.urdf));
  // the resolved scenario holds defaults that the file leaves out
  EXPECT_TRUE(s.resolved["repetitions"]["jitter"]["time_s"]);
}

TEST(Scenario, SetOverridesAValueAndGoesThroughTheChecks) {
  const Scenario s = LoadScenario(Case1(), {"tasks.0.gain_per_s=5", "simulation.seed=42"});
  EXPECT_DOUBLE_EQ(std::get<controller::TipPositionParams>(s.tasks[0]).gain_per_s, 5.0);
  EXPECT_EQ(s.simulation.seed, 42u);
  ExpectError(Case1(), {"simulation.sead=3"},
              {"simulation.sead", "did you mean 'simulation.seed'"});
  ExpectError(Case1(), {"tasks.4.gain_per_s=3"}, {"--set", "index"});
  ExpectError(Case1(), {"simulation.control_period_s=-1"}, {"control_period_s", "expected"});
}

TEST(Scenario, DefaultsComeFromTheParameterStructs) {
  const Scenario s = LoadScenario(Write(
      "minimal.yaml", Minimal("  - type: joint_tracking\n    joint: 1\n  - type: maxwell\n")));
  const auto& wag = std::get<controller::JointTrackingParams>(s.tasks[1]);
  EXPECT_EQ(wag.gain_per_s, controller::JointTrackingParams{}.gain_per_s);
  EXPECT_FALSE(wag.offset_rad.has_value());            // from the start posture
  EXPECT_FALSE(s.resolved["tasks"][1]["offset_deg"]);  // and so the resolved scenario says nothing
  const auto& law = std::get<controller::ComplianceParams>(s.tasks[2]).law;
  EXPECT_EQ(law.Cd, controller::ViscoelasticParams::Uniform(7).Cd);
  EXPECT_EQ(s.robot.servo.kp, ServoParams::Uniform(7).kp);
  EXPECT_EQ(s.simulation.noise.q_std_rad, NoiseParams{}.q_std_rad);
}

TEST(Scenario, ALemniscateIsSelectableInsteadOfTheCircle) {
  const Scenario s =
      LoadScenario(Write("eight.yaml", Minimal("lemniscate: {half_width_m: 0.08}\n")));
  ASSERT_TRUE(std::holds_alternative<controller::LemniscateParams>(s.reference));
  EXPECT_DOUBLE_EQ(std::get<controller::LemniscateParams>(s.reference).half_width_m, 0.08);
  EXPECT_FALSE(s.resolved["circle"]);
  ExpectError(Write("both.yaml", Minimal("lemniscate: {}\ncircle: {}\n")), {},
              {"both.yaml", "not both"});
  // the one a --set added is named, on either side
  const std::string eight = Write("eight_set.yaml", Minimal("lemniscate: {}\n"));
  ExpectError(eight, {"circle={radius_m: 0.1}"},
              {"eight_set.yaml: --set 'circle': expected either circle or lemniscate, not both"});
  ExpectError(Case1(), {"lemniscate={}"},
              {"case_1.yaml: --set 'lemniscate': expected either circle or lemniscate"});
  ExpectError(Write("wide.yaml", Minimal("lemniscate: {half_width_m: 5}\n")), {},
              {"wide.yaml:7", "lemniscate.half_width_m", "(0, 2] m"});
}

TEST(Scenario, AKeyWrittenTwiceIsRefusedWithBothLines) {
  ExpectError(Write("twice.yaml", Minimal("case: U\n")), {},
              {"twice.yaml:7", "'case'", "first at line 1"});
  ExpectError(Write("pushes.yaml", Minimal("pushes: []\npushes: []\n")), {},
              {"pushes.yaml:8", "'pushes'", "line 7"});
  ExpectError(Write("nested.yaml", Minimal("simulation:\n  seed: 1\n  seed: 2\n")), {},
              {"nested.yaml:9", "'simulation.seed'", "line 8"});
}

TEST(Scenario, DuplicateKeysInASetValueOrTwoSetsOfOneKeyAreRefusedAndNamedByTheOption) {
  ExpectError(Case1(), {"robot.servo={kp: 1, kp: 2}"},
              {"--set 'robot.servo'", "'robot.servo.kp'", "written twice"});
  ExpectError(Case1(), {"simulation.seed=1", "simulation.seed=2"},
              {"--set 'simulation.seed'", "given twice"});
  // a message about a value that came from the command line names the option, not a line
  ExpectError(Case1(), {"simulation.duration_s=-1"},
              {"case_1.yaml: --set 'simulation.duration_s': expected"});
  ExpectError(Case1(), {"simulation.durations=1"},
              {"case_1.yaml: --set 'simulation.durations': unknown key"});
}

TEST(Scenario, APerJointListIsCountedAgainstTheUrdfAndNamedByItsOwnKey) {
  // six start angles for the seven joints of the URDF: the start posture is at fault, not the servo
  const std::string six =
      "case: T\nrobot:\n  urdf: " + SourcePath("models/iiwa14_pen.urdf") +
      "\n  start_q_deg: [0, 58.9, 0, -82.35, 0, 38.75]\ntasks:\n  - type: tip_position\n";
  ExpectError(Write("six.yaml", six), {},
              {"six.yaml:4", "'robot.start_q_deg'", "expected 7 angles"});
  const std::string kp =
      "case: T\nrobot:\n  urdf: " + SourcePath("models/iiwa14_pen.urdf") +
      "\n  start_q_deg: [0, 58.9, 0, -82.35, 0, 38.75, 0]\n  servo: {kp: [1, 2, 3]}\n"
      "tasks:\n  - type: tip_position\n";
  ExpectError(Write("kp.yaml", kp), {}, {"kp.yaml:5", "'robot.servo.kp'", "expected 7 numbers"});
}

// a copied scenario's misspelt keys come in one message, each on its line, before an error found
// after them (a run at a time would find them one by one)
TEST(Scenario, EveryUnknownKeyOfAFileIsNamedAtOnce) {
  const std::string text = Minimal("    gain_per_sec: 3\n") + "simulation:\n  sead: 3\n";
  ExpectError(Write("unknowns.yaml", text), {},
              {"unknowns.yaml:7: 'tasks.0.gain_per_sec': unknown key", "\n",
               "unknowns.yaml:9: 'simulation.sead': unknown key"});
  // (the sections after one with an error are still read for their unknown keys: those before
  // and after it are named with it, the error last; within its section, those before it)
  ExpectError(Write("unknowns.yaml", text + "pushs: []\n"), {"circle.radius_m=-1"},
              {"'simulation.sead': unknown key", "'tasks.0.gain_per_sec': unknown key",
               "'pushs': unknown key (did you mean 'pushes'?)", "\n", "--set 'circle.radius_m'"});
  try {
    LoadScenario(Write("unknowns.yaml", text + "pushs: []\n"), {"circle.radius_m=-1"});
  } catch (const ScenarioError& e) {
    const std::string said = e.what();
    EXPECT_GT(said.find("--set 'circle.radius_m'"), said.find("'pushs': unknown key")) << said;
    EXPECT_EQ(said.find("expected"), said.rfind("expected")) << said;  // (one error besides)
  }
  // a missing key's look-alike is named once, as its misspelling, not again as unknown
  ExpectError(
      Write("task.yaml", "case: T\nrobot:\n  urdf: " + SourcePath("models/iiwa14_pen.urdf") +
                             "\n  start_q_deg: [0, 58.9, 0, -82.35, 0, 38.75, 0]\ntask:\n  - type: "
                             "tip_position\n"),
      {}, {"'tasks': required key is missing; the scenario has 'task' (line 5)"});
  try {
    LoadScenario(
        Write("task.yaml", "case: T\nrobot:\n  urdf: " + SourcePath("models/iiwa14_pen.urdf") +
                               "\n  start_q_deg: [0, 58.9, 0, -82.35, 0, 38.75, 0]\ntask: "
                               "[]\n"));
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()).find("unknown key"), std::string::npos) << e.what();
  }
}

// a value out of its range is named with the value it got, where the message does not show it
TEST(Scenario, AValueOutOfRangeIsNamedWithWhatItGot) {
  ExpectError(Case1(), {"simulation.duration_s=-1"},
              {"'simulation.duration_s': expected a duration in [0.001, 3600] s, got -1"});
  ExpectError(SourcePath("scenarios/case_3.yaml"), {"tasks.1.Cd=0"},
              {"'tasks.1.Cd': expected numbers > 0, got 0"});
  ExpectError(Case1(), {"board.friction=-1"},
              {"'board.friction': expected a friction coefficient in [0, 2], got -1"});
  // (a message that shows the value already: not twice, nor a ", got" that reads as the
  // figure it speaks of: "at most 50 mm, got 30" of a force of 30 N)
  for (const std::string& shown :
       {std::string("simulation.physics_timestep_s=0.0007"),
        std::string("hands=[{kind: press, body: iiwa_link_4, direction: [0, 1, 0], start_s: 1, "
                    "force_n: 30, stiffness_n_m: 500}]")}) {
    try {
      LoadScenario(Case1(), {shown});
      ADD_FAILURE() << shown;
    } catch (const ScenarioError& e) {
      EXPECT_EQ(std::string(e.what()).find(", got"), std::string::npos) << e.what();
    }
  }
}

TEST(Scenario, BadInputNamesTheFileTheLineAndTheKey) {
  ExpectError(Write("unknown.yaml", Minimal("    gain_per_sec: 3\n")), {},
              {"unknown.yaml:7", "tasks.0.gain_per_sec", "did you mean 'tasks.0.gain_per_s'"});
  ExpectError(Write("missing.yaml", "case: T\ntasks: []\n"), {},
              {"missing.yaml", "'robot.urdf'", "required"});
  ExpectError(Write("type.yaml", Minimal("simulation:\n  duration_s: long\n")), {},
              {"type.yaml:8", "simulation.duration_s", "a number"});
  ExpectError(Write("range.yaml", Minimal("simulation:\n  control_period_s: -0.002\n")), {},
              {"range.yaml:8", "control_period_s"});
  ExpectError(Write("malformed.yaml", "case: [\n"), {}, {"malformed.yaml", "malformed YAML"});
  ExpectError(Write("nomodel.yaml", "case: T\nrobot:\n  urdf: nowhere.urdf\n"), {},
              {"nomodel.yaml:3", "robot.urdf", "does not exist"});
  ExpectError(Write("cd.yaml", Minimal("  - type: maxwell\n    Cd: 0\n")), {},
              {"cd.yaml", "tasks.1.Cd", "> 0"});
  ExpectError(
      Write("order.yaml", Minimal("  - type: voigt\n  - type: joint_tracking\n    joint: 1\n")), {},
      {"order.yaml", "last level"});
  ExpectError(Write("joint.yaml", Minimal("  - type: joint_tracking\n    joint: 9\n")), {},
              {"joint.yaml:8", "tasks.1.joint", "1 to 7"});
}

}  // namespace scenario_test
}  // namespace sim

// --sweep's values are split at the commas outside YAML's brackets and quoted scalars
TEST(Sweep, ValuesSplitAtTheCommasOutsideBracketsAndQuotes) {
  using Values = std::vector<std::string>;
  EXPECT_EQ(sim::ParseSweep("pushes.0.force_n=[0, 50, 0],[0, 90, 0]").values,
            (Values{"[0, 50, 0]", "[0, 90, 0]"}));
  EXPECT_EQ(sim::ParseSweep("description=\"a, b\",c").values, (Values{"\"a, b\"", "c"}));
  EXPECT_EQ(sim::ParseSweep("description='it''s, a',\"say \\\"x, y\\\"\"").values,
            (Values{"'it''s, a'", "\"say \\\"x, y\\\"\""}));
  EXPECT_EQ(sim::ParseSweep("k=[\"a, b\", c],d").values, (Values{"[\"a, b\", c]", "d"}));
  // (a quote inside a plain scalar is a character of it)
  EXPECT_EQ(sim::ParseSweep("description=it's,fine").values, (Values{"it's", "fine"}));
  EXPECT_EQ(sim::ParseSweep("description=a:\"b,c\"").values, (Values{"a:\"b", "c\""}));
  EXPECT_EQ(sim::ParseSweep("k={a: \"b, c\"},d").values, (Values{"{a: \"b, c\"}", "d"}));
}
