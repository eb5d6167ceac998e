#include "sim/app/batch.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "sim/app/run_command.h"
#include "sim/experiment/figures.h"
#include "sim/experiment/results.h"
#include "sim/experiment/run.h"
#include "sim/experiment/run_summary.h"
#include "sim/experiment/scenario_reader.h"
#include "sim/experiment/yaml_reader.h"
#include "sim/files/atomic.h"
#include "sim/files/build_id.h"

extern char** environ;

namespace fs = std::filesystem;

namespace sim {
namespace {

struct Job {
  // what it runs: the scenario's file by its absolute path, the --set values, the options (its
  // repetition, what it writes, its frames); the jobs of one scenario (and sweep point) are one
  // group, one after another
  std::string file;
  std::vector<std::string> sets;
  size_t group = 0;
  RunCommand command;
  std::vector<std::string> args;  // ... as a `testbed run` command line (CommandLine)
  std::string label;
  std::string source;  // the scenario file as given
  std::string case_name;
  fs::path dir;          // the run's directory
  std::string scenario;  // its resolved scenario, as the run records it
  // when it was started: the write time of the summary.json its directory held (none: none)
  mutable std::optional<fs::file_time_type> summary_before;
};

// whether the first 64 kB of `path` (a time series' header) hold `text`
bool HoldsText(const fs::path& path, const std::string& text) {
  std::ifstream in(path, std::ios::binary);
  std::string head(64 * 1024, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  return head.find(text) != std::string::npos;
}

volatile std::sig_atomic_t g_interrupted = 0;
void OnInterrupt(int) { g_interrupted = 1; }

// a finished run: its summary is there, this build of the testbed made it (sim/files/build_id.h)
// running the same resolved scenario and, where the job wants them, it has the figures against
// its push-free twin (a run of --no-push-free has not) (in `dir`: the job's own, or where another
// batch ran the same run). `*other_build` counts a run of the same scenario by another build.
bool FinishedIn(const Job& job, const fs::path& dir, size_t* other_build) {
  const RunOptions& run = job.command.options;
  const std::string timeseries = TimeseriesFile(run.timeseries_format);
  if (!fs::exists(dir / "summary.json") || !fs::exists(dir / "scenario.yaml")) return false;
  if (run.write_timeseries && !fs::exists(dir / timeseries)) return false;
  std::ifstream in(dir / "scenario.yaml");
  std::stringstream recorded;
  recorded << in.rdbuf();
  if (recorded.str() != job.scenario) return false;
  try {
    const RunSummary s = ReadRunSummary((dir / "summary.json").string());
    if (s.testbed_build != ThisBuild()) {  // (another experiment: other code ran it)
      ++*other_build;
      return false;
    }
    if (!run.push_free) return true;
    // (a run with hands writes its twin's reference in its time series: q_ref columns)
    if (run.write_timeseries && !s.contacts.empty() && !HoldsText(dir / timeseries, "q_ref")) {
      return false;
    }
    // (a push that ended has its figures against the twin where the twin ran; one the run's end
    // cut off has none either way)
    return std::none_of(s.pushes.begin(), s.pushes.end(),
                        [](const PushRecord& p) { return p.ended && !p.displacement; });
  } catch (const std::exception&) {
    return false;  // run it again
  }
}
bool Finished(const Job& job, size_t* other_build) { return FinishedIn(job, job.dir, other_build); }

// --reuse: the jobs whose run `from` holds in the same place, finished as the job would finish it
// (this build, the same resolved scenario, and what the job writes), copied into theirs: the
// files the job's run writes (its summary as it is, with the figures against its twin where the
// source has them); never one that draws frames (they are not in the run's folder).
// `*other_build`: how many were runs of the same scenario by another build.
std::set<const Job*> Reuse(const std::vector<Job>& jobs, const fs::path& out, const fs::path& from,
                           size_t* other_build) {
  std::set<const Job*> reused;
  for (const Job& job : jobs) {
    const fs::path there = from / job.dir.lexically_relative(out);
    const RunOptions& run = job.command.options;
    if (run.render.enabled) continue;  // (its frames are not in the run's folder)
    if (!FinishedIn(job, there, other_build)) continue;
    std::vector<std::string> files = {"summary.json", "scenario.yaml", "whiteboard.png"};
    if (run.write_timeseries) files.push_back(TimeseriesFile(run.timeseries_format));
    const std::string staging = BeginAtomicDirectory(job.dir.string());
    try {
      for (const std::string& file : files) {
        std::error_code ec;  // (a run that stopped early may lack its whiteboard)
        if (fs::exists(there / file, ec)) fs::copy_file(there / file, fs::path(staging) / file);
      }
      CommitAtomicDirectory(staging, job.dir.string());
    } catch (...) {
      AbandonAtomicDirectory(staging);
      throw;
    }
    reused.insert(&job);
  }
  return reused;
}

// " (N of them made by another build of the testbed: <what>)", or "" for none
std::string OfAnotherBuild(size_t n, const char* what) {
  if (n == 0) return "";
  return " (" + std::to_string(n) + (n == 1 ? " run" : " runs") +
         " of the same scenario made by another build of the testbed: " + what + ")";
}

std::string Recorded(const fs::path& dir) {
  std::ifstream in(dir / "scenario.yaml");
  std::stringstream recorded;
  recorded << in.rdbuf();
  return recorded.str();
}

// a run of another scenario where the job writes its own
bool HoldsAnotherScenario(const Job& job) {
  return fs::exists(job.dir / "scenario.yaml") && Recorded(job.dir) != job.scenario;
}

// a run of another scenario where the batch writes one (--resume reruns it)
std::string OtherScenario(const std::vector<Job>& jobs) {
  for (const Job& job : jobs) {
    if (HoldsAnotherScenario(job)) {
      return job.dir.string() + " holds a run of another scenario (its scenario.yaml differs)";
    }
  }
  return "";
}

// a sweep's points where the batch writes a plain batch or the other way round: one folder's
// tables cannot hold both (refused even with --force)
std::string OtherKind(const fs::path& out, bool is_sweep) {
  if (!fs::is_directory(out)) return "";
  for (const auto& e : fs::directory_iterator(out)) {
    const std::string name = e.path().filename().string();
    if (is_sweep && e.is_directory() && name.rfind("case_", 0) == 0) {
      return e.path().string() + " is a plain batch's case, where this sweep writes its points";
    }
    if (!is_sweep && ((e.is_directory() && name.rfind("point_", 0) == 0) || name == "sweep.yaml")) {
      return e.path().string() + " is a sweep's, where this batch writes a plain one";
    }
  }
  return "";
}

// the folders a batch writes: its runs', their cases', and its tables' (the results folder, or
// a sweep's points)
struct Places {
  std::set<fs::path> mine, cases, tables;
};
Places PlacesOf(const std::vector<Job>& jobs) {
  Places p;
  for (const Job& job : jobs) {
    p.mine.insert(job.dir);
    p.cases.insert(job.dir.parent_path());
    p.tables.insert(job.dir.parent_path().parent_path());
  }
  return p;
}

// runs the batch's tables would count and it does not make: repetitions beyond its own, cases it
// does not run, a sweep's points beyond its grid
std::string Strangers(const Places& places, const fs::path& out, bool is_sweep) {
  const auto& [mine, cases, tables] = places;
  if (!fs::is_directory(out)) return "";
  // the entries named `prefix`* in `dirs` that `known` does not hold
  auto stranger = [](const std::set<fs::path>& dirs, const char* prefix,
                     const std::set<fs::path>& known) -> std::string {
    for (const fs::path& d : dirs) {
      if (!fs::is_directory(d)) continue;
      for (const auto& e : fs::directory_iterator(d)) {
        if (e.is_directory() && e.path().filename().string().rfind(prefix, 0) == 0 &&
            !known.count(e.path())) {
          return e.path().string();
        }
      }
    }
    return "";
  };
  if (const std::string p = is_sweep ? stranger({out}, "point_", tables) : ""; !p.empty())
    return p + " is not one of this sweep's points: the tables would count it";
  if (const std::string c = stranger(tables, "case_", cases); !c.empty())
    return c + " holds runs of a case this batch does not run: the tables would count them";
  if (const std::string r = stranger(cases, "rep_", mine); !r.empty())
    return r + " is not one of this batch's repetitions (--reps): the tables would count it";
  return "";
}

}  // namespace

void RefuseOtherScenario(const Scenario& s, const std::string& out_dir, int rep) {
  const fs::path dir = RunDirectory(out_dir, s.case_name, rep);
  if (!fs::exists(dir / "scenario.yaml")) return;
  if (Recorded(dir) != ResolvedText(s)) {
    throw std::runtime_error(dir.string() +
                             " holds a run of another scenario (its scenario.yaml differs); "
                             "choose another --out, or --force to replace it");
  }
}

namespace {

// the summary of a run that died without writing one, so the tables count it as failed, with
// the reason it gave (its last line on standard error) or the signal that ended it
void RecordCrash(const Job& job, int status, const std::string& said) {
  // the run's own summary of its failure, if it wrote one (not one an earlier run left)
  std::error_code ec;
  const fs::path summary = job.dir / "summary.json";
  if (fs::exists(summary) &&
      (!job.summary_before || fs::last_write_time(summary, ec) != *job.summary_before)) {
    return;
  }
  RunSummary record;
  record.complete = false;
  record.tracking = kTrackingNotJudged;
  const std::string reason = said.rfind("error: ", 0) == 0 ? said.substr(7) : said;
  record.status =
      WIFSIGNALED(status)
          ? "crashed: signal " + std::to_string(WTERMSIG(status)) +
                (reason.empty() ? "" : " (" + reason + ")")
          : "error: " +
                (reason.empty() ? "exit code " + std::to_string(WEXITSTATUS(status)) : reason);
  const int rep = job.command.options.rep;
  record.rep = rep;
  record.case_name = job.case_name;
  // (as a run records them: the build that ran it, the batch's own executable, and its seed)
  record.testbed_build = ThisBuild();
  try {
    record.seed =
        YAML::Load(job.scenario)["simulation"]["seed"].as<uint64_t>() + static_cast<uint64_t>(rep);
  } catch (const YAML::Exception&) {
  }
  // in place of the whole directory: nothing of an earlier run stays beside the record
  const std::string staging = BeginAtomicDirectory(job.dir.string());
  try {
    WriteFileAtomic(staging + "/summary.json", SummaryJson(record));
    CommitAtomicDirectory(staging, job.dir.string());
  } catch (...) {
    AbandonAtomicDirectory(staging);
    throw;
  }
}

std::string ShellQuote(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                        "0123456789_-./=:,+") == std::string::npos) {
    return s;
  }
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// where --emit-jobs may write its list: a new file, or one that holds a job list (an earlier
// one); never a file of another kind (a scenario that the shell's glob put after the option) or
// a folder, and only in a folder that exists and can be written
void CheckJobListPath(const std::string& path) {
  const std::string option = "--emit-jobs '" + path + "': ";
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw ScenarioError(option + "is a folder; expected a file");
  if (fs::exists(path, ec)) {
    std::ifstream in(path);
    for (std::string line; std::getline(in, line);) {
      if (line.empty()) continue;
      // (each line of a list: the program, `run`, a scenario, `--out`, ...)
      if (line.find(" run ") == std::string::npos || line.find(" --out ") == std::string::npos) {
        throw ScenarioError(option + "the file exists and is not a job list (a line of it: '" +
                            line.substr(0, 60) +
                            "'); nothing written: give a new file, or remove that one");
      }
    }
  }
  const fs::path parent = fs::path(path).has_parent_path() ? fs::path(path).parent_path() : ".";
  if (!fs::is_directory(parent, ec) || ::access(parent.c_str(), W_OK) != 0) {
    throw ScenarioError(option + "cannot write into " + parent.string() +
                        " (no such folder, or not writable)");
  }
}

// the job's `testbed run` command line, the options its run is given (`render_args`: the frames'
// options as the batch was given them, for a run that draws them)
std::vector<std::string> CommandLine(const std::string& executable, const Job& job,
                                     const std::vector<std::string>& render_args) {
  const RunOptions& run = job.command.options;
  std::vector<std::string> args = {
      executable, "run", job.file, "--out", run.out_dir, "--rep", std::to_string(run.rep)};
  if (job.command.quiet) args.push_back("--quiet");
  for (const std::string& set : job.sets) args.insert(args.end(), {"--set", set});
  if (job.command.force) args.push_back("--force");
  if (!run.write_timeseries) args.push_back("--no-timeseries");
  if (!run.push_free) args.push_back("--no-push-free");
  if (run.write_timeseries && run.timeseries_format == TimeseriesFormat::kNpy)
    args.insert(args.end(), {"--timeseries-format", "npy"});
  if (run.render.enabled) {
    args.push_back("--render");
    args.insert(args.end(), render_args.begin(), render_args.end());
  }
  return args;
}

// starts the run with its standard error into `log`, for the reason of a failure
pid_t Spawn(const Job& job, const fs::path& log) {
  std::vector<std::string> args = job.args;
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const int error = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) throw std::runtime_error("cannot start " + job.args[0]);
  return pid;
}

// whether this process runs one thread (a process of several is not forked: the child would
// hold the others' locks and none of their threads)
bool SingleThreaded() {
  std::error_code ec;
  size_t threads = 0;
  for (fs::directory_iterator t("/proc/self/task", ec), end; !ec && t != end; t.increment(ec))
    ++threads;
  return !ec && threads == 1;
}

// A job's scenario as its command line reads it, and its preparation for the runs that draw no
// frames: made once for a group of jobs, as its first is started (none where that failed: the
// run then reads it and says why, as its command line would).
struct Ready {
  size_t group = 0;
  std::unique_ptr<const Scenario> scenario;
  std::shared_ptr<const PreparedRun> prepared;
};
void MakeReady(const Job& job, const RenderOptions& frames, Ready* ready) {
  if (ready->scenario && ready->group == job.group) return;
  ready->group = job.group;
  ready->scenario.reset();
  ready->prepared.reset();
  try {
    auto s = std::make_unique<const Scenario>(LoadScenario(job.file, job.sets));
    RenderOptions none = frames;
    none.enabled = false;
    ready->prepared = PrepareRun(*s, none);
    ready->scenario = std::move(s);
  } catch (const std::exception&) {
    ready->prepared.reset();
  }
}

// starts the run as Spawn does, in a fork of this process: the same run as its command line's,
// without the program's start (its libraries loaded, the scenario read, its model compiled: a
// third of a short run's time). `lock`: the batch's lock, which the run does not hold.
pid_t Fork(const Job& job, const Ready& ready, const fs::path& log, int lock) {
  const int err = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (err < 0) throw std::runtime_error(log.string() + ": cannot create a run's log");
  std::fflush(nullptr);  // (nothing of ours said twice)
  // (SIGINT held until the run has its own handling back: a Ctrl-C meanwhile stops it, as it
  // stops a run started anew, not only the batch's copy of the flag)
  sigset_t interrupt, before;
  sigemptyset(&interrupt);
  sigaddset(&interrupt, SIGINT);
  sigprocmask(SIG_BLOCK, &interrupt, &before);
  const pid_t pid = ::fork();
  if (pid != 0) {
    sigprocmask(SIG_SETMASK, &before, nullptr);
    ::close(err);
    if (pid < 0) throw std::runtime_error("cannot start a run (fork)");
    return pid;
  }
  // the run, as `testbed run` with the job's command line would do it
  ::signal(SIGINT, SIG_DFL);
  sigprocmask(SIG_SETMASK, &before, nullptr);
  ::close(lock);
  ::dup2(err, STDERR_FILENO);
  ::close(err);
  int code = 1;
  try {
    if (ready.scenario) {
      code = RunOnce(*ready.scenario, job.command, ready.prepared.get());
    } else {
      code = RunOnce(LoadScenario(job.file, job.sets), job.command);
    }
  } catch (const std::exception& e) {
    code = SayError(e);
  }
  std::fflush(nullptr);
  ::_exit(code);  // (the batch's own state is not this process's to tear down)
}

// what a run said on its standard error: passed on to ours but the lines the batch has said for
// all its runs (`said`), and its last line (the reason of a failure: "error: ...")
std::string PassOn(const fs::path& log, const std::set<std::string>& said) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!said.count(line)) std::fprintf(stderr, "%s\n", line.c_str());
    if (!line.empty()) last = line;
  }
  std::error_code ec;
  fs::remove(log, ec);
  return last;
}

