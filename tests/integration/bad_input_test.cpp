// The bad-input corpus (tests/bad_input/): every input gets one clear message naming the file,
// exit code 2, and nothing written.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <tuple>

#include "support/process.h"
#include "support/source_paths.h"

namespace bad_input_test {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(testing_support::kSourceDir) / "tests" / "bad_input";

using testing_support::Outcome;
using testing_support::Shell;

std::string Expectation(const fs::path& scenario) {
  std::ifstream in(scenario);
  std::string line;
  std::getline(in, line);
  const std::string tag = "# expect: ";
  return line.rfind(tag, 0) == 0 ? line.substr(tag.size()) : "";
}

// a short batch of the repository's scenarios (names under scenarios/), without time series or
// push-free twins, into `out`
Outcome QuickBatch(const std::string& scenarios, const std::string& extra, const fs::path& out) {
  std::string files;
  std::stringstream names(scenarios);
  for (std::string name; names >> name;)
    files += " " + std::string(testing_support::kSourceDir) + "/scenarios/" + name;
  return Shell(std::string(testing_support::kTestbedBinary) + " batch" + files +
               " --no-timeseries --no-push-free " + extra + " --out " + out.string());
}

TEST(BadInput, EveryScenarioOfTheCorpusGetsItsMessageAndExitCodeTwo) {
  int cases = 0;
  for (const auto& e : fs::directory_iterator(kCorpus / "scenarios")) {
    const fs::path file = e.path();
    const std::string expected = Expectation(file);
    ASSERT_FALSE(expected.empty()) << file << " has no '# expect:' line";
    const fs::path out = testing_support::TempPath("bad_" + file.stem().string());
    fs::remove_all(out);
    const Outcome o = Shell(std::string(testing_support::kTestbedBinary) + " run " + file.string() +
                            " --out " + out.string());
    EXPECT_EQ(o.code, 2) << file << "\n" << o.output;
    EXPECT_NE(o.output.find(expected), std::string::npos)
        << file << "\n  got: " << o.output << "  expected: " << expected;
    // the message names the file at fault: the scenario, or the model it points to
    const std::string stem = file.stem().string();
    const std::string named =
        stem.rfind("urdf_", 0) == 0 ? stem.substr(5) + ".urdf" : file.filename().string();
    EXPECT_NE(o.output.find(named), std::string::npos) << file << "\n" << o.output;
    EXPECT_EQ(std::count(o.output.begin(), o.output.end(), '\n'), 1) << "one message: " << o.output;
    EXPECT_FALSE(fs::exists(out)) << file << ": something was written";
    ++cases;
  }
  EXPECT_GE(cases, 40);
}

TEST(BadInput, EveryCommandLineOfTheCorpusGetsItsMessageAndExitCodeTwo) {
  std::ifstream in(kCorpus / "command_line.txt");
  const std::string scenario = std::string(testing_support::kSourceDir) + "/scenarios/case_1.yaml";
  int cases = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const size_t bar = line.find(" | ");
    ASSERT_NE(bar, std::string::npos) << line;
    const std::string args = line.substr(0, bar), expected = line.substr(bar + 3);
    const fs::path out = testing_support::TempPath("bad_cli");
    fs::remove_all(out);
    const bool own_out = args.find("--out") != std::string::npos;
    // (frames, where a line asks for them, go beside the output)
    std::istringstream words(args);
    const bool frames =
        std::find(std::istream_iterator<std::string>(words), std::istream_iterator<std::string>(),
                  "--render") != std::istream_iterator<std::string>();
    const Outcome o = Shell(std::string(testing_support::kTestbedBinary) + " run " + scenario +
                            " " + args + (own_out ? "" : " --out " + out.string()) +
                            (frames ? " --render-dir " + (out / "renders").string() : ""));
    EXPECT_EQ(o.code, 2) << args << "\n" << o.output;
    EXPECT_NE(o.output.find(expected), std::string::npos) << args << "\n  got: " << o.output;
    EXPECT_FALSE(fs::exists(out / "case_I")) << args;
    ++cases;
  }
  EXPECT_GE(cases, 7);
}

