// Batches: every scenario x repetition as a separate `testbed run` process, N at a time, then
// the per-case table summary.csv (mean, min and max over the repetitions of every figure).
#pragma once

#include <string>
#include <vector>

namespace sim {

struct BatchOptions {
  std::vector<std::string> scenarios;
  int reps = 10;
  int jobs = 1;
  std::string out_dir = "results";
  std::vector<std::string> overrides;  // --set, passed to every run
  std::string executable;              // path of the testbed binary
};

// Returns the process exit code: 0 if every run is ok, 3 if some failed.
int RunBatch(const BatchOptions& options);

// summary.csv from <out_dir>/case_*/rep_*/summary.json; returns its path.
std::string WriteBatchSummary(const std::string& out_dir);

}  // namespace sim
