// The results layout, in one place: <out>/case_<case>/rep_<NN>/ for a run, <out>/point_<NNN>/...
// for a sweep point, renders/case_<case>/[rep_<NN>/] for frames. A run's files are written whole
// (sim/files/atomic.h): into a hidden staging directory beside their destination, renamed into
// place once everything is on disk.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace sim {

std::string CaseDirectoryName(const std::string& case_name);  // case_<case>
std::string RepDirectoryName(int rep);                        // rep_<NN>
std::string PointDirectoryName(size_t point);                 // point_<NNN>
std::filesystem::path RunDirectory(const std::filesystem::path& out, const std::string& case_name,
                                   int rep);
// renders/case_<case>/ for repetition 0, renders/case_<case>/rep_<NN>/ for the others
std::filesystem::path RenderDirectory(const std::filesystem::path& renders,
                                      const std::string& case_name, int rep);

// The run directories under `dir` (case_*/rep_NN, named as a batch names them: a copy beside a
// run, rep_00_old, is none), sorted; with or without their summary.json.
struct RunLocation {
  std::string case_name;
  int rep = 0;
  std::filesystem::path dir;
};
std::vector<RunLocation> FindRuns(const std::filesystem::path& dir);

// Whether `dir` holds a sweep's results (its sweep.yaml: points, not a batch's cases).
bool IsSweepResults(const std::filesystem::path& dir);

// Removes the staging directories that killed runs left under `dir` (LeftByAGoneProcess).
void RemoveStagingDirectories(const std::filesystem::path& dir);

// Shortest text that reads back to the same double.
void AppendNumber(std::string& out, double v);

}  // namespace sim
