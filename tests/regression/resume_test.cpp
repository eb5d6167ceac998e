// A batch killed midway and resumed ends with the results of an uninterrupted batch; SIGINT stops
// a batch cleanly with the summary of what finished.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "sim/experiment/run_summary.h"
#include "support/process.h"
#include "support/source_paths.h"

extern char** environ;

namespace resume_test {

using sim::kTimingKeys;

namespace fs = std::filesystem;

const std::string kScenario = std::string(testing_support::kSourceDir) + "/scenarios/case_3.yaml";

// starts `testbed batch` in a process group of its own
pid_t StartBatch(const fs::path& out, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {testing_support::kTestbedBinary,
                                   "batch",
                                   kScenario,
                                   "--reps",
                                   "6",
                                   "--jobs",
                                   "1",
                                   "--out",
                                   out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  EXPECT_EQ(posix_spawn(&pid, argv[0], &files, &attr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&files);
  posix_spawnattr_destroy(&attr);
  return pid;
}

int Finished(const fs::path& out) {
  int n = 0;
  if (!fs::exists(out / "case_III")) return 0;
  for (const auto& e : fs::directory_iterator(out / "case_III"))
    n += fs::exists(e.path() / "summary.json");
  return n;
}

void WaitFor(const fs::path& out, int runs) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (Finished(out) < runs && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

int Wait(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

using testing_support::Slurp;

bool NoStaging(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.path().filename().string().rfind(".rep_", 0) == 0) return false;
  }
  return true;
}

TEST(Resume, AKilledBatchResumedEndsWithTheUninterruptedResults) {
  const fs::path whole = testing_support::TempPath("resume_whole");
  const fs::path killed = testing_support::TempPath("resume_killed");
  fs::remove_all(whole);
  fs::remove_all(killed);
  ASSERT_EQ(WEXITSTATUS(Wait(StartBatch(whole))), 0);

  // SIGKILL to the batch and its runs, midway
  const pid_t pid = StartBatch(killed);
  WaitFor(killed, 2);
  ::kill(-pid, SIGKILL);
  Wait(pid);
  // (and its runs gone too, not only the batch: a run still exiting holds its staging as live)
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (::kill(-pid, 0) == 0 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const int before = Finished(killed);
  ASSERT_GE(before, 2);
  ASSERT_LT(before, 6);

  // --resume keeps them and redoes only the rest
  ASSERT_EQ(WEXITSTATUS(Wait(StartBatch(killed, {"--resume"}))), 0);
  EXPECT_TRUE(NoStaging(killed));
  for (int r = 0; r < 6; ++r) {
    const fs::path rep = fs::path("case_III") / ("rep_0" + std::to_string(r));
    EXPECT_EQ(Slurp(whole / rep / "timeseries.csv"), Slurp(killed / rep / "timeseries.csv")) << rep;
    nlohmann::json a = testing_support::ReadJson((whole / rep / "summary.json").string());
    nlohmann::json b = testing_support::ReadJson((killed / rep / "summary.json").string());
    for (const std::string& timing : kTimingKeys) a.erase(timing), b.erase(timing);
    EXPECT_EQ(a, b) << rep;
  }
  EXPECT_TRUE(fs::exists(killed / "summary.csv"));
}

TEST(Resume, SigintStopsABatchCleanlyWithTheSummaryOfWhatFinished) {
  const fs::path out = testing_support::TempPath("sigint");
  fs::remove_all(out);
  const pid_t pid = StartBatch(out);
  WaitFor(out, 1);
  ::kill(pid, SIGINT);
  const int status = Wait(pid);
  EXPECT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const int finished = Finished(out);
  EXPECT_GE(finished, 1);
  EXPECT_LT(finished, 6);
  EXPECT_TRUE(NoStaging(out));
  const std::string summary = Slurp(out / "summary.csv");
  EXPECT_NE(summary.find("\nIII," + std::to_string(finished) + ",0,"), std::string::npos)
      << summary;
}

// Two batches into one results directory: the second refuses at once with a message, and the
// first's results and tables are those of a batch that ran alone.
TEST(Lock, ASecondBatchIntoTheSameDirectoryRefusesAndTheFirstEndsWhole) {
  const fs::path out = testing_support::TempPath("lock");
  fs::remove_all(out);
  const pid_t first = StartBatch(out);
  WaitFor(out, 1);  // it is under way, holding the directory
  const testing_support::Outcome second =
      testing_support::Shell(std::string(testing_support::kTestbedBinary) + " batch " + kScenario +
                             " --reps 2 --out " + out.string());
  EXPECT_EQ(second.code, 2) << second.output;
  EXPECT_NE(second.output.find("another batch (pid " + std::to_string(first) + ") is writing into"),
            std::string::npos)
      << second.output;
  // (so is a job list emitted with --force: it would remove the runs the first has made)
  const fs::path jobs = testing_support::TempPath("lock.jobs");
  const testing_support::Outcome emitted =
      testing_support::Shell(std::string(testing_support::kTestbedBinary) + " batch " + kScenario +
                             " --reps 6 --force --set tasks.1.Kd=200 --out " + out.string() +
                             " --emit-jobs " + jobs.string());
  EXPECT_EQ(emitted.code, 2) << emitted.output;
  EXPECT_NE(emitted.output.find("another batch (pid " + std::to_string(first) + ")"),
            std::string::npos)
      << emitted.output;
  EXPECT_FALSE(fs::exists(jobs));
  int status = 0;
  ASSERT_EQ(::waitpid(first, &status, 0), first);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_EQ(Finished(out), 6);
  std::ifstream table(out / "summary.csv");
  std::string header, row;
  std::getline(table, header);
  std::getline(table, row);
  EXPECT_EQ(row.rfind("III,6,0,", 0), 0u) << row;
  // and once the first has ended, the directory is free again
  EXPECT_EQ(testing_support::Shell(std::string(testing_support::kTestbedBinary) + " batch " +
                                   kScenario + " --reps 6 --resume --out " + out.string())
                .code,
            0);
}

}  // namespace resume_test
