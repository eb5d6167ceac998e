// Batch benchmarks (Google Benchmark): the testbed binary as a user runs it, timed by the wall
// clock:
//   - the six cases x ten repetitions without rendering, with --jobs 1 and --jobs 2, and with
//     --jobs 2 and --no-timeseries (the share of the time series in the batch) or with the time
//     series as timeseries.npy;
//   - the peak memory of a batch with --jobs 2 and of one run of case VI without rendering: the
//     proportional set size of the whole process tree (the batch and the runs it spawns),
//     sampled every 20 ms from /proc.
// tools/bench.sh runs them and derives the speed-up and the memory ratio. They report; they do
// not fail.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

#include "tests/benchmarks/scratch.h"

namespace {

namespace fs = std::filesystem;

const std::string kSource = TESTBED_SOURCE_DIR;
const std::string kBinary = TESTBED_BINARY;

// the processes below `pid`, from /proc/<pid>/task/<tid>/children
void Descendants(pid_t pid, std::vector<pid_t>& out) {
  std::error_code ec;
  for (const auto& task :
       fs::directory_iterator(fs::path("/proc") / std::to_string(pid) / "task", ec)) {
    std::ifstream children(task.path() / "children");
    pid_t child = 0;
    while (children >> child) {
      out.push_back(child);
      Descendants(child, out);
    }
  }
}

// proportional set size of `root` and its descendants (shared pages split between the processes
// that share them, so a tree's figure is what it costs the machine), from smaps_rollup
double TreePssBytes(pid_t root) {
  std::vector<pid_t> tree{root};
  Descendants(root, tree);
  double total = 0.0;
  for (pid_t pid : tree) {
    std::ifstream rollup(fs::path("/proc") / std::to_string(pid) / "smaps_rollup");
    std::string key;
    double kb = 0.0;
    while (rollup >> key) {
      if (key == "Pss:" && rollup >> kb) {
        total += kb * 1024.0;
        break;
      }
      rollup.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
    }
  }
  return total;
}

struct Outcome {
  int exit_code = -1;
  double peak_pss_bytes = 0.0;
};

// runs the testbed with `args`, output to /dev/null; with `sample_memory`, samples the tree's
// memory every 20 ms until it ends (the sampling costs CPU: timed benchmarks do not sample)
Outcome Run(const std::vector<std::string>& args, bool sample_memory) {
  std::vector<char*> argv{const_cast<char*>(kBinary.c_str())};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  Outcome out;
  const int spawned = posix_spawn(&pid, kBinary.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return out;
  int status = 0;
  for (;;) {
    const pid_t done = waitpid(pid, &status, sample_memory ? WNOHANG : 0);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) return out;  // lost the child: no figure
    if (done == 0) {
      out.peak_pss_bytes = std::max(out.peak_pss_bytes, TreePssBytes(pid));
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  out.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return out;
}

std::vector<std::string> SixCases() {
  std::vector<std::string> files;
  for (int c = 1; c <= 6; ++c)
    files.push_back(kSource + "/scenarios/case_" + std::to_string(c) + ".yaml");
  return files;
}

// timeseries: 0 none, 1 CSV, 2 NumPy's .npy
std::vector<std::string> BatchArgs(int reps, int jobs, const fs::path& out, int timeseries = 1) {
  std::vector<std::string> args{"batch"};
  for (const std::string& f : SixCases()) args.push_back(f);
  for (const std::string& a : {std::string("--reps"), std::to_string(reps), std::string("--jobs"),
                               std::to_string(jobs), std::string("--out"), out.string()}) {
    args.push_back(a);
  }
  if (timeseries == 0) args.push_back("--no-timeseries");
  if (timeseries == 2) {
    args.push_back("--timeseries-format");
    args.push_back("npy");
  }
  return args;
}

// wall time of the six cases x ten repetitions (60 runs), --jobs 1 or 2, and with --jobs 2 and
// --no-timeseries (timeseries 0): what writing the 60 time series costs the batch, or with them
// as timeseries.npy (2); each batch starts with nothing of the last left to write back
void BM_BatchSixCasesTenReps(benchmark::State& state) {
  for (auto _ : state) {
    state.PauseTiming();
    const fs::path out = bench::Scratch("batch");
    // the last batch's files written back first: else a batch pays for the one before it
    // (hundreds of MB of time series), and the last of them looked slower than it is
    ::sync();
    state.ResumeTiming();
    if (Run(BatchArgs(10, static_cast<int>(state.range(0)), out, static_cast<int>(state.range(1))),
            false)
            .exit_code != 0) {
      state.SkipWithError("the batch failed");
    }
  }
  state.counters["runs"] = 60;
}
BENCHMARK(BM_BatchSixCasesTenReps)
    ->ArgNames({"jobs", "timeseries"})
    ->Args({1, 1})
    ->Args({2, 1})
    ->Args({2, 0})
    ->Args({2, 2})
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

// peak memory of a batch (six cases x two repetitions) with --jobs 2: the batch and its runs
void BM_BatchPeakMemory(benchmark::State& state) {
  double peak = 0.0;
  for (auto _ : state) {
    const Outcome o = Run(BatchArgs(2, 2, bench::Scratch("batch_memory")), true);
    if (o.exit_code != 0) state.SkipWithError("the batch failed");
    peak = std::max(peak, o.peak_pss_bytes);
  }
  state.counters["peak_pss_MB"] = peak / 1e6;
}
BENCHMARK(BM_BatchPeakMemory)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

// one run of case VI (with its push-free reference run), written: wall time and peak memory
void BM_OneRunCaseVI(benchmark::State& state) {
  double peak = 0.0;
  for (auto _ : state) {
    const Outcome o = Run(
        {"run", kSource + "/scenarios/case_6.yaml", "--out", bench::Scratch("run").string()}, true);
    if (o.exit_code != 0) state.SkipWithError("the run failed");
    peak = std::max(peak, o.peak_pss_bytes);
  }
  state.counters["peak_pss_MB"] = peak / 1e6;
}
BENCHMARK(BM_OneRunCaseVI)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

}  // namespace

int main(int argc, char** argv) { return bench::RunAndClean(argc, argv); }