// An exclusive lock on a results directory (flock on <dir>/.batch.lock, released when the batch
// ends or dies), holding the pid of the batch that has it.
class BatchLock {
 public:
  explicit BatchLock(const fs::path& dir) : path_(dir / ".batch.lock") {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error(path_.string() + ": cannot create the batch's lock file");
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      char holder[32] = "";
      const ssize_t n = ::pread(fd_, holder, sizeof(holder) - 1, 0);
      holder[n > 0 ? n : 0] = '\0';
      ::close(fd_);
      throw std::runtime_error(
          dir.string() + ": another batch (pid " + std::string(holder) +
          ") is writing into this results directory; wait for it to end or give "
          "another --out");
    }
    const std::string pid = std::to_string(::getpid());
    if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
      // the pid is for messages only
    }
  }
  ~BatchLock() { ::close(fd_); }
  int fd() const { return fd_; }
  BatchLock(const BatchLock&) = delete;
  BatchLock& operator=(const BatchLock&) = delete;

 private:
  fs::path path_;
  int fd_ = -1;
};

}  // namespace

int RunBatch(const BatchOptions& o) {
  const fs::path out = fs::absolute(o.out_dir).lexically_normal();
  const fs::path reuse = o.reuse.empty() ? fs::path() : fs::absolute(o.reuse).lexically_normal();
  if (!reuse.empty()) {
    std::error_code ec;
    if (!fs::is_directory(reuse, ec)) {
      throw ScenarioError("--reuse '" + o.reuse +
                          "': " + (fs::exists(reuse, ec) ? "not a folder" : "no such folder") +
                          "; expected a batch's results");
    }
    if (fs::equivalent(reuse, out, ec)) {
      throw ScenarioError("--reuse '" + o.reuse +
                          "': the batch's own --out; --resume keeps the runs finished there");
    }
  }
  for (size_t i = 0; i < o.sweep.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      if (o.sweep[i].key == o.sweep[j].key) {
        throw ScenarioError("--sweep '" + o.sweep[i].key +
                            "': swept twice; a key may be swept once");
      }
    }
    for (const std::string& entry : o.overrides) {
      const auto [origin, set] = SplitOrigin(entry);
      if (origin.rfind("profile ", 0) != 0 && set.rfind(o.sweep[i].key + "=", 0) == 0) {
        throw ScenarioError("--sweep '" + o.sweep[i].key + "': also given by " + origin +
                            "; a key may be set or swept, once");
      }
    }
  }
  // a bound on the runs, before any is resolved (each job holds its scenario's text: a grid of a
  // million points would take a hour and gigabytes to resolve, and years to run here)
  {
    double runs = static_cast<double>(o.scenarios.size()) * o.reps;
    std::string grid;
    for (const SweepParameter& p : o.sweep) {
      runs *= static_cast<double>(p.values.size());
      grid += (grid.empty() ? "" : " x ") + std::to_string(p.values.size());
    }
    if (runs > kMaxBatchRuns) {
      char count[32];
      std::snprintf(count, sizeof(count), "%.0f", runs);
      throw ScenarioError(
          std::string("a batch of ") + count + " runs (" + std::to_string(o.scenarios.size()) +
          " scenario(s) x " + std::to_string(o.reps) + " repetition(s)" +
          (grid.empty() ? "" : " x a sweep of " + grid + " values") + "), more than the " +
          std::to_string(kMaxBatchRuns) +
          " a batch takes: sweep fewer values, or split the grid into batches of their own --out");
    }
  }
  const auto points = Grid(o.sweep);
  const bool is_sweep = !o.sweep.empty();

  // every job, each scenario and point checked before anything runs
  std::vector<Job> jobs;
  size_t groups = 0;
  // the scenarios' errors, each once: one that a swept key's every value meets (a misspelt key)
  // is said once, with the values beside it
  struct Error {
    std::string text, value;          // (the swept value it names, if any)
    std::vector<std::string> others;  // the other values that met it
  };
  std::vector<Error> errors;
  std::map<std::string, size_t> error_of;  // its text with the swept value's origin taken out
  // the runs' notes (pushes that never act), said once here, not by each run (PassOn)
  std::vector<std::string> notes;
  std::set<std::string> runs_notes;
  YAML::Node sweep_record(YAML::NodeType::Sequence);
  for (size_t p = 0; p < points.size(); ++p) {
    // a profile's setting of a swept key gives way to the sweep, as to a --set
    std::vector<std::string> overrides;
    for (const std::string& entry : o.overrides) {
      const std::string set = SplitOrigin(entry).second;
      const bool swept = std::any_of(o.sweep.begin(), o.sweep.end(),
                                     [&](const auto& s) { return set.rfind(s.key + "=", 0) == 0; });
      if (!swept) overrides.push_back(entry);
    }
    YAML::Node record;
    record["point"] = PointDirectoryName(p);
    for (size_t k = 0; k < o.sweep.size(); ++k) {
      overrides.push_back(o.sweep[k].OriginOf(points[p][k]) + "\t" + o.sweep[k].key + "=" +
                          points[p][k]);
      record["parameters"][o.sweep[k].key] = RecordedValue(points[p][k]);
    }
    sweep_record.push_back(record);
    const fs::path dir = is_sweep ? out / PointDirectoryName(p) : out;
    for (const std::string& path : o.scenarios) {
      Scenario s;
      try {
        s = LoadScenario(path, overrides);
        CheckScenario(s);  // (a run's configuration error is the batch's, before anything runs)
      } catch (const std::exception& e) {
        // (every file's errors at once: one fixed a try is slow work for a batch of copies)
        std::string generic = e.what(), value;
        for (size_t k = 0; k < o.sweep.size() && value.empty(); ++k) {
          const std::string origin = o.sweep[k].OriginOf(points[p][k]);
          if (const size_t at = generic.find(origin); at != std::string::npos) {
            generic.replace(at, origin.size(), "\n" + o.sweep[k].key);
            value = points[p][k];
          }
        }
        if (const auto [it, added] = error_of.emplace(generic, errors.size()); added) {
          errors.push_back({e.what(), value, {}});
        } else if (Error& first = errors[it->second];
                   !value.empty() && value != first.value &&
                   std::find(first.others.begin(), first.others.end(), value) ==
                       first.others.end()) {
          first.others.push_back(value);  // (each once: the grid meets it at every other key's)
        }
        continue;
      }
      // the scenario as the runs' command line reads it: the file by its absolute path, each --set
      // without its origin
      const std::string absolute = fs::absolute(path).lexically_normal().string();
      if (const std::string note = PushesAfterTheEnd(s); !note.empty()) {
        notes.push_back((is_sweep ? PointDirectoryName(p) + ": " : "") + path + ": " + note);
        runs_notes.insert("note: " + absolute + ": " + note);  // (each run's, RunOnce)
      }
      std::vector<std::string> sets;
      for (const std::string& set : overrides) sets.push_back(SplitOrigin(set).second);
      ++groups;
      for (int r = 0; r < o.reps; ++r) {
        Job job;
        job.file = absolute;
        job.sets = sets;  // (checked here: the runs need no origin)
        job.group = groups;
        RunOptions& run = job.command.options;
        run.out_dir = dir.string();
        run.rep = r;
        run.write_timeseries = o.timeseries;
        run.timeseries_format = o.timeseries_format;
        run.push_free = o.push_free;
        run.render = o.render;
        run.render.enabled = !o.render_args.empty() && (r == 0 || o.render_all);
        // (a resumed batch replaces what it runs again: a run of another scenario there)
        job.command.force = o.force || o.resume;
        job.command.quiet = true;
        job.args = CommandLine(o.executable, job, o.render_args);
        job.dir = RunDirectory(dir, s.case_name, r);
        job.label = (is_sweep ? PointDirectoryName(p) + "/" : "") + CaseDirectoryName(s.case_name) +
                    "/" + RepDirectoryName(r);
        job.scenario = ResolvedText(s);
        job.source = path;
        job.case_name = s.case_name;
        jobs.push_back(job);
      }
    }
  }
  if (!errors.empty()) {
    std::string text;
    for (const Error& e : errors) {
      std::string others;
      for (const std::string& v : e.others) others += (others.empty() ? "" : ", ") + v;
      text += (text.empty() ? "" : "\n") + e.text +
              (others.empty() ? "" : " (the same for its value(s) " + others + ")");
    }
    throw ScenarioError(text);
  }
  for (const std::string& note : notes) std::fprintf(stderr, "note: %s\n", note.c_str());
  // one run a directory: two scenarios of one case name would write over each other's runs
  std::map<fs::path, const Job*> by_dir;
  for (const Job& job : jobs) {
    const auto [first, fresh] = by_dir.emplace(job.dir, &job);
    if (fresh) continue;
    const Job& other = *first->second;
    std::error_code ec;  // (one file by two paths: scenarios/x.yaml and ./scenarios/x.yaml)
    const bool same = other.source == job.source || fs::equivalent(other.source, job.source, ec);
    if (same) {
      throw ScenarioError(
          (other.source == job.source ? job.source : other.source + " (as " + job.source + ")") +
          " is given twice: give it once");
    }
    throw ScenarioError(other.source + " and " + job.source + " are both case '" + job.case_name +
                        "': their runs would write into one directory, " + job.dir.string() +
                        "; give each scenario its own case name (or run them into separate "
                        "--out folders)");
  }
  // never mixed into what is there (--resume reruns what differs, --force runs regardless)
  auto refuse_mixing = [&] {
    if (const std::string other = OtherKind(out, is_sweep); !other.empty()) {
      throw std::runtime_error(other +
                               ": one folder's tables cannot count both; choose another "
                               "--out (--force does not mix them)");
    }
    // (a run's folder the batch does not write, without its summary: its tables would refuse it
    // once every run had run, --force or not)
    const Places places = PlacesOf(jobs);
    for (const fs::path& table : places.tables) {
      for (const RunLocation& run : FindRuns(table)) {
        if (places.mine.count(run.dir) || fs::exists(run.dir / "summary.json")) continue;
        throw std::runtime_error(run.dir.string() +
                                 ": no summary.json (not a run of this batch, and its tables "
                                 "would refuse it); remove the folder, or choose another --out");
      }
    }
    if (o.force) return;
    // (--resume is offered where it helps: it reruns another scenario's runs, never strangers)
    if (const std::string other = o.resume ? "" : OtherScenario(jobs); !other.empty()) {
      throw std::runtime_error(other +
                               "; choose another --out, or --resume (rerun what differs)"
                               " or --force");
    }
    if (const std::string strangers = Strangers(places, out, is_sweep); !strangers.empty()) {
      throw std::runtime_error(strangers +
                               "; choose another --out, or --force to write there anyway "
                               "(the tables will count them)");
    }
  };
  // with --resume or --force, the runs of another scenario that the batch will replace go before
  // anything is written, with the tables that counted them (made again once its runs are done):
  // none is left where the tables would count it as the new one's, should the batch stop or its
  // jobs only be emitted
  auto drop_replaced = [&] {
    if (!(o.resume || o.force)) return;
    bool removed = false;
    for (const Job& job : jobs) {
      if (!HoldsAnotherScenario(job)) continue;
      fs::remove_all(job.dir);
      removed = true;
    }
    if (removed) {
      std::error_code ec;
      fs::remove(out / "summary.csv", ec);
      fs::remove(out / "sweep.csv", ec);
    }
  };
  // the sweep's grid, for the tables (written once nothing refused the batch)
  auto write_sweep = [&] {
    if (!is_sweep) return;
    YAML::Emitter e;
    e << sweep_record;
    WriteFileAtomic((out / "sweep.yaml").string(), std::string(e.c_str()) + "\n");
  };

  // the frames' folder, made once nothing else refuses; where it cannot be, the results folder
  // this batch made goes again
  auto make_render_dir = [&](bool out_existed) {
    if (o.render_dir.empty()) return;
    try {
      CreateOutputDirectory(o.render_dir);
    } catch (const std::exception&) {
      std::error_code ec;
      if (!out_existed) fs::remove_all(out, ec);
      throw;
    }
  };

  // --reuse: the runs another batch made, copied (said, with how many)
  auto reuse_runs = [&] {
    if (reuse.empty()) return std::set<const Job*>();
    size_t other_build = 0;
    const std::set<const Job*> reused = Reuse(jobs, out, reuse, &other_build);
    std::fprintf(stderr, "reused: %zu of %zu runs from %s%s\n", reused.size(), jobs.size(),
                 reuse.string().c_str(), OfAnotherBuild(other_build, "not taken").c_str());
    return reused;
  };

  // emitted: one command per line, for another engine
  if (!o.emit_jobs.empty()) {
    CheckJobListPath(o.emit_jobs);  // (before anything is written)
    const bool out_existed = fs::exists(out);
    CreateOutputDirectory(out);
    const BatchLock lock(out);  // (not while a batch writes there)
    refuse_mixing();
    make_render_dir(out_existed);  // (the jobs' frames go there: checked as for a run here)
    drop_replaced();
    write_sweep();
    const std::set<const Job*> reused = reuse_runs();
    // with --resume, the runs that have not finished alone
    std::string lines;
    size_t emitted = 0, other_build = 0;
    for (const Job& job : jobs) {
      if (reused.count(&job) || (o.resume && Finished(job, &other_build))) continue;
      for (size_t i = 0; i < job.args.size(); ++i) {
        if (i > 0) lines += ' ';
        lines += ShellQuote(job.args[i]);
      }
      lines += "\n";
      ++emitted;
    }
    WriteFileAtomic(o.emit_jobs, lines);
    if (o.resume) {
      std::fprintf(stderr, "resuming: %zu of %zu runs finished%s\n", jobs.size() - emitted,
                   jobs.size(), OfAnotherBuild(other_build, "listed again").c_str());
    }
    std::fprintf(stderr, "%zu jobs written to %s; then: %s summary %s\n", emitted,
                 o.emit_jobs.c_str(), o.executable.c_str(), out.string().c_str());
    return 0;
  }

  // one batch at a time in a results directory: the second refuses, never interleaves its tables
  const bool out_existed = fs::exists(out);
  CreateOutputDirectory(out);
  const BatchLock lock(out);
  refuse_mixing();
  make_render_dir(out_existed);
  drop_replaced();
  write_sweep();

  // with --resume, what already finished stays
  RemoveStagingDirectories(out);
  const std::set<const Job*> reused = reuse_runs();
  std::vector<const Job*> todo;
  size_t kept_failed = 0;  // (the runs kept that failed: the batch's exit says them as its own)
  size_t other_build = 0;
  for (const Job& job : jobs) {
    if (!reused.count(&job) && !(o.resume && Finished(job, &other_build))) {
      todo.push_back(&job);
      continue;
    }
    try {
      if (ReadRunSummary((job.dir / "summary.json").string()).status != "ok") ++kept_failed;
    } catch (const std::exception&) {
      ++kept_failed;
    }
  }
  if (o.resume) {
    const std::string of_them =
        kept_failed == 0 ? "" : " (" + std::to_string(kept_failed) + " of them failed)";
    std::fprintf(stderr, "resuming: %zu of %zu runs finished%s, %zu to run%s\n",
                 jobs.size() - todo.size(), jobs.size(), of_them.c_str(), todo.size(),
                 OfAnotherBuild(other_build, "run again").c_str());
  }

  // run them, --jobs at a time; SIGINT stops the batch cleanly
  g_interrupted = 0;
  struct sigaction action {
  }, previous{};
  action.sa_handler = OnInterrupt;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &previous);
  const auto start = std::chrono::steady_clock::now();
  std::map<pid_t, const Job*> running;
  const fs::path logs = fs::temp_directory_path() / ("testbed-batch-" + std::to_string(::getpid()));
  fs::create_directories(logs);
  auto log_of = [&logs](pid_t pid) { return logs / (std::to_string(pid) + ".stderr"); };
  size_t started = 0;
  // the runs of a scenario's repetitions forked from this process, which reads and prepares
  // their scenario once, where it can be (one thread); a run alone in its group (a sweep point's
  // one repetition) started anew: a fork of its own work costs more than a new process (the
  // batch's pages it writes are copied, and the batch's that the work wrote after each fork:
  // 100 points of a 10 ms run, 2.16 s started anew, 2.27 s forked, 2.47 s prepared here)
  const bool forked = SingleThreaded();
  Ready ready;
  std::map<size_t, size_t> in_group;  // the runs of each group to run
  for (const Job* job : todo) ++in_group[job->group];
  size_t next = 0, done = 0, failed = 0, untracked = 0;
  bool stopping = false;  // (the runs under way told to stop)
  while (done < todo.size()) {
    while (!g_interrupted && running.size() < static_cast<size_t>(std::max(1, o.jobs)) &&
           next < todo.size()) {
      const fs::path log = logs / ("start-" + std::to_string(started++));
      std::error_code ec;
      const fs::path summary = todo[next]->dir / "summary.json";
      todo[next]->summary_before.reset();
      if (fs::exists(summary)) todo[next]->summary_before = fs::last_write_time(summary, ec);
      pid_t pid = 0;
      if (forked && in_group[todo[next]->group] > 1) {
        MakeReady(*todo[next], o.render, &ready);
        pid = Fork(*todo[next], ready, log, lock.fd());
      } else {
        pid = Spawn(*todo[next], log);
      }
      fs::rename(log, log_of(pid));
      running[pid] = todo[next];
      ++next;
    }
    if (g_interrupted && running.empty()) break;
    // (interrupted while it started runs, not while it waited: they are stopped all the same)
    if (g_interrupted && !stopping) {
      for (const auto& [child, job] : running) ::kill(child, SIGTERM);
      stopping = true;
    }
    int status = 0;
    const pid_t pid = ::wait(&status);
    if (pid < 0) {
      if (errno == EINTR && g_interrupted) {
        for (const auto& [child, job] : running) ::kill(child, SIGTERM);
        continue;
      }
      break;
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const std::string said = PassOn(log_of(pid), runs_notes);
    if (g_interrupted && !(WIFEXITED(status) && WEXITSTATUS(status) == 0)) {
      running.erase(it);  // stopped by the interruption: not a result
      continue;
    }
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    ++done;
    if (!ok) {
      ++failed;
      RecordCrash(*it->second, status, said);
    }
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::string verdict = ok ? "ok" : (WIFEXITED(status) ? "FAILED" : "CRASHED");
    if (fs::exists(it->second->dir / "summary.json")) {
      // (a run that kept its limits but did not draw its path, said so: counted apart)
      try {
        const RunSummary s = ReadRunSummary((it->second->dir / "summary.json").string());
        if (!ok) verdict += ": " + s.status;
        if (ok && !s.tracked()) {
          verdict += ", but " + s.tracking;
          ++untracked;
        }
      } catch (const std::runtime_error&) {
      }
    }
    std::fprintf(stderr, "[%zu/%zu] %s %s  (%.1f s elapsed)\n", done, todo.size(),
                 it->second->label.c_str(), verdict.c_str(), elapsed);
    running.erase(it);
  }
  sigaction(SIGINT, &previous, nullptr);
  std::error_code ec;
  fs::remove_all(logs, ec);
  RemoveStagingDirectories(out);
  // the tables of whatever finished (a run may have written its summary and then been stopped)
  std::string summary = "none (no run finished)";
  bool any = false;
  for (const auto& e : fs::recursive_directory_iterator(out))
    any = any || e.path().filename() == "summary.json";
  if (any) summary = WriteBatchSummary(out.string());
  if (g_interrupted) {
    std::fprintf(stderr,
                 "interrupted: %zu runs finished, %zu not; summary of what finished: %s; "
                 "run the same command with --resume to finish\n",
                 done, todo.size() - done, summary.c_str());
    return 130;
  }
  std::fprintf(stderr, "%zu runs, %zu failed%s%s; summary: %s\n", todo.size(), failed,
               kept_failed == 0
                   ? ""
                   : (", and " + std::to_string(kept_failed) + " failed runs kept").c_str(),
               untracked == 0 ? ""
                              : (", " + std::to_string(untracked) +
                                 " kept their limits but lost the path (tracking_failed in the "
                                 "tables)")
                                    .c_str(),
               summary.c_str());
  return failed + kept_failed == 0 ? 0 : 3;
}

}  // namespace sim
