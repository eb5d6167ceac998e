#include "sim/batch.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <stdexcept>

#include "sim/results.h"
#include "sim/scenario.h"

extern char** environ;

namespace fs = std::filesystem;

namespace sim {
namespace {

struct Job {
  std::string scenario, label;
  int rep = 0;
};

pid_t Spawn(const BatchOptions& o, const Job& job) {
  std::vector<std::string> args = {o.executable, "run", job.scenario, "--out", o.out_dir,
                                   "--rep", std::to_string(job.rep), "--quiet"};
  for (const std::string& s : o.overrides) {
    args.push_back("--set");
    args.push_back(s);
  }
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, o.executable.c_str(), nullptr, nullptr, argv.data(), environ) != 0) {
    throw std::runtime_error("cannot start " + o.executable);
  }
  return pid;
}

}  // namespace

int RunBatch(const BatchOptions& o) {
  // validate every scenario before anything runs
  std::vector<Job> jobs;
  for (const std::string& path : o.scenarios) {
    const Scenario s = LoadScenario(path, o.overrides);
    for (int r = 0; r < o.reps; ++r) jobs.push_back(Job{path, s.directory_name(), r});
  }

  const auto start = std::chrono::steady_clock::now();
  std::map<pid_t, Job> running;
  size_t next = 0, done = 0, failed = 0;
  while (done < jobs.size()) {
    while (running.size() < static_cast<size_t>(std::max(1, o.jobs)) && next < jobs.size()) {
      running[Spawn(o, jobs[next])] = jobs[next];
      ++next;
    }
    int status = 0;
    const pid_t pid = ::wait(&status);
    if (pid < 0) break;
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    ++done;
    if (!ok) ++failed;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "[%zu/%zu] %s rep_%02d %s  (%.1f s elapsed)\n", done, jobs.size(),
                 it->second.label.c_str(), it->second.rep,
                 ok ? "ok" : (WIFEXITED(status) ? "FAILED" : "CRASHED"), elapsed);
    running.erase(it);
  }
  const std::string summary = WriteBatchSummary(o.out_dir);
  std::fprintf(stderr, "%zu runs, %zu failed; summary: %s\n", jobs.size(), failed, summary.c_str());
  return failed == 0 ? 0 : 3;
}

std::string WriteBatchSummary(const std::string& out_dir) {
  // gather every rep's summary.json per case
  std::map<std::string, std::vector<nlohmann::json>> cases;
  if (!fs::is_directory(out_dir)) throw std::runtime_error(out_dir + ": no such results directory");
  for (const auto& c : fs::directory_iterator(out_dir)) {
    if (!c.is_directory() || c.path().filename().string().rfind("case_", 0) != 0) continue;
    for (const auto& r : fs::directory_iterator(c.path())) {
      const fs::path file = r.path() / "summary.json";
      if (r.path().filename().string().rfind("rep_", 0) == 0 && fs::exists(file)) {
        cases[c.path().filename().string()].push_back(ReadJson(file.string()));
      }
    }
  }

  // numeric top-level figures, in a stable order
  std::set<std::string> figures;
  for (const auto& [name, reps] : cases) {
    for (const auto& j : reps) {
      for (const auto& [key, value] : j.items()) {
        if (value.is_number() && key != "rep" && key != "seed") figures.insert(key);
      }
    }
  }
  std::string csv = "case,reps,failed";
  for (const std::string& f : figures) csv += "," + f + "_mean," + f + "_min," + f + "_max";
  csv += "\n";
  for (const auto& [name, reps] : cases) {
    int failed = 0;
    for (const auto& j : reps) failed += j.value("status", "") != "ok";
    csv += name.substr(5) + "," + std::to_string(reps.size()) + "," + std::to_string(failed);
    for (const std::string& f : figures) {
      double sum = 0.0, lo = INFINITY, hi = -INFINITY;
      int count = 0;
      for (const auto& j : reps) {
        if (!j.contains(f) || !j[f].is_number()) continue;
        const double v = j[f].get<double>();
        sum += v, lo = std::min(lo, v), hi = std::max(hi, v), ++count;
      }
      for (double v : {count ? sum / count : NAN, count ? lo : NAN, count ? hi : NAN}) {
        csv += ',';
        AppendNumber(csv, v);
      }
    }
    csv += "\n";
  }
  const std::string path = (fs::path(out_dir) / "summary.csv").string();
  WriteFileAtomic(path, csv);
  return path;
}

}  // namespace sim