// a batch of several scenarios names every bad one at once (copies of a scenario often share a
// mistake), nothing written
TEST(BadInput, ABatchNamesEveryBadScenarioAtOnce) {
  const fs::path out = testing_support::TempPath("bad_batch_files");
  fs::remove_all(out);
  const fs::path good = fs::path(testing_support::kSourceDir) / "scenarios" / "case_1.yaml";
  const std::vector<std::string> bad = {"tasks_misspelt.yaml", "path_misspelt.yaml",
                                        "tool_link_misspelt.yaml"};
  std::string files = good.string();
  for (const std::string& b : bad) files += " " + (kCorpus / "scenarios" / b).string();
  const Outcome o = Shell(std::string(testing_support::kTestbedBinary) + " batch " + files +
                          " --reps 1 --out " + out.string());
  EXPECT_EQ(o.code, 2) << o.output;
  for (const std::string& b : bad) {
    EXPECT_NE(o.output.find("error: " + (kCorpus / "scenarios" / b).string() + ":"),
              std::string::npos)
        << b << "\n"
        << o.output;
  }
  EXPECT_FALSE(fs::exists(out)) << "nothing is written";
  // two copies with one mistake, the one's name the end of the other's: each named
  const fs::path copies = testing_support::TempPath("bad_batch_copies");
  fs::create_directories(copies);
  for (const char* name : {"copy.yaml", "mycopy.yaml"})
    fs::copy_file(kCorpus / "scenarios" / "tasks_misspelt.yaml", copies / name);
  const Outcome both = Shell("cd " + copies.string() + " && " + testing_support::kTestbedBinary +
                             " batch mycopy.yaml copy.yaml --reps 1 --out " + out.string());
  EXPECT_EQ(both.code, 2) << both.output;
  EXPECT_NE(both.output.find("error: mycopy.yaml:"), std::string::npos) << both.output;
  EXPECT_NE(both.output.find("error: copy.yaml:"), std::string::npos) << both.output;
  fs::remove_all(copies);
}

// --set, --sweep and --profile take one value each, given before the scenario too: the scenario
// after one stays the scenario (a list option took it as a second value, and the command said that
// no scenario was given)
TEST(BadInput, TheScenarioAfterAListOptionIsTheScenario) {
  const std::string scenario = std::string(testing_support::kSourceDir) + "/scenarios/case_1.yaml";
  const std::string profile =
      std::string(testing_support::kSourceDir) + "/scenarios/profiles/realistic.yaml:latency";
  const fs::path out = testing_support::TempPath("option_order");
  for (const std::string& command :
       {std::string(" run --set simulation.duration_s=0.1 ") + scenario,
        " run --profile " + profile + " " + scenario + " --set simulation.duration_s=0.1",
        " batch --set simulation.duration_s=0.1 " + scenario + " --reps 1",
        " batch --sweep tasks.0.gain_per_s=20,50 " + scenario +
            " --reps 1 --set simulation.duration_s=0.1"}) {
    fs::remove_all(out);
    const Outcome o =
        Shell(std::string(testing_support::kTestbedBinary) + command + " --out " + out.string());
    EXPECT_EQ(o.code, 0) << command << "\n" << o.output;
    EXPECT_TRUE(fs::exists(out)) << command;
  }
  fs::remove_all(out);
}

// a batch checks its frames' options before any run starts, as a run does: a camera the scene
// lacks and a render folder it cannot make stop it with exit 2, nothing written (they were each
// run's failure, recorded in its summary, and the batch's exit 3)
TEST(BadInput, ABatchChecksItsFramesOptionsBeforeItsRuns) {
  const fs::path out = testing_support::TempPath("bad_batch_frames");
  const std::string batch = std::string(testing_support::kTestbedBinary) + " batch " +
                            testing_support::kSourceDir + "/scenarios/case_1.yaml --reps 2 --out " +
                            out.string() + " --render ";
  for (const auto& [extra, expected] :
       {std::pair<std::string, std::string>{
            "--cameras side,fron --render-dir " + (out.string() + "_renders"),
            "the scene has no camera 'fron'"},
        {"--render-dir /proc/testbed_cannot_write",
         "/proc/testbed_cannot_write: cannot create the output directory"}}) {
    // (and when the jobs are only emitted: they would fail each alike)
    for (const std::string& emit :
         {std::string(""), " --emit-jobs " + testing_support::TempPath("frames_jobs").string()}) {
      fs::remove_all(out);
      const Outcome o = Shell(batch + extra + emit);
      EXPECT_EQ(o.code, 2) << extra << emit << "\n" << o.output;
      EXPECT_NE(o.output.find(expected), std::string::npos) << extra << "\n" << o.output;
      EXPECT_FALSE(fs::exists(out)) << extra << emit;
    }
  }
}

