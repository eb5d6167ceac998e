// The regression gate, sweeps and emitted jobs, through the testbed command as a user runs them.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "sim/experiment/run_summary.h"
#include "sim/files/digest.h"
#include "support/process.h"
#include "support/source_paths.h"

namespace gate_test {

using sim::kTimingKeys;

namespace fs = std::filesystem;

const std::string kSource = testing_support::kSourceDir;
const std::string kTestbed = testing_support::kTestbedBinary;

using testing_support::Outcome;
using testing_support::Shell;

using testing_support::Slurp;

fs::path Fresh(const std::string& name) {
  const fs::path dir = testing_support::TempPath(name);
  fs::remove_all(dir);
  return dir;
}

std::string Batch(const std::string& scenarios, int reps, const fs::path& out,
                  const std::string& extra = "") {
  return kTestbed + " batch " + scenarios + " --reps " + std::to_string(reps) + " --jobs 2 --out " +
         out.string() + " " + extra;
}

const std::string kAllCases = kSource + "/scenarios/case_*.yaml";
// a batch for the gate alone, as CI runs it: its figures need neither the push-free runs nor the
// time series (PassesOnTheCurrentCodeAndWritesJUnit gates a batch with both)
const std::string kGateOnly = "--no-push-free --no-timeseries";
const std::string kBaseline = kSource + "/tests/regression/baseline.yaml";

// a baseline with only the named case of the committed one
fs::path BaselineOf(const std::string& name, const fs::path& dir) {
  YAML::Node all = YAML::LoadFile(kBaseline);
  YAML::Node one;
  one["cases"][name] = all["cases"][name];
  one["measured"][name] = all["measured"][name];
  YAML::Emitter e;
  e << one;
  fs::create_directories(dir);
  const fs::path path = dir / "baseline.yaml";
  std::ofstream(path) << e.c_str();
  return path;
}

TEST(Gate, PassesOnTheCurrentCodeAndWritesJUnit) {
  const fs::path out = Fresh("gate_ok");
  ASSERT_EQ(Shell(Batch(kAllCases, 2, out)).code, 0);
  const Outcome check = Shell(kTestbed + " check " + out.string() + " --baseline " + kBaseline);
  EXPECT_EQ(check.code, 0) << check.output;
  EXPECT_NE(check.output.find("all 6 cases within the baseline"), std::string::npos)
      << check.output;
  const std::string junit = Slurp(out / "junit.xml");
  EXPECT_NE(junit.find("tests=\"6\" failures=\"0\""), std::string::npos) << junit;
  EXPECT_NE(junit.find("name=\"case_VI\""), std::string::npos);
}

TEST(Gate, FailsOnADegradedControllerNamingTheCaseAndTheFigure) {
  const fs::path out = Fresh("gate_degraded");
  const fs::path baseline = BaselineOf("I", Fresh("gate_degraded_baseline"));
  // CLIK feedback off
  ASSERT_EQ(
      Shell(Batch(kSource + "/scenarios/case_1.yaml", 2, out, "--set tasks.0.gain_per_s=0")).code,
      0);
  Outcome check = Shell(kTestbed + " check " + out.string() + " --baseline " + baseline.string());
  EXPECT_EQ(check.code, 1) << check.output;
  EXPECT_NE(check.output.find("case I is worse: circle_error_rms_m"), std::string::npos)
      << check.output;
  EXPECT_NE(Slurp(out / "junit.xml").find("<failure message=\"circle_error_rms_m"),
            std::string::npos);

  // a much larger damping of the inverse
  const fs::path damped = Fresh("gate_damped");
  ASSERT_EQ(Shell(Batch(kSource + "/scenarios/case_1.yaml", 1, damped,
                        "--set controller.dls.epsilon=10 --set controller.dls.lambda_max=1"))
                .code,
            0);
  check = Shell(kTestbed + " check " + damped.string() + " --baseline " + baseline.string());
  EXPECT_EQ(check.code, 1) << check.output;
  EXPECT_NE(check.output.find("case I is worse"), std::string::npos) << check.output;

  // figures within the baseline, but the runs did not draw their path by the scenario's own
  // bound (case I's 2.8 um RMS against 1 um): a tracking failure fails the case
  const fs::path untracked = Fresh("gate_untracked");
  const Outcome batch = Shell(Batch(kSource + "/scenarios/case_1.yaml", 2, untracked,
                                    "--set simulation.max_circle_error_m=1e-6"));
  ASSERT_EQ(batch.code, 0) << batch.output;
  // (the batch's own lines say so, not "ok" alone)
  EXPECT_NE(batch.output.find("case_I/rep_00 ok, but tracking_failed: RMS circle error"),
            std::string::npos)
      << batch.output;
  EXPECT_NE(batch.output.find("2 runs, 0 failed, 2 kept their limits but lost the path"),
            std::string::npos)
      << batch.output;
  check = Shell(kTestbed + " check " + untracked.string() + " --baseline " + baseline.string());
  EXPECT_EQ(check.code, 1) << check.output;
  EXPECT_NE(check.output.find("case I is worse: 2 run(s) did not track their path (rep_00: "
                              "tracking_failed: RMS circle error"),
            std::string::npos)
      << check.output;
}

TEST(Gate, RefusesAMissingCaseOrAMalformedResultsDirectory) {
  const fs::path out = Fresh("gate_missing");
  ASSERT_EQ(Shell(Batch(kSource + "/scenarios/case_1.yaml", 1, out)).code, 0);
  // a gate that passes, then one that cannot judge: its JUnit says so, the pass does not stand
  const fs::path junit = out / "ci.xml";
  const std::string one = BaselineOf("I", Fresh("gate_missing_baseline")).string();
  ASSERT_EQ(Shell(kTestbed + " check " + out.string() + " --baseline " + one + " --junit " +
                  junit.string())
                .code,
            0);
  EXPECT_NE(Slurp(junit).find("failures=\"0\""), std::string::npos);
  Outcome check = Shell(kTestbed + " check " + out.string() + " --baseline " + kBaseline +
                        " --junit " + junit.string());
  EXPECT_EQ(check.code, 2) << check.output;
  // (every case missing named at once)
  EXPECT_NE(check.output.find("cases II, III, IV, V, VI of the baseline"), std::string::npos)
      << check.output;
  EXPECT_NE(Slurp(junit).find("errors=\"1\""), std::string::npos) << Slurp(junit);
  EXPECT_NE(Slurp(junit).find("cases II, III, IV, V, VI of the baseline"), std::string::npos)
      << Slurp(junit);
  EXPECT_EQ(Slurp(junit).find("failures=\"0\""), std::string::npos);

  check =
      Shell(kTestbed + " check " + out.string() + " --baseline " + (out / "nowhere.yaml").string());
  EXPECT_EQ(check.code, 2);
  EXPECT_NE(check.output.find("nowhere.yaml: no such baseline file"), std::string::npos)
      << check.output;
  // the tables of a case's folder, or of a file: said so
  for (const auto& [dir, said] :
       {std::pair<fs::path, std::string>{out / "case_I", "is a case's folder"},
        {out / "case_I" / "", "is a case's folder"},  // (with a trailing slash)
        {out / "case_I" / "rep_00", "is a run's folder"},
        {out / "summary.csv", "is a file, not a results directory"}}) {
    const Outcome wrong = Shell(kTestbed + " summary " + dir.string());
    EXPECT_EQ(wrong.code, 2) << wrong.output;
    EXPECT_NE(wrong.output.find(dir.string() + ": " + said), std::string::npos) << wrong.output;
    // the gate too, and it leaves no JUnit of its own in a folder given by mistake
    const Outcome gate = Shell(kTestbed + " check " + dir.string() + " --baseline " + one);
    EXPECT_EQ(gate.code, 2) << gate.output;
    EXPECT_NE(gate.output.find(dir.string() + ": " + said), std::string::npos) << gate.output;
    if (fs::is_directory(dir)) EXPECT_FALSE(fs::exists(dir / "junit.xml")) << dir;
  }
  // ... unless one stands there: a folder without runs, with a JUnit that passed
  const fs::path emptied = Fresh("gate_emptied");
  fs::create_directories(emptied);
  std::ofstream(emptied / "junit.xml") << "<testsuites tests=\"1\" failures=\"0\"/>\n";
  EXPECT_EQ(Shell(kTestbed + " check " + emptied.string() + " --baseline " + one).code, 2);
  EXPECT_NE(Slurp(emptied / "junit.xml").find("errors=\"1\""), std::string::npos)
      << Slurp(emptied / "junit.xml");

  std::ofstream(out / "case_I" / "rep_00" / "summary.json") << "{ not json";
  check = Shell(kTestbed + " check " + out.string() + " --baseline " + kBaseline);
  EXPECT_EQ(check.code, 2) << check.output;
  EXPECT_NE(check.output.find("rep_00/summary.json: not valid JSON"), std::string::npos)
      << check.output;

  // the tables of a directory without runs: an error, not an empty table
  const Outcome summary = Shell(kTestbed + " summary " + Fresh("gate_empty").string());
  EXPECT_EQ(summary.code, 2) << summary.output;
  fs::create_directories(Fresh("gate_empty2"));
  const Outcome empty =
      Shell(kTestbed + " summary " + (testing_support::TempPath("gate_empty2")).string());
  EXPECT_EQ(empty.code, 2) << empty.output;
  EXPECT_NE(empty.output.find("no runs here"), std::string::npos) << empty.output;

  check = Shell(kTestbed + " check " + (out / "nowhere").string() + " --baseline " + kBaseline);
  EXPECT_EQ(check.code, 2);
  EXPECT_NE(check.output.find("no such results directory"), std::string::npos) << check.output;
}

// The committed baseline's figures are means over repetitions with tolerances from their spread:
// on unchanged code the gate passes whatever the number of repetitions and the seed (a gate that
// cried wolf at ten repetitions, on the largest plastic ratio of cases V and VI, would be switched
// off).
TEST(Gate, PassesOnUnchangedCodeAtTwoFiveAndTenRepetitionsAndAnotherSeed) {
  const fs::path ten = Fresh("gate_ten");
  ASSERT_EQ(Shell(Batch(kAllCases, 10, ten, kGateOnly)).code, 0);
  for (int reps : {2, 5, 10}) {
    // the first `reps` repetitions of the ten are exactly a batch of `reps`
    const fs::path some = Fresh("gate_reps_" + std::to_string(reps));
    for (const auto& c : fs::directory_iterator(ten)) {
      if (!c.is_directory()) continue;
      for (int r = 0; r < reps; ++r) {
        char rep[16];
        std::snprintf(rep, sizeof(rep), "rep_%02d", r);
        fs::create_directories(some / c.path().filename());
        fs::copy(c.path() / rep, some / c.path().filename() / rep, fs::copy_options::recursive);
      }
    }
    const Outcome check = Shell(kTestbed + " check " + some.string() + " --baseline " + kBaseline);
    EXPECT_EQ(check.code, 0) << reps << " repetitions\n" << check.output;
  }
  const fs::path seed = Fresh("gate_seed");
  ASSERT_EQ(Shell(Batch(kAllCases, 3, seed, kGateOnly + " --set simulation.seed=7")).code, 0);
  const Outcome check = Shell(kTestbed + " check " + seed.string() + " --baseline " + kBaseline);
  EXPECT_EQ(check.code, 0) << "seed 7\n" << check.output;
  // every watched figure is a mean or a bound, never the largest over the runs
  const YAML::Node baseline = YAML::LoadFile(kBaseline);
  for (const auto& c : baseline["cases"]) {
    for (const auto& f : c.second) {
      const std::string statistic = f.second["statistic"].as<std::string>();
      EXPECT_TRUE(statistic == "mean" || statistic == "each") << f.first;
      EXPECT_NE(f.first.as<std::string>(), "max_plastic_ratio");
      if (statistic == "mean") {  // well conditioned: its spread small against its tolerance
        EXPECT_LE(4.0 * f.second["spread"].as<double>(),
                  f.second["tolerance"].as<double>() * (1 + 1e-5));  // 6 digits in the file
        EXPECT_LE(f.second["spread"].as<double>(), 0.1 * std::abs(f.second["value"].as<double>()));
        EXPECT_GE(f.second["reps"].as<int>(), 10);
      }
    }
  }
}

TEST(Gate, UpdateWritesTheMeansTheirSpreadsAndTolerancesAndACollapseFailsTheGate) {
  const fs::path out = Fresh("gate_update");
  ASSERT_EQ(Shell(Batch(kSource + "/scenarios/case_3.yaml", 5, out)).code, 0);
  const fs::path baseline = Fresh("gate_update_baseline") / "baseline.yaml";
  fs::create_directories(baseline.parent_path());
  ASSERT_EQ(
      Shell(kTestbed + " check " + out.string() + " --baseline " + baseline.string() + " --update")
          .code,
      0);
  // recomputed from the runs' own summary.json files, as a user would
  std::vector<double> v;
  for (int r = 0; r < 5; ++r) {
    char rep[16];
    std::snprintf(rep, sizeof(rep), "rep_%02d", r);
    v.push_back(
        testing_support::ReadJson(out / "case_III" / rep / "summary.json")["circle_error_rms_m"]
            .get<double>());
  }
  double mean = 0.0, var = 0.0;
  for (double x : v) mean += x / v.size();
  for (double x : v) var += (x - mean) * (x - mean) / (v.size() - 1);
  const YAML::Node w = YAML::LoadFile(baseline.string())["cases"]["III"]["circle_error_rms_m"];
  EXPECT_NEAR(w["value"].as<double>(), mean, 1e-5 * mean);
  EXPECT_NEAR(w["spread"].as<double>(), std::sqrt(var), 1e-4 * std::sqrt(var));
  EXPECT_EQ(w["reps"].as<int>(), 5);
  EXPECT_NEAR(w["tolerance"].as<double>(), std::max({4.0 * std::sqrt(var), 0.05 * mean, 1e-7}),
              1e-5 * mean);
  EXPECT_EQ(Shell(kTestbed + " check " + out.string() + " --baseline " + baseline.string()).code,
            0);
  // and what it was measured from: runs of 17.3 s
  EXPECT_DOUBLE_EQ(YAML::LoadFile(baseline.string())["measured"]["III"]["duration_s"].as<double>(),
                   17.3);

  // a figure that collapses to zero is not "better": the gate fails and says what to do
  for (int r = 0; r < 5; ++r) {
    char rep[16];
    std::snprintf(rep, sizeof(rep), "rep_%02d", r);
    const fs::path file = out / "case_III" / rep / "summary.json";
    nlohmann::json j = testing_support::ReadJson(file);
    j["circle_error_rms_m"] = 0.0;
    std::ofstream(file) << j.dump(2);
  }
  const Outcome collapsed =
      Shell(kTestbed + " check " + out.string() + " --baseline " + baseline.string());
  EXPECT_EQ(collapsed.code, 1) << collapsed.output;
  EXPECT_NE(collapsed.output.find("CHANGED (lower)"), std::string::npos) << collapsed.output;
  EXPECT_NE(collapsed.output.find("--update"), std::string::npos) << collapsed.output;
  // (or that these are runs of another set-up than the baseline's)
  EXPECT_NE(collapsed.output.find("another profile, are checked against their own baseline"),
            std::string::npos)
      << collapsed.output;
}

// a run's summary.json with `key` set to `value` (a run that stopped or did not track its path,
// without simulating one)
void Mark(const fs::path& run, const std::string& key, const std::string& value) {
  nlohmann::json j = testing_support::ReadJson(run / "summary.json");
  j[key] = value;
  std::ofstream(run / "summary.json") << j.dump(2);
}

// --update takes its figures from ok runs of every case the baseline has: results with a run
// that stopped or lost its path, or without one of its cases, are refused and the baseline stays
TEST(Gate, UpdateRefusesRunsThatStoppedAndDroppedCasesLeavingTheBaselineAsItWas) {
  const fs::path out = Fresh("gate_update_refused");
  ASSERT_EQ(Shell(Batch(kSource + "/scenarios/case_1.yaml", 2, out)).code, 0);
  const fs::path dir = Fresh("gate_update_refused_baseline");
  fs::create_directories(dir);
  const fs::path six = dir / "six.yaml";
  fs::copy_file(kBaseline, six);
  Outcome update =
      Shell(kTestbed + " check " + out.string() + " --baseline " + six.string() + " --update");
  EXPECT_EQ(update.code, 2) << update.output;
  EXPECT_NE(update.output.find("the baseline's case(s) II, III, IV, V, VI have no results here"),
            std::string::npos)
      << update.output;
  EXPECT_EQ(Slurp(six), Slurp(kBaseline)) << "the baseline is left as it was";
  // a baseline of case I alone takes these results
  const fs::path one = BaselineOf("I", dir / "one");
  EXPECT_EQ(
      Shell(kTestbed + " check " + out.string() + " --baseline " + one.string() + " --update").code,
      0);
  const std::string taken = Slurp(one);

  Mark(out / "case_I" / "rep_01", "status", "limit_violation: t = 1 s: joint 2 over its speed");
  update = Shell(kTestbed + " check " + out.string() + " --baseline " + one.string() + " --update");
  EXPECT_EQ(update.code, 2) << update.output;
  EXPECT_NE(update.output.find("case_I/rep_01: limit_violation: t = 1 s"), std::string::npos)
      << update.output;
  EXPECT_EQ(Slurp(one), taken);
  const fs::path fresh = dir / "new.yaml";
  EXPECT_EQ(
      Shell(kTestbed + " check " + out.string() + " --baseline " + fresh.string() + " --update")
          .code,
      2);
  EXPECT_FALSE(fs::exists(fresh));

  Mark(out / "case_I" / "rep_01", "status", "ok");
  Mark(out / "case_I" / "rep_00", "tracking", "tracking_failed: RMS circle error 2 um");
  update = Shell(kTestbed + " check " + out.string() + " --baseline " + one.string() + " --update");
  EXPECT_EQ(update.code, 2) << update.output;
  EXPECT_NE(update.output.find("case_I/rep_00: tracking_failed"), std::string::npos)
      << update.output;
  EXPECT_EQ(Slurp(one), taken);
}

// runs shorter than those the baseline was measured from (a quick CI run) are not judged against
// it: their figures are of another experiment
TEST(Gate, RefusesRunsOfAnotherLengthThanTheBaselinesOwn) {
  const fs::path out = Fresh("gate_short");
  ASSERT_EQ(Shell(Batch(kSource + "/scenarios/case_1.yaml", 1, out,
                        "--set simulation.duration_s=3 --set circle.duration_s=3"))
                .code,
            0);
  const std::string one = BaselineOf("I", Fresh("gate_short_baseline")).string();
  const Outcome check = Shell(kTestbed + " check " + out.string() + " --baseline " + one);
  EXPECT_EQ(check.code, 2) << check.output;
  EXPECT_NE(check.output.find("case_I/rep_00 simulated 3 s, and the baseline " + one +
                              " was measured from runs of 17.3 s: not comparable"),
            std::string::npos)
      << check.output;
}

// runs on another robot set-up than the baseline's (here a profile's latency) are not judged
// against it, and do not overwrite it: the ideal robot's figures and a profile's are of two
// experiments, each with a baseline of its own
TEST(Gate, RefusesRunsOfAnotherSetUpAndWillNotUpdateTheBaselineFromThem) {
  const fs::path out = Fresh("gate_setup");
  ASSERT_EQ(Shell(Batch(kSource + "/scenarios/case_1.yaml", 1, out,
                        "--profile " + kSource + "/scenarios/profiles/realistic.yaml:latency"))
                .code,
            0);
  const std::string one = BaselineOf("I", Fresh("gate_setup_baseline")).string();
  const std::string before = Slurp(one);
  const Outcome check = Shell(kTestbed + " check " + out.string() + " --baseline " + one);
  EXPECT_EQ(check.code, 2) << check.output;
  EXPECT_NE(check.output.find("case_I/rep_00 ran on another set-up than the baseline " + one +
                              " was measured on: interface.command_delay_periods 1 (the "
                              "baseline: 0): not comparable"),
            std::string::npos)
      << check.output;
  const Outcome update =
      Shell(kTestbed + " check " + out.string() + " --baseline " + one + " --update");
  EXPECT_EQ(update.code, 2) << update.output;
  EXPECT_NE(update.output.find("interface.command_delay_periods 1 (the baseline: 0): an update "
                               "would put another set-up's figures in its place"),
            std::string::npos)
      << update.output;
  EXPECT_EQ(Slurp(one), before);
  EXPECT_NE(update.output.find("where the set-up itself was meant to change, --update --new-setup"),
            std::string::npos)
      << update.output;
  // --new-setup is an update's alone
  EXPECT_EQ(Shell(kTestbed + " check " + out.string() + " --baseline " + one + " --new-setup").code,
            2);
  EXPECT_EQ(Slurp(one), before);
  // where the set-up itself was meant to change (a changed default), --update --new-setup puts
  // the runs' set-up and figures in the baseline's place, which then judges them
  const fs::path changed = Fresh("gate_setup_changed") / "baseline.yaml";
  fs::create_directories(changed.parent_path());
  fs::copy_file(one, changed);
  ASSERT_EQ(Shell(kTestbed + " check " + out.string() + " --baseline " + changed.string() +
                  " --update --new-setup")
                .code,
            0);
  EXPECT_EQ(
      YAML::LoadFile(changed.string())["measured"]["I"]["setup"]["interface.command_delay_periods"]
          .as<int>(),
      1);
  EXPECT_EQ(Shell(kTestbed + " check " + out.string() + " --baseline " + changed.string()).code, 0);

  // a baseline written from them records their set-up, and judges them
  const fs::path own = Fresh("gate_setup_own") / "baseline.yaml";
  fs::create_directories(own.parent_path());
  ASSERT_EQ(
      Shell(kTestbed + " check " + out.string() + " --baseline " + own.string() + " --update").code,
      0);
  const YAML::Node recorded = YAML::LoadFile(own.string())["measured"]["I"]["setup"];
  EXPECT_EQ(recorded["interface.command_delay_periods"].as<int>(), 1);
  EXPECT_EQ(recorded["robot.urdf"].as<std::string>(), "iiwa14_pen.urdf");
  EXPECT_FALSE(recorded["simulation.seed"]);
  const Outcome judged = Shell(kTestbed + " check " + out.string() + " --baseline " + own.string());
  EXPECT_EQ(judged.code, 0) << judged.output;

  // a key the baseline does not record (it was measured before the testbed had it) is not compared
  YAML::Node older = YAML::LoadFile(own.string());
  older["measured"]["I"]["setup"].remove("board.friction");
  {
    YAML::Emitter e;
    e << older;
    std::ofstream(own) << e.c_str();
  }
  const Outcome older_check =
      Shell(kTestbed + " check " + out.string() + " --baseline " + own.string());
  EXPECT_EQ(older_check.code, 0) << older_check.output;

  // a URDF whose name YAML reads as something else ("#" opens a comment) is recorded as text
  const fs::path odd = Fresh("gate_setup_urdf");
  fs::create_directories(odd);
  fs::copy_file(kSource + "/models/iiwa14_pen.urdf", odd / "arm #2.urdf");
  const fs::path odd_runs = Fresh("gate_setup_odd");
  ASSERT_EQ(Shell(Batch(kSource + "/scenarios/case_1.yaml", 1, odd_runs,
                        "--set 'robot.urdf=\"" + (odd / "arm #2.urdf").string() + "\"'"))
                .code,
            0);
  const fs::path odd_baseline = odd / "baseline.yaml";
  ASSERT_EQ(Shell(kTestbed + " check " + odd_runs.string() + " --baseline " +
                  odd_baseline.string() + " --update")
                .code,
            0);
  EXPECT_EQ(YAML::LoadFile(odd_baseline.string())["measured"]["I"]["setup"]["robot.urdf"]
                .as<std::string>(),
            "arm #2.urdf");
  const Outcome odd_check =
      Shell(kTestbed + " check " + odd_runs.string() + " --baseline " + odd_baseline.string());
  EXPECT_EQ(odd_check.code, 0) << odd_check.output;

  // a baseline records one set-up a case: an update from runs of two is refused
  const fs::path mixed = Fresh("gate_setup_mixed");
  ASSERT_EQ(Shell(Batch(kSource + "/scenarios/case_1.yaml", 2, mixed)).code, 0);
  const fs::path second = mixed / "case_I" / "rep_01" / "scenario.yaml";
  std::string text = Slurp(second);
  text.replace(text.find("command_delay_periods: 0"), 24, "command_delay_periods: 2");
  std::ofstream(second) << text;
  const fs::path mixed_baseline = Fresh("gate_setup_mixed_baseline") / "baseline.yaml";
  fs::create_directories(mixed_baseline.parent_path());
  const Outcome mixed_update = Shell(kTestbed + " check " + mixed.string() + " --baseline " +
                                     mixed_baseline.string() + " --update");
  EXPECT_EQ(mixed_update.code, 2) << mixed_update.output;
  EXPECT_NE(mixed_update.output.find("case_I/rep_01 ran on another set-up than rep_00: "
                                     "interface.command_delay_periods 2 (rep_00: 0)"),
            std::string::npos)
      << mixed_update.output;
  EXPECT_FALSE(fs::exists(mixed_baseline));
}

// a case fails naming its first run that stopped and why; a case of the results that the
// baseline lacks is said to be not judged (and skipped in the JUnit), not passed in silence
TEST(Gate, NamesTheFirstRunThatStoppedAndTheCasesItDidNotJudge) {
  const fs::path out = Fresh("gate_unjudged");
  ASSERT_EQ(
      Shell(Batch(kSource + "/scenarios/case_1.yaml " + kSource + "/scenarios/case_3.yaml", 1, out))
          .code,
      0);
  const std::string one = BaselineOf("I", Fresh("gate_unjudged_baseline")).string();
  Outcome check = Shell(kTestbed + " check " + out.string() + " --baseline " + one);
  EXPECT_EQ(check.code, 0) << check.output;
  EXPECT_NE(check.output.find("note: case(s) III of the results have no baseline in " + one +
                              ": not judged"),
            std::string::npos)
      << check.output;
  const std::string junit = Slurp(out / "junit.xml");
  EXPECT_NE(junit.find("tests=\"2\" failures=\"0\" skipped=\"1\""), std::string::npos) << junit;
  EXPECT_NE(junit.find("name=\"case_III\">\n      <skipped message=\"no baseline for case III"),
            std::string::npos)
      << junit;

  Mark(out / "case_I" / "rep_00", "status", "unstable: t = 2 s: the state is not finite");
  check = Shell(kTestbed + " check " + out.string() + " --baseline " + one);
  EXPECT_EQ(check.code, 1) << check.output;
  EXPECT_NE(check.output.find("case I is worse: 1 run(s) did not finish ok (rep_00: unstable: t "
                              "= 2 s: the state is not finite)"),
            std::string::npos)
      << check.output;
  // a run that crashed leaves the batch's record of it alone in its folder (no scenario.yaml):
  // it fails its case as any stopped run does, and no baseline is measured from it
  const fs::path run = out / "case_I" / "rep_00";
  for (const auto& e : fs::directory_iterator(run))
    if (e.path().filename() != "summary.json") fs::remove_all(e.path());
  Mark(run, "status", "crashed: signal 9");
  check = Shell(kTestbed + " check " + out.string() + " --baseline " + one);
  EXPECT_EQ(check.code, 1) << check.output;
  EXPECT_NE(check.output.find("case I is worse: 1 run(s) did not finish ok (rep_00: crashed: "
                              "signal 9)"),
            std::string::npos)
      << check.output;
  const fs::path update = Fresh("gate_crashed_update") / "baseline.yaml";
  check =
      Shell(kTestbed + " check " + out.string() + " --baseline " + update.string() + " --update");
  EXPECT_EQ(check.code, 2) << check.output;
  EXPECT_NE(check.output.find("rep_00: crashed: signal 9: a baseline is measured from runs that "
                              "finished ok"),
            std::string::npos)
      << check.output;
}

// tools/ablation.sh checks every variant before it replaces any: one the batch refuses (here all
// of them: no repetitions) stops it with the batch's message, the last results left as they were
// and no table written (a refused variant is not a row of "-", which says its runs stopped)
TEST(Ablation, ARefusedVariantStopsItBeforeAnythingIsReplaced) {
  const fs::path out = Fresh("ablation_refused");
  fs::create_directories(out / "ideal");
  std::ofstream(out / "ideal" / "summary.csv") << "the last ablation's\n";
  const Outcome o = Shell("TESTBED=" + kTestbed + " bash " + kSource + "/tools/ablation.sh " +
                          out.string() + " 0");
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find("--reps: expected a whole number from 1 to 10000, got '0'"),
            std::string::npos)
      << o.output;
  EXPECT_NE(o.output.find("variant 'ideal' refused (above): nothing run, nothing replaced"),
            std::string::npos)
      << o.output;
  EXPECT_EQ(Slurp(out / "ideal" / "summary.csv"), "the last ablation's\n");
  EXPECT_FALSE(fs::exists(out / "ablation.md"));
}

