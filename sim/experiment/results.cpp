#include "sim/experiment/results.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "sim/files/atomic.h"

namespace fs = std::filesystem;

namespace sim {

std::string CaseDirectoryName(const std::string& case_name) { return "case_" + case_name; }

std::string RepDirectoryName(int rep) {
  char name[16];
  std::snprintf(name, sizeof(name), "rep_%02d", rep);
  return name;
}

std::string PointDirectoryName(size_t point) {
  char name[32];
  std::snprintf(name, sizeof(name), "point_%03zu", point);
  return name;
}

fs::path RunDirectory(const fs::path& out, const std::string& case_name, int rep) {
  return out / CaseDirectoryName(case_name) / RepDirectoryName(rep);
}

fs::path RenderDirectory(const fs::path& renders, const std::string& case_name, int rep) {
  const fs::path dir = renders / CaseDirectoryName(case_name);
  return rep > 0 ? dir / RepDirectoryName(rep) : dir;
}

std::vector<RunLocation> FindRuns(const fs::path& dir) {
  std::vector<RunLocation> runs;
  std::error_code ec;
  for (const auto& c : fs::directory_iterator(dir, ec)) {
    const std::string name = c.path().filename().string();
    if (!c.is_directory() || name.rfind("case_", 0) != 0) continue;
    for (const auto& r : fs::directory_iterator(c.path())) {
      const std::string rep = r.path().filename().string();
      // (only a name the runs are given: a copy beside a run, rep_00_old, is none)
      const std::string digits = rep.substr(std::min<size_t>(rep.size(), 4));
      if (!r.is_directory() || rep.rfind("rep_", 0) != 0 || digits.empty() || digits.size() > 9 ||
          digits.find_first_not_of("0123456789") != std::string::npos ||
          RepDirectoryName(std::stoi(digits)) != rep) {
        continue;
      }
      runs.push_back({name.substr(5), std::stoi(digits), r.path()});
    }
  }
  std::sort(runs.begin(), runs.end(),
            [](const RunLocation& a, const RunLocation& b) { return a.dir < b.dir; });
  return runs;
}

bool IsSweepResults(const fs::path& dir) { return fs::exists(dir / "sweep.yaml"); }

void RemoveStagingDirectories(const fs::path& dir) {
  if (!fs::is_directory(dir)) return;
  // (a live process's staging is still being written: another batch's)
  std::vector<fs::path> staged;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (e.is_directory() && name.rfind(".rep_", 0) == 0 && LeftByAGoneProcess(name))
      staged.push_back(e.path());
  }
  for (const fs::path& p : staged) {
    std::error_code ec;
    fs::remove_all(p, ec);
  }
}

void AppendNumber(std::string& out, double v) {
  char buf[32];
  if (!std::isfinite(v)) {
    out += std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
    return;
  }
  const auto result = std::to_chars(buf, buf + sizeof(buf), v);
  out.append(buf, result.ptr);
}

}  // namespace sim
