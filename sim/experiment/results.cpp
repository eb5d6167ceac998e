#include "sim/experiment/results.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace fs = std::filesystem;

namespace sim {
namespace {

// .<name><tag><pid> beside `target`: a staging or retired directory of this process
fs::path HiddenSibling(const fs::path& target, const char* tag) {
  std::string name = ".";
  name += target.filename().string();
  name += tag;
  name += std::to_string(::getpid());
  return target.parent_path() / name;
}

constexpr const char* kStaging = ".tmp-";
constexpr const char* kRetired = ".old-";

}  // namespace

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
      if (!r.is_directory() || rep.rfind("rep_", 0) != 0 || rep.size() < 5) continue;
      runs.push_back({name.substr(5), std::atoi(rep.c_str() + 4), r.path()});
    }
  }
  std::sort(runs.begin(), runs.end(),
            [](const RunLocation& a, const RunLocation& b) { return a.dir < b.dir; });
  return runs;
}

void RemoveStagingDirectories(const fs::path& dir) {
  if (!fs::is_directory(dir)) return;
  // a staging directory's name ends in the pid of the process writing it: one whose process is
  // gone was left by a run that died; a live one's is still being written (another batch)
  auto left = [](const std::string& name) {
    for (const char* tag : {kStaging, kRetired}) {
      const size_t at = name.rfind(tag);
      if (at == std::string::npos) continue;
      const long pid = std::strtol(name.c_str() + at + std::strlen(tag), nullptr, 10);
      return pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
    }
    return false;
  };
  std::vector<fs::path> staged;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (e.is_directory() && name.rfind(".rep_", 0) == 0 && left(name)) staged.push_back(e.path());
  }
  for (const fs::path& p : staged) {
    std::error_code ec;
    fs::remove_all(p, ec);
  }
}

std::string BeginAtomicDirectory(const std::string& final_dir) {
  const fs::path target(final_dir);
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  if (ec) {
    throw std::runtime_error(target.parent_path().string() +
                             ": cannot create the output directory: " + ec.message());
  }
  const fs::path staging = HiddenSibling(target, kStaging);
  fs::remove_all(staging, ec);
  fs::create_directory(staging, ec);
  if (ec) throw std::runtime_error(staging.string() + ": cannot create: " + ec.message());
  return staging.string();
}

void CommitAtomicDirectory(const std::string& staging_dir, const std::string& final_dir) {
  std::error_code ec;
  const fs::path target(final_dir);
  if (fs::exists(target)) {
    const fs::path old = HiddenSibling(target, kRetired);
    fs::remove_all(old, ec);
    fs::rename(target, old, ec);
    if (ec) throw std::runtime_error(final_dir + ": cannot replace: " + ec.message());
    fs::rename(staging_dir, target, ec);
    fs::remove_all(old);
  } else {
    fs::rename(staging_dir, target, ec);
  }
  if (ec)
    throw std::runtime_error(final_dir + ": cannot move the results into place: " + ec.message());
}

void AbandonAtomicDirectory(const std::string& staging_dir) {
  std::error_code ec;
  fs::remove_all(staging_dir, ec);
}

void WriteFileAtomic(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  std::error_code ec;
  try {
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) throw std::runtime_error(path + ": cannot write");
      write(out);
      out.flush();
      if (!out) throw std::runtime_error(path + ": write failed");
    }
    fs::rename(tmp, path, ec);
    if (ec) throw std::runtime_error(path + ": cannot move into place: " + ec.message());
  } catch (...) {
    fs::remove_all(tmp, ec);  // nothing half-written left beside it
    throw;
  }
}

void WriteFileAtomic(const std::string& path, const std::string& contents) {
  WriteFileAtomic(path, [&](std::ostream& out) {
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
  });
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