// an IDEAL_FROM that is no folder is refused before anything is replaced, as a refused variant is
TEST(Ablation, AnIdealFromThatIsNoFolderStopsItBeforeAnythingIsReplaced) {
  const fs::path out = Fresh("ablation_ideal_from");
  fs::create_directories(out / "ideal");
  std::ofstream(out / "ideal" / "summary.csv") << "the last ablation's\n";
  const Outcome o = Shell("TESTBED=" + kTestbed + " bash " + kSource + "/tools/ablation.sh " +
                          out.string() + " 1 " + (out / "none").string());
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find("IDEAL_FROM '" + (out / "none").string() +
                          "': no such folder (a batch's results): nothing run, nothing replaced"),
            std::string::npos)
      << o.output;
  EXPECT_EQ(Slurp(out / "ideal" / "summary.csv"), "the last ablation's\n");
  EXPECT_FALSE(fs::exists(out / "ablation.md"));
}

// A run that fails before it can write its own summary (here: a push on a link the robot does
// not have, found when the scene is built) is recorded by the batch with the reason it gave.
// a push on a link the robot lacks is the batch's error (exit 2, the field named, nothing
// written); a run that fails while it simulates carries its reason into the table
TEST(Batch, AFailedRunsRecordCarriesItsReasonInTheSummaryAndTheTable) {
  const fs::path bad = Fresh("batch_bad_push");
  const Outcome refused =
      Shell(Batch(kSource + "/scenarios/case_1.yaml", 2, bad,
                  "--set 'pushes=[{start_s: 1, body: iiwa_link_9, force_n: [0, 10, 0]}]'"));
  EXPECT_EQ(refused.code, 2) << refused.output;
  EXPECT_NE(refused.output.find("'pushes.0.body': 'iiwa_link_9' is not a link of the robot"),
            std::string::npos)
      << refused.output;
  EXPECT_FALSE(fs::exists(bad));

  const fs::path out = Fresh("batch_failed");
  const Outcome batch = Shell(Batch(kSource + "/scenarios/case_1.yaml", 2, out,
                                    "--set robot.servo.kp=1e9 --set robot.servo.kd=1"));
  EXPECT_EQ(batch.code, 3) << batch.output;
  const nlohmann::json record =
      testing_support::ReadJson(out / "case_I" / "rep_01" / "summary.json");
  const std::string status = record["status"].get<std::string>();
  EXPECT_EQ(status.rfind("limit_violation", 0), 0u) << status;
  const std::string table = Slurp(out / "summary.csv");
  EXPECT_NE(table.find("first_failure"), std::string::npos) << table;
  EXPECT_NE(table.find("rep_00: limit_violation"), std::string::npos) << table;
  EXPECT_NE(batch.output.find("FAILED: limit_violation"), std::string::npos) << batch.output;
}

