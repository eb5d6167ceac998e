#include "sim/files/atomic.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace fs = std::filesystem;

namespace sim {
namespace {

constexpr const char* kStaging = ".tmp-";
constexpr const char* kRetired = ".old-";

// .<name><tag><pid> beside `target`
fs::path HiddenSibling(const fs::path& target, const char* tag) {
  std::string name = ".";  // (appended piece by piece: GCC 12 warns of "." + ... falsely)
  name += target.filename().string();
  name += tag;
  name += std::to_string(::getpid());
  return target.parent_path() / name;
}

}  // namespace

fs::path StagingPath(const fs::path& target) { return HiddenSibling(target, kStaging); }

bool LeftByAGoneProcess(const std::string& name) {
  if (name.empty() || name[0] != '.') return false;
  for (const char* tag : {kStaging, kRetired}) {
    const size_t at = name.rfind(tag);
    if (at == std::string::npos) continue;
    char* end = nullptr;
    const long pid = std::strtol(name.c_str() + at + std::strlen(tag), &end, 10);
    return pid > 0 && *end == '\0' && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
  }
  return false;
}

void CreateOutputDirectory(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    throw std::runtime_error(dir.string() +
                             ": cannot create the output directory: " + ec.message());
}

std::string BeginAtomicDirectory(const std::string& final_dir) {
  const fs::path target(final_dir);
  CreateOutputDirectory(target.parent_path());
  std::error_code ec;
  const fs::path staging = StagingPath(target);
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
  const std::string tmp = path + kStaging + std::to_string(::getpid());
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

}  // namespace sim