// an empty folder or baseline (an unset shell variable) is refused as such, not looked for
TEST(BadInput, AnEmptyResultsFolderOrBaselineIsNamedAsEmpty) {
  const std::string testbed = testing_support::kTestbedBinary;
  for (const auto& [args, expected] :
       {std::pair<std::string, std::string>{"summary ''",
                                            "dir: expected a path, got an empty value"},
        {"report ''", "dir: expected a path, got an empty value"},
        {"check '' --baseline b.yaml", "dir: expected a path, got an empty value"},
        {"check /tmp --baseline ''", "--baseline: expected a path, got an empty value"}}) {
    const Outcome o = Shell(testbed + " " + args);
    EXPECT_EQ(o.code, 2) << args << "\n" << o.output;
    EXPECT_NE(o.output.find(expected), std::string::npos) << args << "\n" << o.output;
  }
}

// a batch (or its emitted jobs) into a folder it cannot create says so, as a run does
TEST(BadInput, ABatchIntoAFolderItCannotCreateSaysSo) {
  const std::string batch = std::string(testing_support::kTestbedBinary) + " batch " +
                            testing_support::kSourceDir + "/scenarios/case_1.yaml --reps 1 --out " +
                            "/proc/testbed_cannot_write";
  for (const std::string& extra :
       {std::string(""), " --emit-jobs " + testing_support::TempPath("bad_jobs").string()}) {
    const Outcome o = Shell(batch + extra);
    EXPECT_EQ(o.code, 2) << o.output;
    EXPECT_NE(o.output.find("/proc/testbed_cannot_write: cannot create the output directory"),
              std::string::npos)
        << o.output;
  }
}

// --emit-jobs writes a new file or replaces an earlier job list, never another file (a scenario
// that the shell's glob put after the option), a folder, or a path that is empty
TEST(BadInput, EmitJobsNeverReplacesAFileThatIsNotAJobList) {
  const fs::path dir = testing_support::TempPath("bad_emit");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path scenario = fs::path(testing_support::kSourceDir) / "scenarios" / "case_1.yaml";
  const fs::path victim = dir / "case_3.yaml";
  fs::copy_file(fs::path(testing_support::kSourceDir) / "scenarios" / "case_3.yaml", victim);
  const std::string before = testing_support::Slurp(victim.string());
  const fs::path out = dir / "results";
  const std::string batch = std::string(testing_support::kTestbedBinary) + " batch " +
                            scenario.string() + " --reps 1 --out " + out.string() +
                            " --sweep tasks.0.gain_per_s=40,50 --emit-jobs ";
  for (const auto& [target, expected] :
       {std::pair<std::string, std::string>{victim.string(),
                                            "the file exists and is not a job list"},
        {dir.string(), "is a folder; expected a file"},
        {"''", "--emit-jobs: expected a path, got an empty value"},
        {(dir / "none" / "jobs.txt").string(), "cannot write into"}}) {
    const Outcome o = Shell(batch + target);
    EXPECT_EQ(o.code, 2) << target << "\n" << o.output;
    EXPECT_NE(o.output.find(expected), std::string::npos) << target << "\n" << o.output;
    EXPECT_FALSE(fs::exists(out)) << target << ": nothing written, not even the sweep's record";
  }
  EXPECT_EQ(testing_support::Slurp(victim.string()), before) << "the scenario is left as it was";
  // an earlier list is replaced
  const fs::path jobs = dir / "jobs.txt";
  ASSERT_EQ(Shell(batch + jobs.string()).code, 0);
  const Outcome again = Shell(batch + jobs.string() + " --resume");
  EXPECT_EQ(again.code, 0) << again.output;
  fs::remove_all(dir);
}

// a sweep's record (sweep.yaml) broken by hand: its file named, no crash
TEST(BadInput, ABrokenSweepRecordIsNamedNotACrash) {
  const fs::path out = testing_support::TempPath("bad_sweep_record");
  fs::remove_all(out);
  const Outcome made =
      QuickBatch("case_1.yaml",
                 "--reps 1 --set simulation.duration_s=0.1 --sweep tasks.0.gain_per_s=40,50", out);
  ASSERT_EQ(made.code, 0) << made.output;
  for (const std::string& text :
       {std::string(""), std::string("- {point: point_000, parameters: {a: 1}\n"),
        std::string("- 5\n"), std::string("[]\n"), std::string("- {point: point_000}\n")}) {
    {
      std::ofstream record(out / "sweep.yaml");
      record << text;
    }
    const Outcome o =
        Shell(std::string(testing_support::kTestbedBinary) + " summary " + out.string());
    EXPECT_EQ(o.code, 2) << "'" << text << "'\n" << o.output;
    EXPECT_NE(o.output.find((out / "sweep.yaml").string() + ":"), std::string::npos)
        << "'" << text << "'\n"
        << o.output;
    EXPECT_NE(o.output.find("expected the sweep's list of points"), std::string::npos) << o.output;
  }
  fs::remove_all(out);
}