// Results an older testbed wrote, without a figure added since, stay readable: the tables leave
// the figure's cells empty, the gate passes on what it watches
TEST(Batch, ResultsWithoutAFigureAddedSinceAreStillRead) {
  const fs::path out = Fresh("batch_older");
  ASSERT_EQ(Shell(Batch(kSource + "/scenarios/case_1.yaml", 2, out)).code, 0);
  for (const char* rep : {"rep_00", "rep_01"}) {
    const fs::path file = out / "case_I" / rep / "summary.json";
    nlohmann::json j = testing_support::ReadJson(file);
    j.erase("law_final_displacement_rad");  // (a figure these runs give: not null anyway)
    std::ofstream(file) << j.dump(2);
  }
  const Outcome summary = Shell(kTestbed + " summary " + out.string());
  ASSERT_EQ(summary.code, 0) << summary.output;
  const std::string table = Slurp(out / "summary.csv");
  EXPECT_NE(table.find("circle_error_rms_m_mean"), std::string::npos);
  // (the columns are every figure's: the old runs' has no value)
  const std::map<std::string, std::string> row =
      testing_support::ReadCsvTable(out / "summary.csv").rows.at(0);
  for (const char* column : {"law_final_displacement_rad_mean", "law_final_displacement_rad_min",
                             "law_final_displacement_rad_max"}) {
    ASSERT_TRUE(row.count(column)) << column;
    EXPECT_EQ(row.at(column), "") << column;
  }
  const Outcome check = Shell(kTestbed + " check " + out.string() + " --baseline " +
                              BaselineOf("I", Fresh("batch_older_baseline")).string());
  EXPECT_EQ(check.code, 0) << check.output;
}

