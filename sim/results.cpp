#include "sim/results.h"

#include <unistd.h>

#include <charconv>
#include <cmath>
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

}  // namespace

std::string BeginAtomicDirectory(const std::string& final_dir) {
  const fs::path target(final_dir);
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  if (ec) {
    throw std::runtime_error(target.parent_path().string() + ": cannot create the output directory: " +
                             ec.message());
  }
  const fs::path staging = HiddenSibling(target, ".tmp-");
  fs::remove_all(staging, ec);
  fs::create_directory(staging, ec);
  if (ec) throw std::runtime_error(staging.string() + ": cannot create: " + ec.message());
  return staging.string();
}

void CommitAtomicDirectory(const std::string& staging_dir, const std::string& final_dir) {
  std::error_code ec;
  const fs::path target(final_dir);
  if (fs::exists(target)) {
    const fs::path old = HiddenSibling(target, ".old-");
    fs::remove_all(old, ec);
    fs::rename(target, old, ec);
    if (ec) throw std::runtime_error(final_dir + ": cannot replace: " + ec.message());
    fs::rename(staging_dir, target, ec);
    fs::remove_all(old);
  } else {
    fs::rename(staging_dir, target, ec);
  }
  if (ec) throw std::runtime_error(final_dir + ": cannot move the results into place: " + ec.message());
}

void AbandonAtomicDirectory(const std::string& staging_dir) {
  std::error_code ec;
  fs::remove_all(staging_dir, ec);
}

void WriteFileAtomic(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(path + ": cannot write");
    write(out);
    out.flush();
    if (!out) throw std::runtime_error(path + ": write failed");
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw std::runtime_error(path + ": cannot move into place: " + ec.message());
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

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": not valid JSON: " + e.what());
  }
}

}  // namespace sim