// a baseline that watches no figure would pass whatever the runs did: refused
TEST(BadInput, ABaselineThatWatchesNothingIsRefused) {
  const fs::path dir = testing_support::TempPath("bad_baseline");
  fs::remove_all(dir);
  const Outcome made = QuickBatch("case_1.yaml", "--reps 1", dir / "results");
  ASSERT_EQ(made.code, 0) << made.output;
  for (const auto& [text, expected] :
       {std::pair<std::string, std::string>{"cases: {}\n", "'cases' watches no case"},
        {"cases: {I: {}}\n", "case 'I': expected a mapping of the figures it watches"},
        {"cases: {I: 5}\n", "got '5'"},
        {"- 1\n", "expected a 'cases' mapping"}}) {
    const fs::path baseline = dir / "baseline.yaml";
    {
      std::ofstream out(baseline);
      out << text;
    }
    const Outcome o = Shell(std::string(testing_support::kTestbedBinary) + " check " +
                            (dir / "results").string() + " --baseline " + baseline.string());
    EXPECT_EQ(o.code, 2) << text << o.output;
    EXPECT_NE(o.output.find(baseline.string()), std::string::npos) << text << o.output;
    EXPECT_NE(o.output.find(expected), std::string::npos) << text << o.output;
  }
  fs::remove_all(dir);
}

// a run copied or moved into another's folder would be counted as that one: the tables and the
// gate refuse it, naming it
TEST(BadInput, ARunInAnotherRunsFolderIsRefusedNotCounted) {
  const fs::path dir = testing_support::TempPath("bad_misplaced");
  fs::remove_all(dir);
  ASSERT_EQ(QuickBatch("case_1.yaml case_2.yaml", "--reps 2 --set simulation.duration_s=0.1",
                       dir / "results")
                .code,
            0);
  const fs::path baseline =
      fs::path(testing_support::kSourceDir) / "tests" / "regression" / "baseline.yaml";
  for (const auto& [from, to, expected] :
       {std::tuple<std::string, std::string, std::string>{
            "case_I/rep_00", "case_I/rep_01",
            "the run of case 'I', repetition 0, in the folder "
            "of case 'I', repetition 1"},
        {"case_II/rep_01", "case_I/rep_01",
         "the run of case 'II', repetition 1, in the folder of case 'I', repetition 1"}}) {
    const fs::path results = dir / "copy";
    fs::remove_all(results);
    fs::copy(dir / "results", results, fs::copy_options::recursive);
    fs::remove_all(results / to);
    fs::copy(results / from, results / to, fs::copy_options::recursive);
    for (const std::string& command :
         {std::string(" summary ") + results.string(),
          " check " + results.string() + " --baseline " + baseline.string()}) {
      const Outcome o = Shell(std::string(testing_support::kTestbedBinary) + command);
      EXPECT_EQ(o.code, 2) << command << "\n" << o.output;
      EXPECT_NE(o.output.find((results / to / "summary.json").string() + ": " + expected),
                std::string::npos)
          << command << "\n"
          << o.output;
    }
  }
  fs::remove_all(dir);
}

// a batch's counts are whole numbers in their range, named as such ("--reps ten" is no number),
// and its runs are bounded: a grid too large is refused before any job is resolved
TEST(BadInput, ABatchsCountsAreWholeNumbersAndItsRunsBounded) {
  const fs::path out = testing_support::TempPath("bad_counts");
  fs::remove_all(out);
  for (const auto& [option, expected] :
       {std::pair<std::string, std::string>{"--reps ten",
                                            "--reps: expected a whole number from "
                                            "1 to 10000, got 'ten'"},
        {"--reps 2.5", "got '2.5'"},
        {"--reps 0", "got '0'"},
        {"--jobs 3x",
         "--jobs: expected a whole number from 1 to "
         "256, got '3x'"}}) {
    const Outcome o = QuickBatch("case_1.yaml", option, out);
    EXPECT_EQ(o.code, 2) << option << "\n" << o.output;
    EXPECT_NE(o.output.find(expected), std::string::npos) << option << "\n" << o.output;
    EXPECT_FALSE(fs::exists(out)) << option;
  }
  // a count written with a leading zero is the decimal one (CLI11 would read 010 as eight)
  {
    const fs::path list = testing_support::TempPath("bad_counts_ten.jobs");
    fs::remove(list);
    const Outcome ten = QuickBatch("case_1.yaml", "--reps 010 --emit-jobs " + list.string(), out);
    EXPECT_EQ(ten.code, 0) << ten.output;
    EXPECT_NE(ten.output.find("10 jobs written"), std::string::npos) << ten.output;
    fs::remove(list);
    fs::remove_all(out);
  }
  // (its jobs only emitted: were the bound broken, the test would end at once all the same)
  const fs::path jobs = testing_support::TempPath("bad_counts.jobs");
  fs::remove(jobs);
  const Outcome o =
      QuickBatch("case_1.yaml",
                 "--reps 10000 --sweep tasks.0.gain_per_s=1,2,3,4,5,6,7,8,9,10,11 --emit-jobs " +
                     jobs.string(),
                 out);
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find("a batch of 110000 runs (1 scenario(s) x 10000 repetition(s) x a sweep "
                          "of 11 values), more than the 100000 a batch takes"),
            std::string::npos)
      << o.output;
  EXPECT_FALSE(fs::exists(jobs));
  EXPECT_FALSE(fs::exists(out));
}