// The table's statistics are of the runs that finished: a run stopped by a limit has figures of
// the part it ran, which must not pull the mean
TEST(Batch, TheTablesStatisticsLeaveOutTheRunsThatStopped) {
  const fs::path out = Fresh("batch_stopped");
  const std::string run =
      kTestbed + " run " + kSource + "/scenarios/case_4.yaml --quiet --out " + out.string();
  ASSERT_EQ(Shell(run).code, 0);
  // repetition 1: a push twenty times the paper's, a limit is passed and the run stops
  const Outcome stopped = Shell(run + " --rep 1 --set 'pushes.0.force_n=[0, -2000, 0]'");
  ASSERT_EQ(stopped.code, 3) << stopped.output;
  ASSERT_EQ(Shell(kTestbed + " summary " + out.string()).code, 0);
  const nlohmann::json ok = testing_support::ReadJson(out / "case_IV/rep_00/summary.json");
  std::ifstream table(out / "summary.csv");
  std::string header, row;
  std::getline(table, header);
  std::getline(table, row);
  auto cell = [&](const std::string& name) {
    std::stringstream h(header), r(row);
    for (std::string key, value; std::getline(h, key, ',') && std::getline(r, value, ',');) {
      if (key == name) return value;
    }
    return std::string("(none)");
  };
  EXPECT_EQ(cell("reps"), "2");
  EXPECT_EQ(cell("failed"), "1");
  EXPECT_EQ(std::stod(cell("circle_error_rms_m_mean")), ok["circle_error_rms_m"].get<double>());
  EXPECT_EQ(cell("circle_error_rms_m_min"), cell("circle_error_rms_m_max"));
}

TEST(Sweep, AKeySweptTwiceOrWrittenTwiceInASweepFileIsRefused) {
  const fs::path out = Fresh("sweep_twice");
  const fs::path file = Fresh("sweep_twice_file") / "sweep.yaml";
  fs::create_directories(file.parent_path());
  std::ofstream(file) << "tasks.0.gain_per_s: [10, 20]\ntasks.0.gain_per_s: [30]\n";
  Outcome o = Shell(kTestbed + " batch " + kSource + "/scenarios/case_1.yaml --reps 1 --out " +
                    out.string() + " --sweep-file " + file.string());
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find("sweep.yaml:2: 'tasks.0.gain_per_s': written twice (first at line 1)"),
            std::string::npos)
      << o.output;
  o = Shell(kTestbed + " batch " + kSource + "/scenarios/case_1.yaml --reps 1 --out " +
            out.string() + " --sweep simulation.seed=1,2 --sweep simulation.seed=3");
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find("--sweep 'simulation.seed': swept twice"), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(out / "point_000")) << "nothing runs";
}

// a swept value the scenario refuses is named with where it was given (the option, or the sweep
// file's line) and the value, not as a --set; nothing is written
TEST(Sweep, ABadValueOrKeyNamesTheSweepAndTheValue) {
  const fs::path out = Fresh("sweep_bad");
  const std::string batch =
      kTestbed + " batch " + kSource + "/scenarios/case_4.yaml --reps 1 --out " + out.string();
  Outcome o = Shell(batch + " --sweep tasks.1.Cd=30,-60");
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(
      o.output.find("case_4.yaml: --sweep, its value -60 of 'tasks.1.Cd': expected numbers > 0"),
      std::string::npos)
      << o.output;
  o = Shell(batch + " --sweep tasks.1.cd=30,60,90 --sweep tasks.1.Md=1,2");
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find("--sweep, its value 30 of 'tasks.1.cd': unknown key"), std::string::npos)
      << o.output;
  // (said once, not once a value)
  EXPECT_EQ(o.output.find("its value 60 of"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("(the same for its value(s) 60, 90)\n"), std::string::npos) << o.output;
  const fs::path file = Fresh("sweep_bad_file") / "sweep.yaml";
  fs::create_directories(file.parent_path());
  std::ofstream(file) << "tasks.1.Cd:\n  - 30\n  - -60\n";
  o = Shell(batch + " --sweep-file " + file.string());
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find("sweep file " + file.string() + ":3, its value -60 of 'tasks.1.Cd'"),
            std::string::npos)
      << o.output;
  EXPECT_EQ(o.output.find("--set"), std::string::npos) << o.output;
  // a number in quotes is text, refused as in a scenario (not read as the number)
  std::ofstream(file) << "tasks.1.Cd: [30, \"60\"]\n";
  o = Shell(batch + " --sweep-file " + file.string());
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find("sweep file " + file.string() +
                          ":1, its value \"60\" of 'tasks.1.Cd': expected a number, got \"60\" in "
                          "quotes, which YAML reads as text"),
            std::string::npos)
      << o.output;
  // a sweep file that is not YAML: its line named
  std::ofstream(file) << "tasks.1.Cd: [30, 60\nsimulation.seed: [3]\n";
  o = Shell(batch + " --sweep-file " + file.string());
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find(file.string() + ":2: cannot read the sweep file: malformed YAML: "),
            std::string::npos)
      << o.output;
  // a sweep file that sweeps nothing: refused, not run as a plain batch
  std::ofstream(file) << "{}\n";
  o = Shell(batch + " --sweep-file " + file.string());
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find(file.string() + ": expected a mapping of key.path: [values]"),
            std::string::npos)
      << o.output;
  EXPECT_FALSE(fs::exists(out)) << "nothing is written";
}

TEST(Sweep, TwoParametersGiveATidyTableOneRowPerPointAndRepetition) {
  const fs::path out = Fresh("sweep");
  const Outcome run =
      Shell(Batch(kSource + "/scenarios/case_4.yaml", 1, out,
                  "--sweep tasks.1.Cd=30,60 --sweep 'pushes.0.force_n=[0, -50, 0],[0, -100, 0]'"));
  ASSERT_EQ(run.code, 0) << run.output;
  // the batch and `summary` name both tables they wrote
  const std::string both = (out / "summary.csv").string() + " and " + (out / "sweep.csv").string();
  EXPECT_NE(run.output.find("summary: " + both), std::string::npos) << run.output;
  const Outcome summary =
      Shell(std::string(testing_support::kTestbedBinary) + " summary " + out.string());
  EXPECT_EQ(summary.code, 0) << summary.output;
  EXPECT_NE(summary.output.find(both), std::string::npos) << summary.output;
  const std::string tidy = Slurp(out / "sweep.csv");
  std::istringstream lines(tidy);
  std::string header, line;
  std::getline(lines, header);
  EXPECT_EQ(header.rfind("point,tasks.1.Cd,pushes.0.force_n,case,rep,seed,status,", 0), 0u)
      << header;
  EXPECT_NE(header.find("circle_error_rms_m"), std::string::npos);
  int rows = 0;
  while (std::getline(lines, line)) ++rows;
  EXPECT_EQ(rows, 4);
  EXPECT_NE(tidy.find("point_003,60,\"[0, -100, 0]\",IV,0,"), std::string::npos) << tidy;
  // sweep.yaml records each point's values as YAML values: a list as a list
  const YAML::Node grid = YAML::LoadFile((out / "sweep.yaml").string());
  ASSERT_EQ(grid.size(), 4u);
  EXPECT_EQ(grid[3]["parameters"]["tasks.1.Cd"].as<double>(), 60.0);
  EXPECT_EQ(grid[3]["parameters"]["pushes.0.force_n"].as<std::vector<double>>(),
            (std::vector<double>{0, -100, 0}));
  EXPECT_TRUE(fs::exists(out / "point_000" / "case_IV" / "rep_00" / "summary.json"));
  // the point's run recorded the values it ran with
  const YAML::Node resolved =
      YAML::LoadFile((out / "point_000/case_IV/rep_00/scenario.yaml").string());
  EXPECT_EQ(resolved["tasks"][1]["Cd"].as<double>(), 30.0);
}

TEST(Sweep, ASweepFileGivesTheSameGridAsTheCommandLine) {
  const fs::path out = Fresh("sweep_file");
  fs::create_directories(out.parent_path());
  const fs::path file = testing_support::TempPath("sweep.yaml");
  std::ofstream(file) << "tasks.0.gain_per_s: [20, 50]\nsimulation.seed: [3]\n";
  const Outcome run =
      Shell(Batch(kSource + "/scenarios/case_1.yaml", 1, out, "--sweep-file " + file.string()));
  ASSERT_EQ(run.code, 0) << run.output;
  const std::string tidy = Slurp(out / "sweep.csv");
  EXPECT_EQ(tidy.rfind("point,tasks.0.gain_per_s,simulation.seed,case,rep,seed,", 0), 0u) << tidy;
  EXPECT_NE(tidy.find("point_001,50,3,I,0,3,ok,"), std::string::npos) << tidy;
  // and a malformed one is refused before anything runs
  std::ofstream(file) << "tasks.0.gain_per_s: 20\n";
  const Outcome bad = Shell(Batch(kSource + "/scenarios/case_1.yaml", 1, Fresh("sweep_bad"),
                                  "--sweep-file " + file.string()));
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find("expected a list of values"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(testing_support::TempPath("sweep_bad") / "point_000"));
}

