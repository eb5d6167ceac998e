// Batch benchmarks (Google Benchmark): the testbed binary as a user runs it, timed by the wall
// clock, with the peak resident memory of its whole process tree (the batch and the runs it
// spawns, summed, sampled every 5 ms from /proc):
//   - the six cases x ten repetitions without rendering, with --jobs 1 and --jobs 2;
//   - one run of case VI without rendering.
// tools/bench.sh runs them and derives the speed-up and the memory ratio. They report; they do
// not fail.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;

const std::string kSource = TESTBED_SOURCE_DIR;
const std::string kBinary = TESTBED_BINARY;

// resident bytes of `root` and all its descendants, from /proc
double TreeRssBytes(pid_t root) {
  std::map<pid_t, pid_t> parent;
  std::map<pid_t, double> rss;
  const double page = static_cast<double>(sysconf(_SC_PAGESIZE));
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(e.path() / "stat"), statm(e.path() / "statm");
    std::string line;
    if (!std::getline(stat, line)) continue;
    const size_t close = line.rfind(')');  // the command may hold spaces
    if (close == std::string::npos) continue;
    char state = 0;
    int ppid = 0;
    if (std::sscanf(line.c_str() + close + 1, " %c %d", &state, &ppid) != 2) continue;
    long size = 0, resident = 0;
    if (!(statm >> size >> resident)) continue;
    const pid_t pid = std::stoi(name);
    parent[pid] = ppid;
    rss[pid] = resident * page;
  }
  double total = 0.0;
  for (const auto& [pid, bytes] : rss) {
    for (pid_t p = pid; p > 1; p = parent.count(p) ? parent[p] : 0) {
      if (p == root) {
        total += bytes;
        break;
      }
    }
  }
  return total;
}

struct Outcome {
  int exit_code = -1;
  double peak_rss_bytes = 0.0;
};

// runs the testbed with `args`, output to /dev/null, sampling the tree's memory until it ends
Outcome Run(const std::vector<std::string>& args) {
  std::vector<char*> argv{const_cast<char*>(kBinary.c_str())};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  Outcome out;
  if (posix_spawn(&pid, kBinary.c_str(), &actions, nullptr, argv.data(), environ) != 0) return out;
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    out.peak_rss_bytes = std::max(out.peak_rss_bytes, TreeRssBytes(pid));
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  out.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return out;
}

fs::path Scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("testbed_bench_" + name);
  fs::remove_all(dir);
  return dir;
}

std::vector<std::string> SixCases() {
  std::vector<std::string> files;
  for (int c = 1; c <= 6; ++c) files.push_back(kSource + "/scenarios/case_" + std::to_string(c) + ".yaml");
  return files;
}

void BM_BatchSixCasesTenReps(benchmark::State& state) {
  const std::string jobs = std::to_string(state.range(0));
  Outcome o;
  for (auto _ : state) {
    state.PauseTiming();
    const fs::path out = Scratch("batch");
    std::vector<std::string> args{"batch"};
    for (const std::string& f : SixCases()) args.push_back(f);
    for (const char* a : {"--reps", "10", "--jobs"}) args.push_back(a);
    args.push_back(jobs);
    args.push_back("--out");
    args.push_back(out.string());
    state.ResumeTiming();
    o = Run(args);
    if (o.exit_code != 0) state.SkipWithError("the batch failed");
  }
  state.counters["runs"] = 60;
  state.counters["peak_rss_MB"] = o.peak_rss_bytes / 1e6;
}
BENCHMARK(BM_BatchSixCasesTenReps)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

void BM_OneRunCaseVI(benchmark::State& state) {
  Outcome o;
  double peak = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    const fs::path out = Scratch("run");
    state.ResumeTiming();
    o = Run({"run", kSource + "/scenarios/case_6.yaml", "--out", out.string()});
    if (o.exit_code != 0) state.SkipWithError("the run failed");
    peak = std::max(peak, o.peak_rss_bytes);
  }
  state.counters["peak_rss_MB"] = peak / 1e6;
}
BENCHMARK(BM_OneRunCaseVI)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

}  // namespace

BENCHMARK_MAIN();