// a misspelt command is named with the commands, not "a subcommand is required"
TEST(BadInput, AMisspeltCommandIsNamedWithTheCommands) {
  const Outcome o = Shell(std::string(testing_support::kTestbedBinary) + " reprot /tmp");
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find("error: 'reprot' is not a command (did you mean 'report'?); the "
                          "commands: run, batch, summary, report, check"),
            std::string::npos)
      << o.output;
}

// the repetitions summary.csv counts for case I (its `reps` column)
std::string RepsOfCaseI(const fs::path& results) {
  std::ifstream in(results / "summary.csv");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("I,", 0) == 0) return line.substr(2, line.find(',', 2) - 2);
  }
  return "(no row)";
}

// a run's folder without its summary.json is refused by the tables as by the gate, not skipped
// (the statistics would silently be of fewer repetitions); a folder that is not named as a run
// (a copy beside it, rep_00_old) is no run, not a second repetition 0
TEST(BadInput, ARunFolderWithoutItsSummaryIsRefusedAndACopyBesideItIsNoRun) {
  const fs::path dir = testing_support::TempPath("bad_run_folders");
  fs::remove_all(dir);
  const fs::path results = dir / "results";
  ASSERT_EQ(QuickBatch("case_1.yaml", "--reps 2 --set simulation.duration_s=0.1", results).code, 0);
  const std::string summary = std::string(testing_support::kTestbedBinary) + " summary ";
  const std::string check =
      std::string(testing_support::kTestbedBinary) + " check " + results.string() + " --baseline " +
      (fs::path(testing_support::kSourceDir) / "tests" / "regression" / "baseline.yaml").string();
  ASSERT_EQ(RepsOfCaseI(results), "2");

  for (const std::string& copy : {"rep_00_old", "rep_1", "rep_01.bak"}) {
    fs::copy(results / "case_I" / "rep_00", results / "case_I" / copy, fs::copy_options::recursive);
    const Outcome o = Shell(summary + results.string());
    EXPECT_EQ(o.code, 0) << copy << "\n" << o.output;
    EXPECT_EQ(RepsOfCaseI(results), "2") << copy;
    fs::remove_all(results / "case_I" / copy);
  }

  fs::create_directories(results / "case_I" / "rep_02");
  for (const std::string& command : {summary + results.string(), check}) {
    const Outcome o = Shell(command);
    EXPECT_EQ(o.code, 2) << command << "\n" << o.output;
    EXPECT_NE(o.output.find((results / "case_I" / "rep_02").string() + ": no summary.json"),
              std::string::npos)
        << command << "\n"
        << o.output;
  }
  EXPECT_EQ(RepsOfCaseI(results), "2");  // (the tables as they were)
  fs::remove_all(results / "case_I" / "rep_02");

  // a summary with a value of the wrong type: the value named by its place in the file
  const fs::path file = results / "case_I" / "rep_01" / "summary.json";
  std::string text = testing_support::Slurp(file);
  const std::string length = "\"duration_s\": 0.1";
  ASSERT_NE(text.find(length), std::string::npos) << text;
  text.replace(text.find(length), length.size(), "\"duration_s\": \"long\"");
  std::ofstream(file) << text;
  const Outcome o = Shell(summary + results.string());
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_NE(o.output.find(file.string() +
                          ": not a run's summary.json: /duration_s: type must be number, but is "
                          "string"),
            std::string::npos)
      << o.output;
  EXPECT_EQ(o.output.find("json.exception"), std::string::npos) << o.output;
  fs::remove_all(dir);
}

}  // namespace bad_input_test