// a sweep resumed with other values: from the moment its new grid is written, no run of an old
// value stands where the tables would label it with a new one (here the new jobs are only
// emitted, so they have not run yet); what did not change stays
TEST(Sweep, AResumeWithNewValuesLeavesNoRunUnderAnotherValuesLabel) {
  const fs::path out = Fresh("sweep_resumed");
  const std::string scenario = kSource + "/scenarios/case_1.yaml";
  const std::string quick = "--no-push-free --no-timeseries --set simulation.duration_s=0.1 ";
  ASSERT_EQ(Shell(Batch(scenario, 1, out, quick + "--sweep tasks.0.gain_per_s=40,50")).code, 0);
  const std::string kept = Slurp(out / "point_000" / "case_I" / "rep_00" / "summary.json");
  const fs::path jobs = testing_support::TempPath("sweep_resumed.jobs");
  fs::remove(jobs);
  const Outcome emitted = Shell(
      Batch(scenario, 1, out,
            quick + "--resume --sweep tasks.0.gain_per_s=40,60 --emit-jobs " + jobs.string()));
  ASSERT_EQ(emitted.code, 0) << emitted.output;
  // (the resumed job list holds the new value's run alone: point 0 has finished)
  const std::string list = Slurp(jobs);
  EXPECT_EQ(std::count(list.begin(), list.end(), '\n'), 1) << list;
  EXPECT_NE(list.find("point_001"), std::string::npos) << list;
  EXPECT_NE(emitted.output.find("resuming: 1 of 2 runs finished"), std::string::npos)
      << emitted.output;
  const Outcome summary = Shell(kTestbed + " summary " + out.string());
  ASSERT_EQ(summary.code, 0) << summary.output;
  const std::string tidy = Slurp(out / "sweep.csv");
  EXPECT_EQ(tidy.find("point_001,"), std::string::npos) << tidy;  // (its run is yet to come)
  EXPECT_NE(tidy.find("point_000,40,I,0,"), std::string::npos) << tidy;
  EXPECT_EQ(Slurp(out / "point_000" / "case_I" / "rep_00" / "summary.json"), kept);
  // the resume itself, run here: the new value's run under its label
  ASSERT_EQ(
      Shell(Batch(scenario, 1, out, quick + "--resume --sweep tasks.0.gain_per_s=40,60")).code, 0);
  const YAML::Node resolved =
      YAML::LoadFile((out / "point_001" / "case_I" / "rep_00" / "scenario.yaml").string());
  EXPECT_EQ(resolved["tasks"][0]["gain_per_s"].as<double>(), 60.0);
  EXPECT_EQ(Slurp(out / "point_000" / "case_I" / "rep_00" / "summary.json"), kept);
  fs::remove(jobs);
}

TEST(EmittedJobs, RunUnderGnuParallelWithTheBuiltInRunnersResults) {
  const fs::path builtin = Fresh("jobs_builtin"), external = Fresh("jobs_parallel");
  const fs::path jobs = testing_support::TempPath("jobs.txt");
  const std::string scenarios =
      kSource + "/scenarios/case_1.yaml " + kSource + "/scenarios/case_3.yaml";
  ASSERT_EQ(Shell(Batch(scenarios, 2, builtin)).code, 0);
  ASSERT_EQ(Shell(Batch(scenarios, 2, external, "--emit-jobs " + jobs.string())).code, 0);
  EXPECT_FALSE(fs::exists(external / "case_I"));  // nothing ran
  const Outcome parallel = Shell("parallel --will-cite -j2 < " + jobs.string());
  ASSERT_EQ(parallel.code, 0) << parallel.output;
  ASSERT_EQ(Shell(kTestbed + " summary " + external.string()).code, 0);
  for (const char* run : {"case_I/rep_00", "case_I/rep_01", "case_III/rep_00", "case_III/rep_01"}) {
    EXPECT_EQ(Slurp(builtin / run / "timeseries.csv"), Slurp(external / run / "timeseries.csv"))
        << run;
    nlohmann::json a = testing_support::ReadJson((builtin / run / "summary.json").string());
    nlohmann::json b = testing_support::ReadJson((external / run / "summary.json").string());
    for (const std::string& timing : kTimingKeys) a.erase(timing), b.erase(timing);
    EXPECT_EQ(a, b) << run;
  }
  // the gate and the tables work on the merged results whichever engine made them
  const fs::path baseline = BaselineOf("I", Fresh("jobs_baseline"));
  EXPECT_EQ(
      Shell(kTestbed + " check " + external.string() + " --baseline " + baseline.string()).code, 0);
  EXPECT_TRUE(fs::exists(external / "summary.csv"));
  const Outcome report = Shell(kTestbed + " report " + external.string());
  EXPECT_EQ(report.code, 0) << report.output;
  EXPECT_NE(Slurp(external / "report.md").find("| III | circle, Voigt |"), std::string::npos);
  EXPECT_TRUE(fs::exists(external / "figures" / "case_III_torques.png"));
  EXPECT_NE(Slurp(external / "report.md").find("**Per push**"), std::string::npos);
  // the paper's other figures beside ours: case III's row with the paper's range and direction
  EXPECT_NE(Slurp(external / "report.md").find(" | −32.2 … 34.8 | "), std::string::npos);
  EXPECT_NE(Slurp(external / "report.md").find(" | opposite |"), std::string::npos);
  EXPECT_EQ(Slurp(external / "report.md").find("one effect at a time"), std::string::npos);
  // and the ablation's table, when tools/ablation.sh wrote it
  fs::create_directories(external / "ablation");
  std::ofstream(external / "ablation" / "ablation.md") << "| variant | case |\n|---|---|\n";
  ASSERT_EQ(Shell(kTestbed + " report " + external.string()).code, 0);
  EXPECT_NE(Slurp(external / "report.md").find("one effect at a time"), std::string::npos);
  EXPECT_NE(Slurp(external / "report.md").find("| variant | case |"), std::string::npos);
  // and the hands' contacts, when the main job ran scenarios/human into DIR/human
  ASSERT_EQ(
      Shell(kTestbed + " run " + kSource + "/scenarios/human/press_stiff.yaml --quiet --out " +
            (external / "human").string())
          .code,
      0);
  ASSERT_EQ(Shell(kTestbed + " report " + external.string()).code, 0);
  EXPECT_NE(Slurp(external / "report.md").find("| press_stiff | press | iiwa_link_4 |"),
            std::string::npos);
  // a run that failed before its pushes settled lacks their figures: the table shows dashes
  const fs::path first = external / "case_III" / "rep_00" / "summary.json";
  nlohmann::json failed = testing_support::ReadJson(first.string());
  for (auto& p : failed["pushes"]) {
    for (const char* key :
         {"plastic_ratio", "ringing_ratio", "settled_displacement_rad", "peak_tau_ext_true_nm"}) {
      p.erase(key);
    }
  }
  std::ofstream(first) << failed.dump(2);
  const Outcome again = Shell(kTestbed + " report " + external.string());
  EXPECT_EQ(again.code, 0) << again.output;
  // (the peak torque a dash, without its unit)
  EXPECT_TRUE(
      std::regex_search(Slurp(external / "report.md"), std::regex(R"(\| iiwa_link_\d \| — \|)")));
  // and any single run's figures
  const Outcome run_figures = Shell("/usr/bin/python3 " + kSource + "/tools/figures.py --run " +
                                    (external / "case_III" / "rep_01").string());
  EXPECT_EQ(run_figures.code, 0) << run_figures.output;
  EXPECT_TRUE(fs::exists(external / "case_III" / "rep_01" / "figures" / "case_III_path.svg"));
}

// a report's figures replace the last report's whole: none is left of what the results no longer
// hold (its section neither), and a report whose plotting fails leaves the last one as it was
TEST(Report, AReportReplacesTheLastOneWholeAndOneThatFailsLeavesItAsItWas) {
  const fs::path out = Fresh("report_replace");
  ASSERT_EQ(Shell(Batch(kSource + "/scenarios/case_3.yaml", 1, out)).code, 0);
  ASSERT_EQ(Shell(Batch(kSource + "/scenarios/isolated/voigt.yaml " + kSource +
                            "/scenarios/isolated/maxwell.yaml",
                        1, out / "isolated"))
                .code,
            0);
  ASSERT_EQ(Shell(kTestbed + " report " + out.string()).code, 0);
  EXPECT_TRUE(fs::exists(out / "figures" / "voigt_vs_maxwell.png"));
  EXPECT_NE(Slurp(out / "report.md").find("voigt_vs_maxwell.png"), std::string::npos);
  fs::remove_all(out / "isolated");
  ASSERT_EQ(Shell(kTestbed + " report " + out.string()).code, 0);
  EXPECT_FALSE(fs::exists(out / "figures" / "voigt_vs_maxwell.png"));
  EXPECT_EQ(Slurp(out / "report.md").find("voigt_vs_maxwell.png"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "figures" / "case_III_torques.png"));

  auto figures = [&] {
    std::map<std::string, std::string> files;
    for (const auto& e : fs::directory_iterator(out / "figures"))
      files[e.path().filename().string()] = Slurp(e.path());
    return files;
  };
  const std::string report = Slurp(out / "report.md");
  const auto drawn = figures();
  // frames that are not PNGs: case III's contact sheet cannot be drawn
  const fs::path renders = out / "renders";
  fs::create_directories(renders / "case_III" / "overview");
  for (int k = 0; k < 40; ++k) {
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%05d.png", k);
    std::ofstream(renders / "case_III" / "overview" / name) << "not a PNG";
  }
  const nlohmann::json run =
      testing_support::ReadJson((out / "case_III" / "rep_00" / "summary.json").string());
  std::ofstream(renders / "case_III" / "overview" / "run.json") << nlohmann::json{
      {"run", fs::absolute(out / "case_III" / "rep_00").string()},
      {"seed", run.at("seed")},
      {"scenario", sim::ContentDigest(Slurp(out / "case_III" / "rep_00" /
                                            "scenario.yaml"))}}.dump();
  const Outcome failed =
      Shell(kTestbed + " report " + out.string() + " --render-dir " + renders.string());
  EXPECT_NE(failed.code, 0) << failed.output;
  EXPECT_NE(failed.output.find("the plotting step failed"), std::string::npos) << failed.output;
  EXPECT_EQ(Slurp(out / "report.md"), report);
  EXPECT_TRUE(figures() == drawn);
  EXPECT_FALSE(fs::exists(out / ".figures.partial"));
  EXPECT_FALSE(fs::exists(out / ".figures.old"));
}

