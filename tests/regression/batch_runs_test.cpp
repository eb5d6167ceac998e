// A batch's runs: each is the run its command line makes (the batch forks them, an engine of
// emitted jobs starts them anew), and --reuse takes another batch's runs where they are the same.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "sim/experiment/run_summary.h"
#include "support/process.h"
#include "support/source_paths.h"

namespace batch_runs_test {

namespace fs = std::filesystem;

using testing_support::Outcome;
using testing_support::Shell;
using testing_support::Slurp;

const std::string kSource = testing_support::kSourceDir;
const std::string kTestbed = testing_support::kTestbedBinary;
// two cases, short: case I without pushes, case III with them
const std::string kTwo = kSource + "/scenarios/case_1.yaml " + kSource + "/scenarios/case_3.yaml";
const std::string kShort = " --set simulation.duration_s=4 --jobs 2 ";

fs::path Fresh(const std::string& name) {
  const fs::path dir = testing_support::TempPath(name);
  fs::remove_all(dir);
  return dir;
}

Outcome Batch(const std::string& scenarios, int reps, const fs::path& out,
              const std::string& extra = "") {
  return Shell(kTestbed + " batch " + scenarios + " --reps " + std::to_string(reps) + kShort +
               "--out " + out.string() + " " + extra);
}

// the run's summary without its timing
nlohmann::json Figures(const fs::path& run) {
  nlohmann::json j = testing_support::ReadJson((run / "summary.json").string());
  for (const std::string& timing : sim::kTimingKeys) j.erase(timing);
  return j;
}

// every file of a run the batch made is the one its emitted command line makes, a profile and a
// --set among its options (a run's scenario as its command line reads it: the file by its
// absolute path, the values without their origins)
TEST(Batch, ItsRunsAreTheRunsOfTheirCommandLines) {
  const fs::path builtin = Fresh("runs_builtin"), emitted = Fresh("runs_emitted");
  const fs::path jobs = testing_support::TempPath("runs.jobs");
  const std::string options =
      "--profile " + kSource +
      "/scenarios/profiles/realistic.yaml:latency --set tasks.0.gain_per_s=45";
  // (the scenarios given as a user in the checkout gives them, by their relative paths)
  const std::string relative = "cd " + kSource + " && ";
  const std::string two = "scenarios/case_1.yaml scenarios/case_3.yaml";
  ASSERT_EQ(Shell(relative + kTestbed + " batch " + two + " --reps 2" + kShort + "--out " +
                  builtin.string() + " " + options)
                .code,
            0);
  ASSERT_EQ(Batch(kTwo, 2, emitted, options + " --emit-jobs " + jobs.string()).code, 0);
  const Outcome ran = Shell("bash " + jobs.string());
  ASSERT_EQ(ran.code, 0) << ran.output;
  for (const char* run : {"case_I/rep_00", "case_I/rep_01", "case_III/rep_00", "case_III/rep_01"}) {
    for (const char* file : {"timeseries.csv", "whiteboard.png", "scenario.yaml"}) {
      EXPECT_TRUE(Slurp(builtin / run / file) == Slurp(emitted / run / file)) << run << " " << file;
    }
    EXPECT_EQ(Figures(builtin / run), Figures(emitted / run)) << run;
  }
  EXPECT_NE(Slurp(builtin / "case_III/rep_00/scenario.yaml").find("gain_per_s: 45"),
            std::string::npos);
  fs::remove(jobs);
}

// and the first repetition's frames are its command line's run's (it prepares its own scene, one
// that draws)
TEST(Batch, ItsFramesAreTheFramesOfTheirCommandLinesRun) {
  const fs::path builtin = Fresh("frames_builtin"), emitted = Fresh("frames_emitted");
  const fs::path jobs = testing_support::TempPath("frames.jobs");
  auto batch = [&](const fs::path& dir, const std::string& extra) {
    return Shell(kTestbed + " batch " + kSource +
                 "/scenarios/case_1.yaml --reps 2 --jobs 2 --set simulation.duration_s=1 --out " +
                 (dir / "results").string() + " --render --size 64x48 --render-dir " +
                 (dir / "renders").string() + extra);
  };
  ASSERT_EQ(batch(builtin, "").code, 0);
  ASSERT_EQ(batch(emitted, " --emit-jobs " + jobs.string()).code, 0);
  const Outcome ran = Shell("bash " + jobs.string());
  ASSERT_EQ(ran.code, 0) << ran.output;
  size_t frames = 0;
  for (const auto& e : fs::recursive_directory_iterator(builtin / "renders")) {
    if (e.path().extension() != ".png") continue;
    ++frames;
    const fs::path other = emitted / "renders" / e.path().lexically_relative(builtin / "renders");
    EXPECT_TRUE(Slurp(e.path()) == Slurp(other)) << other;
  }
  EXPECT_EQ(frames, 30u);  // (1 s at 30 frames a second)
  EXPECT_EQ(Figures(builtin / "results/case_I/rep_00"), Figures(emitted / "results/case_I/rep_00"));
  fs::remove(jobs);
}

// a run that stops with an error before it writes its summary (here: its frames' folder is a
// file) leaves a record whose status is what it said, as a run started anew would
TEST(Batch, ARunsErrorIsItsRecordsStatus) {
  const fs::path dir = Fresh("run_error");
  fs::create_directories(dir / "renders");
  std::ofstream(dir / "renders" / "case_I") << "not a folder\n";
  const Outcome o = Shell(kTestbed + " batch " + kSource +
                          "/scenarios/case_1.yaml --reps 2 --jobs 2 --set simulation.duration_s=1 "
                          "--render --size 64x48 --render-dir " +
                          (dir / "renders").string() + " --out " + (dir / "results").string());
  EXPECT_EQ(o.code, 3) << o.output;
  const nlohmann::json failed =
      testing_support::ReadJson((dir / "results/case_I/rep_00/summary.json").string());
  EXPECT_EQ(failed.at("status").get<std::string>(),
            "error: filesystem error: cannot create directories: Not a directory [" +
                (dir / "renders" / "case_I").string() + "]")
      << failed;
  EXPECT_EQ(Figures(dir / "results/case_I/rep_01").at("status"), "ok");
  // (the record names the build that ran it, as a run's own summary does)
  EXPECT_EQ(failed.at("testbed_build"), Figures(dir / "results/case_I/rep_01").at("testbed_build"));
}

// --reuse copies each run that another batch's folder holds in the same place where it ran the
// same scenario with what this batch's runs write, and runs the others
TEST(Reuse, CopiesTheRunsOfTheSameScenarioAndRunsTheOthers) {
  const fs::path from = Fresh("reuse_from"), out = Fresh("reuse_out");
  ASSERT_EQ(Batch(kTwo, 2, from).code, 0);
  std::ofstream(from / "case_III/rep_00/notes.txt") << "a user's file beside the run\n";
  const Outcome o = Batch(kTwo, 3, out, "--no-timeseries --reuse " + from.string());
  ASSERT_EQ(o.code, 0) << o.output;
  EXPECT_NE(o.output.find("reused: 4 of 6 runs from " + from.string()), std::string::npos)
      << o.output;
  EXPECT_NE(o.output.find("2 runs, 0 failed"), std::string::npos) << o.output;
  for (const char* run : {"case_I/rep_00", "case_I/rep_01", "case_III/rep_00", "case_III/rep_01"}) {
    EXPECT_EQ(Slurp(out / run / "summary.json"), Slurp(from / run / "summary.json")) << run;
  }
  // (the files this batch's run writes: no time series, nothing else of the folder)
  EXPECT_TRUE(fs::exists(out / "case_III/rep_00/whiteboard.png"));
  EXPECT_TRUE(fs::exists(out / "case_III/rep_00/scenario.yaml"));
  EXPECT_FALSE(fs::exists(out / "case_III/rep_00/timeseries.csv"));
  EXPECT_FALSE(fs::exists(out / "case_III/rep_00/notes.txt"));
  // the third repetition ran, as its own (no time series)
  EXPECT_TRUE(fs::exists(out / "case_III/rep_02/summary.json"));
  EXPECT_FALSE(fs::exists(out / "case_III/rep_02/timeseries.csv"));
  EXPECT_NE(Slurp(out / "summary.csv").find("\nIII,3,0,"), std::string::npos);

  // not another scenario's runs
  const fs::path other = Fresh("reuse_other");
  const Outcome changed =
      Batch(kTwo, 2, other, "--set tasks.0.gain_per_s=40 --reuse " + from.string());
  ASSERT_EQ(changed.code, 0) << changed.output;
  EXPECT_NE(changed.output.find("reused: 0 of 4 runs"), std::string::npos) << changed.output;
  EXPECT_NE(Figures(other / "case_I/rep_00"), Figures(from / "case_I/rep_00"));
}

// a run is reused only where it has what the batch's run would write: a time series if it
// writes one, the figures against the push-free twin if it runs it (a run without pushes needs
// none), the frames never (they are not in the run's folder)
TEST(Reuse, OnlyARunThatHasWhatTheBatchsRunWouldWrite) {
  const fs::path bare = Fresh("reuse_bare");
  ASSERT_EQ(Batch(kTwo, 1, bare, "--no-timeseries --no-push-free").code, 0);
  const Outcome series =
      Batch(kTwo, 1, Fresh("reuse_series"), "--no-push-free --reuse " + bare.string());
  EXPECT_NE(series.output.find("reused: 0 of 2 runs"), std::string::npos) << series.output;
  const Outcome twin =
      Batch(kTwo, 1, Fresh("reuse_twin"), "--no-timeseries --reuse " + bare.string());
  EXPECT_NE(twin.output.find("reused: 1 of 2 runs"), std::string::npos) << twin.output;  // case I
  const fs::path frames = Fresh("reuse_frames");
  const Outcome drawn = Batch(kSource + "/scenarios/case_1.yaml", 2, frames / "results",
                              "--no-timeseries --no-push-free --render --size 64x48 --render-dir " +
                                  (frames / "renders").string() + " --reuse " + bare.string());
  ASSERT_EQ(drawn.code, 0) << drawn.output;
  EXPECT_NE(drawn.output.find("reused: 0 of 2 runs"), std::string::npos) << drawn.output;
  EXPECT_TRUE(fs::exists(frames / "renders/case_I/overview/frame_00000.png"));
}

// a failed run reused is the batch's failure (exit 3), as a kept one is for --resume
TEST(Reuse, AFailedRunReusedFailsTheBatch) {
  const std::string failing = "--set robot.servo.kp=1e9 --set robot.servo.kd=1 ";
  const fs::path from = Fresh("reuse_failed_from");
  ASSERT_EQ(Batch(kSource + "/scenarios/case_1.yaml", 1, from, failing).code, 3);
  const Outcome o = Batch(kSource + "/scenarios/case_1.yaml", 1, Fresh("reuse_failed"),
                          failing + "--reuse " + from.string());
  EXPECT_EQ(o.code, 3) << o.output;
  EXPECT_NE(o.output.find("reused: 1 of 1 runs"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("and 1 failed runs kept"), std::string::npos) << o.output;
}

TEST(Reuse, ANoFolderOrTheBatchsOwnIsRefused) {
  const fs::path out = Fresh("reuse_refused");
  const Outcome none = Batch(kTwo, 1, out, "--reuse " + (out / "none").string());
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.output.find("--reuse '" + (out / "none").string() +
                             "': no such folder; expected a batch's results"),
            std::string::npos)
      << none.output;
  EXPECT_FALSE(fs::exists(out));
  fs::create_directories(out);
  const Outcome own = Batch(kTwo, 1, out, "--reuse " + out.string() + "/.");
  EXPECT_EQ(own.code, 2);
  EXPECT_NE(own.output.find("the batch's own --out; --resume keeps the runs finished there"),
            std::string::npos)
      << own.output;
  EXPECT_FALSE(fs::exists(out / "case_I"));
  std::ofstream(out / "file") << "not a folder\n";
  const Outcome file = Batch(kTwo, 1, out, "--reuse " + (out / "file").string());
  EXPECT_EQ(file.code, 2);
  EXPECT_NE(file.output.find("': not a folder; expected a batch's results"), std::string::npos)
      << file.output;
}

// A run records the build that made it, its executable's GNU build ID; --resume and --reuse keep
// only runs of this build: a run of the same scenario by another build (other code, or an older
// testbed that recorded none) is run again, not taken
TEST(AnotherBuild, ItsRunsAreNeitherResumedNorReused) {
  const Outcome elf = Shell("readelf -n " + kTestbed + " | sed -n 's/.*Build ID: *//p'");
  std::string id = elf.output.substr(0, elf.output.find('\n'));
  ASSERT_EQ(id.size(), 40u) << elf.output;
  const fs::path from = Fresh("build_from");
  ASSERT_EQ(Batch(kTwo, 1, from, "--no-timeseries").code, 0);
  auto build_of = [](const fs::path& run) {
    return testing_support::ReadJson(run / "summary.json").value("testbed_build", std::string());
  };
  EXPECT_EQ(build_of(from / "case_I/rep_00"), id);
  EXPECT_EQ(build_of(from / "case_III/rep_00"), id);
  auto made_by = [](const fs::path& run, const char* build) {  // (nullptr: none recorded)
    nlohmann::json j = testing_support::ReadJson(run / "summary.json");
    if (build == nullptr) {
      j.erase("testbed_build");
    } else {
      j["testbed_build"] = build;
    }
    std::ofstream(run / "summary.json") << j.dump(2);
  };
  made_by(from / "case_III/rep_00", "0123456789abcdef0123456789abcdef01234567");
  const Outcome reuse =
      Batch(kTwo, 1, Fresh("build_reuse"), "--no-timeseries --reuse " + from.string());
  ASSERT_EQ(reuse.code, 0) << reuse.output;
  EXPECT_NE(reuse.output.find("reused: 1 of 2 runs from " + from.string() +
                              " (1 run of the same scenario made by another build of the "
                              "testbed: not taken)"),
            std::string::npos)
      << reuse.output;
  const Outcome resume = Batch(kTwo, 1, from, "--no-timeseries --resume");
  ASSERT_EQ(resume.code, 0) << resume.output;
  EXPECT_NE(resume.output.find("resuming: 1 of 2 runs finished, 1 to run (1 run of the same "
                               "scenario made by another build of the testbed: run again)"),
            std::string::npos)
      << resume.output;
  EXPECT_EQ(build_of(from / "case_III/rep_00"), id);
  // one that an older testbed made, with no build recorded
  made_by(from / "case_I/rep_00", nullptr);
  const Outcome older = Batch(kTwo, 1, from, "--no-timeseries --resume");
  EXPECT_NE(older.output.find("resuming: 1 of 2 runs finished, 1 to run (1 run"), std::string::npos)
      << older.output;
  EXPECT_EQ(build_of(from / "case_I/rep_00"), id);
}

}  // namespace batch_runs_test
