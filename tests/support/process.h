// Running the testbed as a user does, from tests: a shell command with its output and exit code.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace testing_support {

struct Outcome {
  int code = -1;       // exit code, -1 if the command did not exit normally
  std::string output;  // standard output and error
};

inline Outcome Shell(const std::string& command) {
  Outcome o;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  char buf[4096];
  while (pipe && std::fgets(buf, sizeof(buf), pipe)) o.output += buf;
  const int status = pipe ? ::pclose(pipe) : -1;
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}

inline std::string Slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A path of this test process's own under the temporary directory, "testbed_<pid>_<name>" (the
// name last: a file keeps its extension): two suites running at once (a build and its sanitizer
// build, a mutant's) never share one. Removed when the process ends (each test runs in a
// process of its own), unless TESTBED_KEEP_TEMP is set, to look at what a test wrote.
inline std::filesystem::path TempPath(const std::string& name) {
  struct Registry {
    std::vector<std::filesystem::path> paths;
    ~Registry() {
      if (std::getenv("TESTBED_KEEP_TEMP") != nullptr) return;
      std::error_code ec;
      for (const auto& p : paths) std::filesystem::remove_all(p, ec);
    }
  };
  static Registry registry;
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("testbed_" + std::to_string(::getpid()) + "_" + name);
  registry.paths.push_back(path);
  return path;
}

// a JSON file as a user's script reads it
inline nlohmann::json ReadJson(const std::filesystem::path& path) {
  return nlohmann::json::parse(Slurp(path));
}

// a table the testbed writes (summary.csv), as a script reads its numbers: the header's names in
// order and each row's cells by name (an empty cell is ""; split at every comma: for the
// numeric columns, not a quoted text with a comma in it)
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
};

inline CsvTable ReadCsvTable(const std::filesystem::path& path) {
  auto cells = [](const std::string& line) {
    std::vector<std::string> out;
    size_t from = 0;
    for (size_t comma; (comma = line.find(',', from)) != std::string::npos; from = comma + 1)
      out.push_back(line.substr(from, comma - from));
    out.push_back(line.substr(from));
    return out;
  };
  std::istringstream in(Slurp(path));
  CsvTable table;
  std::string line;
  if (std::getline(in, line)) table.header = cells(line);
  while (std::getline(in, line)) {
    const std::vector<std::string> values = cells(line);
    std::map<std::string, std::string>& row = table.rows.emplace_back();
    for (size_t i = 0; i < table.header.size() && i < values.size(); ++i)
      row[table.header[i]] = values[i];
  }
  return table;
}

}  // namespace testing_support