// a batch clears the staging directories of runs that died, not those another batch is writing
// (a run of its own under the same directory), and a file that cannot be moved into place leaves
// no temporary beside it
TEST(Batch, ClearsTheStagingOfRunsThatDiedNotOfRunsUnderWay) {
  const fs::path out = Fresh("staging_owner");
  const pid_t dead = fork();
  if (dead == 0) _exit(0);
  waitpid(dead, nullptr, 0);
  const fs::path live = out / "human" / "case_I" / (".rep_00.tmp-" + std::to_string(getpid()));
  const fs::path left = out / "human" / "case_I" / (".rep_01.tmp-" + std::to_string(dead));
  fs::create_directories(live);
  fs::create_directories(left);
  ASSERT_EQ(
      Shell(Batch(kSource + "/scenarios/case_1.yaml", 1, out, "--set simulation.duration_s=0.2"))
          .code,
      0);
  EXPECT_TRUE(fs::exists(live));
  EXPECT_FALSE(fs::exists(left));

  const fs::path dir = Fresh("atomic_into_directory");
  fs::create_directories(dir / "scene.xml");
  const Outcome o = Shell(kTestbed + " scene " + kSource + "/scenarios/case_1.yaml -o " +
                          (dir / "scene.xml").string());
  EXPECT_EQ(o.code, 2) << o.output;
  std::vector<std::string> entries;
  for (const auto& e : fs::directory_iterator(dir)) entries.push_back(e.path().filename().string());
  EXPECT_EQ(entries, std::vector<std::string>{"scene.xml"});
}

// a batch never mixes its runs with others in its tables: another sweep's grid stays as it was
// when a sweep is refused (and when jobs are only emitted), a sweep and a plain batch do not
// share a directory, nor does a batch with another case's runs or more repetitions than its own
// (--resume included)
TEST(Batch, NeverMixesItsRunsWithOthers) {
  const std::string one = kSource + "/scenarios/case_1.yaml";
  const std::string two = kSource + "/scenarios/case_2.yaml";
  const std::string short_run = "--set simulation.duration_s=0.2 ";
  const fs::path swept = Fresh("mix_sweep");
  ASSERT_EQ(Shell(Batch(one, 1, swept, short_run + "--sweep simulation.seed=1,2")).code, 0);
  const std::string grid = Slurp(swept / "sweep.yaml");
  const std::string other = short_run + "--sweep simulation.max_circle_error_m=0.5,0.7";
  Outcome o = Shell(Batch(one, 1, swept, other));
  EXPECT_EQ(o.code, 2) << o.output;
  o = Shell(Batch(one, 1, swept, other + " --emit-jobs " + (swept / "jobs.txt").string()));
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_EQ(Slurp(swept / "sweep.yaml"), grid);
  o = Shell(Batch(one, 1, swept, short_run));
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find("is a sweep's"), std::string::npos) << o.output;
  // not with --force either: the sweep's tables would leave the batch's own runs out, and a
  // plain batch's would not hold the sweep's points
  o = Shell(Batch(one, 1, swept, short_run + "--force"));
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find("one folder's tables cannot count both"), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(swept / "case_I")) << "nothing is written";
  EXPECT_EQ(Slurp(swept / "sweep.yaml"), grid);

  const fs::path plain = Fresh("mix_plain");
  ASSERT_EQ(Shell(Batch(one + " " + two, 3, plain, short_run)).code, 0);
  o = Shell(Batch(one, 1, plain, short_run + "--sweep simulation.seed=1,2"));
  EXPECT_EQ(o.code, 2) << o.output;
  o = Shell(Batch(one, 1, plain, short_run + "--sweep simulation.seed=1,2 --force"));
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find("one folder's tables cannot count both"), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(plain / "sweep.yaml")) << "nothing is written";
  // (refused before anything is made: not even the folder for its frames)
  const fs::path frames = Fresh("mix_plain_frames");
  o = Shell(Batch(one, 3, plain, short_run + "--render --render-dir " + frames.string()));
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find("case_II holds runs of a case this batch does not run"),
            std::string::npos)
      << o.output;
  EXPECT_FALSE(fs::exists(frames));
  o = Shell(Batch(one + " " + two, 2, plain, short_run + "--resume"));
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find("rep_02 is not one of this batch's repetitions"), std::string::npos)
      << o.output;
  // what --resume cannot mend, the message does not offer it for (--resume refuses it as well)
  for (const std::string& resume : {"", "--resume"}) {
    o = Shell(Batch(one + " " + two, 2, plain, short_run + resume));
    EXPECT_EQ(o.code, 2) << o.output;
    EXPECT_EQ(o.output.find("--resume"), std::string::npos) << resume << ": " << o.output;
    EXPECT_NE(o.output.find("or --force to write there anyway"), std::string::npos) << o.output;
  }
}

// --resume runs again what differs, in place of what was there; a run that fails in place of
// another leaves its record alone in the directory, and the tables count it as failed
// two scenarios of one case name (a copy with one law changed) would write into one run's
// directory, one run over the other: the batch refuses them before anything runs, as it does one
// file given twice
TEST(Batch, RefusesTwoScenariosOfOneCaseName) {
  const fs::path dir = Fresh("same_case");
  fs::create_directories(dir);
  std::string text = Slurp(kSource + "/scenarios/case_3.yaml");
  text.replace(text.find("type: voigt"), 11, "type: maxwell");
  text.replace(text.find("../models/"), 10, std::string(kSource) + "/models/");
  std::ofstream(dir / "maxwell.yaml") << text;
  const std::string voigt = kSource + "/scenarios/case_3.yaml",
                    maxwell = (dir / "maxwell.yaml").string();
  const fs::path out = dir / "out";
  for (const std::string& jobs :
       {std::string(""), std::string("--emit-jobs ") + (dir / "jobs.txt").string()}) {
    SCOPED_TRACE(jobs);
    const Outcome o = Shell(Batch(voigt + " " + maxwell, 2, out, jobs));
    EXPECT_EQ(o.code, 2) << o.output;
    EXPECT_NE(o.output.find(voigt + " and " + maxwell +
                            " are both case 'III': their runs would "
                            "write into one directory, " +
                            (out / "case_III" / "rep_00").string()),
              std::string::npos)
        << o.output;
    EXPECT_FALSE(fs::exists(out)) << "nothing is written";
  }
  const Outcome twice = Shell(Batch(voigt + " " + voigt, 1, out));
  EXPECT_EQ(twice.code, 2) << twice.output;
  EXPECT_NE(twice.output.find(voigt + " is given twice: give it once"), std::string::npos)
      << twice.output;
  EXPECT_FALSE(fs::exists(out));
  // (the same file by another path)
  const std::string again = kSource + "/scenarios/./case_3.yaml";
  const Outcome by_two_paths = Shell(Batch(voigt + " " + again, 1, out));
  EXPECT_EQ(by_two_paths.code, 2) << by_two_paths.output;
  EXPECT_NE(by_two_paths.output.find(voigt + " (as " + again + ") is given twice"),
            std::string::npos)
      << by_two_paths.output;
  EXPECT_FALSE(fs::exists(out));
}

// a run that ended while its push still acted has no figures against its push-free twin, and is
// finished all the same: --resume keeps it
TEST(Batch, AResumeKeepsARunWhoseEndCutOffItsPush) {
  const fs::path out = Fresh("resume_cut");
  const std::string cut = "--set simulation.duration_s=2.2 --set circle.duration_s=17.3";
  ASSERT_EQ(Shell(Batch(kSource + "/scenarios/case_4.yaml", 1, out, cut)).code, 0);
  const nlohmann::json run =
      testing_support::ReadJson((out / "case_IV" / "rep_00" / "summary.json").string());
  ASSERT_EQ(run["pushes"].size(), 1u);
  ASSERT_FALSE(run["pushes"][0]["ended"].get<bool>());
  const Outcome o = Shell(Batch(kSource + "/scenarios/case_4.yaml", 1, out, cut + " --resume"));
  EXPECT_EQ(o.code, 0) << o.output;
  EXPECT_NE(o.output.find("resuming: 1 of 1 runs finished, 0 to run"), std::string::npos)
      << o.output;
}

// a run with a hand made without its push-free twin (--no-push-free) lacks the twin's reference
// in its time series (q_ref): a resume that wants the twin runs it again, as for a push
TEST(Batch, AResumeRunsAgainAHandsRunMadeWithoutItsTwin) {
  const fs::path out = Fresh("resume_hand");
  const std::string hand = kSource + "/scenarios/human/press_stiff.yaml";
  const std::string quick = "--set simulation.duration_s=3";
  ASSERT_EQ(Shell(Batch(hand, 1, out, quick + " --no-push-free")).code, 0);
  const fs::path series = out / "case_press_stiff" / "rep_00" / "timeseries.csv";
  ASSERT_TRUE(fs::exists(series));
  EXPECT_EQ(Slurp(series).find("q_ref"), std::string::npos);
  const Outcome o = Shell(Batch(hand, 1, out, quick + " --resume"));
  EXPECT_EQ(o.code, 0) << o.output;
  EXPECT_NE(o.output.find("resuming: 0 of 1 runs finished, 1 to run"), std::string::npos)
      << o.output;
  EXPECT_NE(Slurp(series).find("q_ref"), std::string::npos);
}

// a run's folder that the batch does not write and that holds no summary.json (its tables would
// refuse it) is said before anything runs, with --force too, not after every run has run
TEST(Batch, AFolderWithoutASummaryItWouldNotWriteIsSaidBeforeItRuns) {
  const fs::path out = Fresh("forced_stray");
  const std::string one = kSource + "/scenarios/case_1.yaml";
  const std::string quick = "--set simulation.duration_s=0.2";
  ASSERT_EQ(Shell(Batch(one, 1, out, quick)).code, 0);
  const std::string before = Slurp(out / "case_I" / "rep_00" / "summary.json");
  fs::create_directories(out / "case_I" / "rep_05");
  const Outcome o = Shell(Batch(one, 1, out, quick + " --force"));
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find((out / "case_I" / "rep_05").string() +
                          ": no summary.json (not a run of this batch"),
            std::string::npos)
      << o.output;
  EXPECT_EQ(o.output.find("[1/1]"), std::string::npos) << "nothing ran: " << o.output;
  EXPECT_EQ(Slurp(out / "case_I" / "rep_00" / "summary.json"), before);
}

// a resumed batch keeps the runs that failed (the same seed fails the same way) and exits as the
// batch did: 3 where any of its runs failed, kept or run now, so a resumed CI step does not pass
TEST(Batch, AResumeKeepingFailedRunsExitsThreeAndSaysSo) {
  const fs::path out = Fresh("resume_failed");
  const std::string failing =
      "--set simulation.duration_s=1 --set robot.servo.kp=1e9 "
      "--set robot.servo.kd=1";
  ASSERT_EQ(Shell(Batch(kSource + "/scenarios/case_1.yaml", 2, out, failing)).code, 3);
  const Outcome o = Shell(Batch(kSource + "/scenarios/case_1.yaml", 2, out, failing + " --resume"));
  EXPECT_EQ(o.code, 3) << o.output;
  EXPECT_NE(o.output.find("resuming: 2 of 2 runs finished (2 of them failed), 0 to run"),
            std::string::npos)
      << o.output;
  EXPECT_NE(o.output.find("0 runs, 0 failed, and 2 failed runs kept"), std::string::npos)
      << o.output;
}

