// The tables of a results directory, from the runs' summary.json files: summary.csv (one row
// per case, or per sweep point and case: mean, min and max over the repetitions of every figure,
// the failed runs and the first failure's status) and, for a sweep, sweep.csv (tidy: one row per
// point, case and repetition).
#pragma once

#include <string>

namespace sim {

// Throws, naming what it is instead, where out_dir is not a results folder that may hold runs: a
// file, no folder, or a case's or a run's folder (named with the results folder that holds it).
void CheckResultsFolder(const std::string& out_dir);

// The tables from the runs found under out_dir (summary.csv, and sweep.csv for a sweep).
// Returns what it wrote: summary.csv's path ("<summary.csv> and <sweep.csv>" for a sweep).
std::string WriteBatchSummary(const std::string& out_dir);

}  // namespace sim