TEST(Batch, AResumedOrForcedRunReplacesTheLastOneWhole) {
  const std::string one = kSource + "/scenarios/case_1.yaml";
  const fs::path out = Fresh("replace_run");
  ASSERT_EQ(Shell(Batch(one, 2, out, "--set simulation.duration_s=0.2")).code, 0);
  Outcome o =
      Shell(Batch(one, 2, out, "--set simulation.duration_s=0.2 --set simulation.seed=5 --resume"));
  ASSERT_EQ(o.code, 0) << o.output;
  for (const char* rep : {"rep_00", "rep_01"}) {
    const nlohmann::json s =
        testing_support::ReadJson((out / "case_I" / rep / "summary.json").string());
    EXPECT_EQ(s.at("seed").get<int>(), 5 + (rep[5] - '0')) << rep;
  }
  // a run killed while it simulates, in place of an ok one: its record alone is left
  const std::string killer =
      "batch=$!; for i in $(seq 100); do pkill -KILL -P $batch && break; sleep 0.1; done";
  o = Shell(Batch(one, 1, out, "--set simulation.duration_s=400 --force") + " & " + killer +
            "; wait $batch");
  EXPECT_EQ(o.code, 3) << o.output;
  const nlohmann::json killed =
      testing_support::ReadJson((out / "case_I" / "rep_00" / "summary.json").string());
  EXPECT_EQ(killed.at("status").get<std::string>().rfind("crashed: signal 9", 0), 0u) << killed;
  EXPECT_EQ(killed.at("tracking").get<std::string>(), "not judged: the run stopped") << killed;
  // (the record names the run as the run would have: its case and its seed, for the tables)
  EXPECT_EQ(killed.at("case").get<std::string>(), "I") << killed;
  EXPECT_EQ(killed.at("seed").get<int>(), 1) << killed;  // (case_1.yaml's seed, repetition 0)
  EXPECT_FALSE(fs::exists(out / "case_I" / "rep_00" / "timeseries.csv"));
  EXPECT_NE(Slurp(out / "summary.csv").find("I,2,1,"), std::string::npos)
      << Slurp(out / "summary.csv");
  // and a configuration error found in a run is the batch's, before anything is written
  const fs::path unreachable = Fresh("replace_run_unreachable");
  o = Shell(Batch(one, 2, unreachable, "--set circle.radius_m=1.8"));
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find("'circle.radius_m': the circle leaves the robot's reach"),
            std::string::npos)
      << o.output;
  EXPECT_FALSE(fs::exists(unreachable));
}

// the report's contact sheets show a batch's own frames: two batches rendering into one folder,
// the report of the first (whose frames the second replaced) has none, the second's has its own
// the figures a report links (![...](figures/....png)) that are not in DIR/figures
std::vector<std::string> MissingFigures(const fs::path& dir) {
  const std::string md = Slurp(dir / "report.md");
  const std::regex link(R"(\]\((figures/[^)]+)\))");
  std::vector<std::string> missing;
  for (auto m = std::sregex_iterator(md.begin(), md.end(), link); m != std::sregex_iterator(); ++m)
    if (!fs::exists(dir / (*m)[1].str())) missing.push_back((*m)[1].str());
  return missing;
}

// the report says what each case ran, from its runs' scenario.yaml, not what the case's name
// promises: case II with its wag taken out is a circle alone, and Fig. 12's sentence compares the
// cases with the wag and without it only where both ran
TEST(Report, ItsTaskColumnAndFig12SayWhatTheCasesRan) {
  const fs::path out = Fresh("report_tasks");
  const std::string cases =
      kSource + "/scenarios/case_1.yaml " + kSource + "/scenarios/case_2.yaml";
  const std::string short_run =
      "--no-push-free --set simulation.duration_s=2 --set circle.duration_s=2";
  ASSERT_EQ(Shell(Batch(cases, 1, out, short_run)).code, 0);
  ASSERT_EQ(Shell(kTestbed + " report " + out.string()).code, 0);
  std::string md = Slurp(out / "report.md");
  EXPECT_NE(md.find("| I | circle |"), std::string::npos) << md;
  EXPECT_NE(md.find("| II | circle, joint-1 wag |"), std::string::npos) << md;
  EXPECT_NE(md.find("## Case II (circle, joint-1 wag)"), std::string::npos) << md;
  EXPECT_NE(md.find("The mean RMS error is "), std::string::npos) << md;
  EXPECT_NE(md.find(" m with the wag in the null space (case II), "), std::string::npos) << md;
  EXPECT_NE(md.find(" m without it (case I)."), std::string::npos) << md;

  // a case whose every run stopped: no figures of it (dashes, not 0), and the report is made
  ASSERT_EQ(Shell(Batch(kSource + "/scenarios/case_1.yaml", 1, out,
                        short_run + " --force --set robot.servo.kp=1e9 --set robot.servo.kd=1"))
                .code,
            3);
  const Outcome stopped = Shell(kTestbed + " report " + out.string());
  ASSERT_EQ(stopped.code, 0) << stopped.output;
  md = Slurp(out / "report.md");
  EXPECT_NE(md.find("| I | circle | — (— – —) |"), std::string::npos) << md;
  EXPECT_EQ(md.find("without it (case I)"), std::string::npos) << md;
  EXPECT_TRUE(fs::exists(out / "figures" / "fig12_circle_error.png"));

  ASSERT_EQ(Shell(Batch(kSource + "/scenarios/case_2.yaml", 1, out,
                        short_run + " --force --set 'tasks=[{type: tip_position}]'"))
                .code,
            0);
  fs::remove_all(out / "case_I");
  ASSERT_EQ(Shell(kTestbed + " report " + out.string()).code, 0);
  md = Slurp(out / "report.md");
  EXPECT_NE(md.find("| II | circle |"), std::string::npos) << md;
  EXPECT_EQ(md.find("joint-1 wag"), std::string::npos) << md;
  EXPECT_EQ(md.find("with the wag in the null space"), std::string::npos) << md;
}

// The paper's figures stand beside a case whose runs are the paper's experiment, under another
// robot interface too (a profile), and not beside runs of another experiment named as the
// paper's case (here case III with another Kd): the report says which and why, in its table, its
// other figures' table and Fig. 12
TEST(Report, ThePapersFiguresStandBesideThePapersExperimentsAlone) {
  const fs::path out = Fresh("report_papers");
  const std::string cases =
      kSource + "/scenarios/case_3.yaml " + kSource + "/scenarios/case_5.yaml";
  const std::string quick =
      "--no-timeseries --profile " + kSource + "/scenarios/profiles/realistic.yaml:latency";
  ASSERT_EQ(Shell(Batch(cases, 1, out, quick)).code, 0);
  ASSERT_EQ(Shell(kTestbed + " report " + out.string()).code, 0);
  std::string md = Slurp(out / "report.md");
  EXPECT_NE(md.find("| 2.81e-5 (2.73e-5 – 2.93e-5) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 4.61e-5 (4.48e-5 – 4.67e-5) |"), std::string::npos) << md;
  EXPECT_NE(md.find("−32.2 … 34.8"), std::string::npos) << md;  // III's torques, the paper's
  EXPECT_NE(md.find("with the paper's published values for cases III and V (squares)"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("another experiment"), std::string::npos) << md;
  // (its runs wrote no time series: the report says why it has no figures of the cases)
  EXPECT_NE(md.find("The first repetition of case(s) III, V wrote no time series"),
            std::string::npos)
      << md;

  ASSERT_EQ(Shell(Batch(kSource + "/scenarios/case_3.yaml", 1, out,
                        quick + " --force --set tasks.1.Kd=200"))
                .code,
            0);
  const Outcome other = Shell(kTestbed + " report " + out.string());
  ASSERT_EQ(other.code, 0) << other.output;
  md = Slurp(out / "report.md");
  EXPECT_EQ(md.find("2.81e-5"), std::string::npos) << md;
  EXPECT_EQ(md.find("−32.2 … 34.8"), std::string::npos) << md;
  EXPECT_NE(md.find("| 4.61e-5 (4.48e-5 – 4.67e-5) |"), std::string::npos) << md;
  EXPECT_NE(md.find("−41.9 … 32.3"), std::string::npos) << md;  // V's, still beside it
  EXPECT_NE(md.find("with the paper's published values for case V (squares)"), std::string::npos)
      << md;
  const std::string why = "case III (tasks.1.Kd is 200 in its runs, 100 in scenarios/case_3.yaml)";
  EXPECT_NE(md.find("Not beside these, whose runs are another experiment: " + why + "."),
            std::string::npos)
      << md;
  EXPECT_NE(other.output.find("report: case III is not the paper's experiment"), std::string::npos)
      << other.output;

  // another robot's model, the rest the paper's scenario: named first
  ASSERT_EQ(Shell(Batch(kSource + "/scenarios/case_3.yaml", 1, out,
                        quick + " --force --set robot.urdf=" + kSource + "/models/iiwa7_pen.urdf"))
                .code,
            0);
  ASSERT_EQ(Shell(kTestbed + " report " + out.string()).code, 0);
  md = Slurp(out / "report.md");
  EXPECT_NE(md.find("case III (robot.urdf is iiwa7_pen.urdf in its runs, iiwa14_pen.urdf in "
                    "scenarios/case_3.yaml)"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("2.81e-5"), std::string::npos) << md;

  // a shorter run of the paper's scenario is not the paper's case either
  ASSERT_EQ(Shell(Batch(kSource + "/scenarios/case_3.yaml", 1, out,
                        quick + " --force --set simulation.duration_s=3"))
                .code,
            0);
  ASSERT_EQ(Shell(kTestbed + " report " + out.string()).code, 0);
  md = Slurp(out / "report.md");
  EXPECT_NE(md.find("case III (simulation.duration_s is 3 in its runs, 17.3 in "
                    "scenarios/case_3.yaml)"),
            std::string::npos)
      << md;

  // every run is compared, not the first alone: one of another Kd among the paper's
  ASSERT_EQ(Shell(Batch(kSource + "/scenarios/case_3.yaml", 2, out, quick + " --force")).code, 0);
  ASSERT_EQ(Shell(kTestbed + " run " + kSource + "/scenarios/case_3.yaml --rep 1 --no-timeseries " +
                  "--profile " + kSource + "/scenarios/profiles/realistic.yaml:latency " +
                  "--set tasks.1.Kd=200 --force --out " + out.string())
                .code,
            0);
  ASSERT_EQ(Shell(kTestbed + " report " + out.string()).code, 0);
  md = Slurp(out / "report.md");
  EXPECT_NE(md.find("case III (tasks.1.Kd is 200 in 1 of its 2 runs, 100 in "
                    "scenarios/case_3.yaml)"),
            std::string::npos)
      << md;
  // a case none of whose runs recorded its scenario (each failed before it ran) is taken as
  // named: the paper's figure stays beside it
  fs::remove(out / "case_V" / "rep_00" / "scenario.yaml");
  ASSERT_EQ(Shell(kTestbed + " report " + out.string()).code, 0);
  md = Slurp(out / "report.md");
  EXPECT_NE(md.find("| 4.61e-5 (4.48e-5 – 4.67e-5) |"), std::string::npos) << md;
  EXPECT_NE(md.find("with the paper's published values for case V (squares)"), std::string::npos)
      << md;
  EXPECT_EQ(md.find("; case V ("), std::string::npos) << md;
}

// A report of a batch without push-free twins (--no-push-free), of another shape (the
// lemniscate: no whiteboards of the paper's cases) or without frames of its own links only what
// it drew; a sweep's folder is refused, naming its points, and nothing is written into it (by the
// gate too).
TEST(Report, LinksOnlyWhatItDrewAndRefusesASweep) {
  const fs::path twinless = Fresh("report_twinless");
  ASSERT_EQ(Shell(Batch(kSource + "/scenarios/case_3.yaml", 1, twinless, "--no-push-free")).code,
            0);
  const Outcome report = Shell(kTestbed + " report " + twinless.string());
  ASSERT_EQ(report.code, 0) << report.output;
  const std::string md = Slurp(twinless / "report.md");
  EXPECT_NE(md.find("| 1 | "), std::string::npos) << md;  // case III's pushes, dashes for the
  EXPECT_EQ(md.find("— rad"), std::string::npos) << md;   // displacements (no unit on a dash)
  EXPECT_EQ(MissingFigures(twinless), std::vector<std::string>{});
  EXPECT_EQ(md.find("## Frames"), std::string::npos) << "no frames of this batch were rendered";
  EXPECT_EQ(report.output.find(".figures.partial"), std::string::npos) << report.output;
  // the hands' table without their time series: no plot of the hand's force to link
  ASSERT_EQ(Shell(Batch(kSource + "/scenarios/human/press_voigt.yaml", 1, twinless / "human",
                        "--no-timeseries"))
                .code,
            0);
  const Outcome with_hands = Shell(kTestbed + " report " + twinless.string());
  ASSERT_EQ(with_hands.code, 0) << with_hands.output;
  EXPECT_NE(Slurp(twinless / "report.md").find("## A hand on the arm"), std::string::npos);
  EXPECT_EQ(MissingFigures(twinless), std::vector<std::string>{});

  // cases of different repetitions: the report says the range, not the first case's
  ASSERT_EQ(Shell(Batch(kSource + "/scenarios/case_1.yaml", 2, twinless,
                        "--force --no-push-free --set simulation.duration_s=1"))
                .code,
            0);
  ASSERT_EQ(Shell(kTestbed + " report " + twinless.string()).code, 0);
  EXPECT_NE(Slurp(twinless / "report.md").find("Each case ran 1 to 2 repetitions"),
            std::string::npos)
      << Slurp(twinless / "report.md");

  const fs::path shape = Fresh("report_shape");
  ASSERT_EQ(Shell(Batch(kSource + "/scenarios/shapes/lemniscate.yaml", 1, shape)).code, 0);
  const Outcome shape_report = Shell(kTestbed + " report " + shape.string());
  ASSERT_EQ(shape_report.code, 0);
  EXPECT_EQ(MissingFigures(shape), std::vector<std::string>{});
  EXPECT_NE(Slurp(shape / "report.md").find("figures/fig12_circle_error.png"), std::string::npos);
  // a case not of the paper's six: in the table, and the report says where its figures are
  EXPECT_NE(Slurp(shape / "report.md").find("Cases other than the paper's six (lemniscate)"),
            std::string::npos);
  EXPECT_NE(shape_report.output.find("report: case(s) lemniscate are not the paper's"),
            std::string::npos)
      << shape_report.output;

  const fs::path sweep = Fresh("report_sweep");
  ASSERT_EQ(Shell(Batch(kSource + "/scenarios/case_1.yaml", 1, sweep,
                        "--sweep tasks.0.gain_per_s=40,50 --set simulation.duration_s=1"))
                .code,
            0);
  std::vector<std::string> before;
  for (const auto& e : fs::directory_iterator(sweep)) before.push_back(e.path().filename());
  const std::string sweep_summary = Slurp(sweep / "summary.csv");
  const Outcome refused = Shell(kTestbed + " report " + sweep.string());
  EXPECT_EQ(refused.code, 2) << refused.output;
  EXPECT_NE(refused.output.find("a sweep's results"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find((sweep / "point_000").string()), std::string::npos)
      << refused.output;
  std::vector<std::string> after;
  for (const auto& e : fs::directory_iterator(sweep)) after.push_back(e.path().filename());
  EXPECT_EQ(after, before);
  EXPECT_EQ(Slurp(sweep / "summary.csv"), sweep_summary);
  // and the gate, which judges one batch's runs, says what to check instead
  const Outcome gate = Shell(kTestbed + " check " + sweep.string() + " --baseline " + kBaseline);
  EXPECT_EQ(gate.code, 2) << gate.output;
  EXPECT_NE(gate.output.find("a sweep's results (sweep.yaml): the gate judges one batch's; check "
                             "each point (" +
                             (sweep / "point_000").string()),
            std::string::npos)
      << gate.output;
  fs::remove_all(twinless);
  fs::remove_all(shape);
  fs::remove_all(sweep);
}

TEST(Report, AContactSheetShowsTheBatchsOwnFramesOnly) {
  const fs::path a = Fresh("sheet_a"), b = Fresh("sheet_b"), renders = Fresh("sheet_renders");
  const std::string render =
      "--set simulation.duration_s=3 --render --fps 10 --size 160x120 "
      "--render-dir " +
      renders.string();
  ASSERT_EQ(Shell(Batch(kSource + "/scenarios/case_3.yaml", 1, a, render)).code, 0);
  ASSERT_EQ(
      Shell(Batch(kSource + "/scenarios/case_3.yaml", 1, b, render + " --set simulation.seed=9"))
          .code,
      0);
  const Outcome first =
      Shell(kTestbed + " report " + a.string() + " --render-dir " + renders.string());
  ASSERT_EQ(first.code, 0) << first.output;
  EXPECT_FALSE(fs::exists(a / "figures" / "case_III_pushes.png"));
  EXPECT_NE(
      first.output.find("are not of " + (a / "case_III" / "rep_00").string() + ": another run's ("),
      std::string::npos)
      << first.output;
  ASSERT_EQ(Shell(kTestbed + " report " + b.string() + " --render-dir " + renders.string()).code,
            0);
  EXPECT_TRUE(fs::exists(b / "figures" / "case_III_pushes.png"));
  // results and frames moved together (run.json's path from the frames still finds the run)
  const fs::path moved = Fresh("sheet_moved");
  fs::create_directories(moved);
  fs::rename(b, moved / b.filename());
  fs::rename(renders, moved / renders.filename());
  fs::remove_all(moved / b.filename() / "figures");
  const Outcome again = Shell(kTestbed + " report " + (moved / b.filename()).string() +
                              " --render-dir " + (moved / renders.filename()).string());
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_TRUE(fs::exists(moved / b.filename() / "figures" / "case_III_pushes.png")) << again.output;
  EXPECT_NE(Slurp(moved / b.filename() / "report.md").find("## Frames"), std::string::npos);
  // the run made again in its folder, of another scenario (longer, the same seed) and without
  // frames: the frames left there are of the run before it, and the report does not take them
  ASSERT_EQ(Shell(Batch(kSource + "/scenarios/case_3.yaml", 1, moved / b.filename(),
                        "--force --set simulation.duration_s=3.5 --set simulation.seed=9"))
                .code,
            0);
  const Outcome stale = Shell(kTestbed + " report " + (moved / b.filename()).string() +
                              " --render-dir " + (moved / renders.filename()).string());
  ASSERT_EQ(stale.code, 0) << stale.output;
  EXPECT_FALSE(fs::exists(moved / b.filename() / "figures" / "case_III_pushes.png"));
  EXPECT_NE(stale.output.find(": of another scenario (an earlier run in its place); not used"),
            std::string::npos)
      << stale.output;
  EXPECT_EQ(Slurp(moved / b.filename() / "report.md").find("## Frames"), std::string::npos);
  // a frames' folder that is not there is said so
  const Outcome nowhere = Shell(kTestbed + " report " + (moved / b.filename()).string() +
                                " --render-dir " + (moved / "no_frames").string());
  EXPECT_EQ(nowhere.code, 0) << nowhere.output;
  EXPECT_NE(nowhere.output.find("no_frames: no such folder: the report has no frames"),
            std::string::npos)
      << nowhere.output;
  fs::remove_all(moved);
}

TEST(Reproduction, OneJobOrTwoGiveTheSameResults) {
  const fs::path one = Fresh("jobs_one"), two = Fresh("jobs_two");
  const std::string scenario = kSource + "/scenarios/case_4.yaml";
  ASSERT_EQ(
      Shell(kTestbed + " batch " + scenario + " --reps 3 --jobs 1 --out " + one.string()).code, 0);
  ASSERT_EQ(
      Shell(kTestbed + " batch " + scenario + " --reps 3 --jobs 2 --out " + two.string()).code, 0);
  for (const char* run : {"case_IV/rep_00", "case_IV/rep_01", "case_IV/rep_02"}) {
    EXPECT_EQ(Slurp(one / run / "timeseries.csv"), Slurp(two / run / "timeseries.csv")) << run;
  }
}

TEST(Reproduction, ARunsRecordedScenarioRerunsItExactly) {
  const fs::path first = Fresh("rerun_a"), second = Fresh("rerun_b");
  ASSERT_EQ(Shell(kTestbed + " run " + kSource + "/scenarios/case_4.yaml --rep 3 --out " +
                  first.string() + " --set tasks.1.Cd=45 --quiet")
                .code,
            0);
  const fs::path recorded = first / "case_IV" / "rep_03" / "scenario.yaml";
  // the recorded scenario holds the seed of repetition 3 and the swept value: rerun it as rep 0
  const YAML::Node s = YAML::LoadFile(recorded.string());
  EXPECT_EQ(s["simulation"]["seed"].as<int>(), 1);
  ASSERT_EQ(Shell(kTestbed + " run " + recorded.string() + " --rep 3 --out " + second.string() +
                  " --quiet")
                .code,
            0);
  EXPECT_EQ(Slurp(first / "case_IV/rep_03/timeseries.csv"),
            Slurp(second / "case_IV/rep_03/timeseries.csv"));
  const nlohmann::json summary =
      testing_support::ReadJson((first / "case_IV/rep_03/summary.json").string());
  EXPECT_EQ(summary["seed"].get<int>(), 4);
  EXPECT_FALSE(summary["testbed_version"].get<std::string>().empty());
}

}  // namespace gate_test
