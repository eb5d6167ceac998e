// What every output file holds: each key of summary.json (beside run_summary.h's kFigures, the
// scalar figures), of its per-push and per-contact records, each column of timeseries.csv,
// summary.csv and sweep.csv, with its unit and meaning. `testbed keys` prints these tables and the
// README's "Output files, key by key" is that output; tests hold the files' keys to them.
#pragma once

#include <string>
#include <vector>

namespace sim {

struct KeyInfo {
  const char* key;  // a pattern for repeated columns: "q<j>" (one per joint), "scale<l>" (level)
  const char* unit;
  const char* meaning;
};

// summary.json's keys other than the figures, in the order written
extern const std::vector<KeyInfo> kSummaryKeys;
// each entry of summary.json's `pushes`, and of `contacts` (the hands, sim/plant/hands.h)
extern const std::vector<KeyInfo> kPushKeys;
extern const std::vector<KeyInfo> kContactKeys;
// timeseries.csv's columns in their order (q_ref<j> only in a run with pushes or hands,
// hand_force<h> and hand_depth<h> only in a run with hands)
extern const std::vector<KeyInfo> kTimeseriesColumns;
// summary.csv's and sweep.csv's columns; "<figure>" stands for each number of summary.json
extern const std::vector<KeyInfo> kSummaryCsvColumns;
extern const std::vector<KeyInfo> kSweepCsvColumns;

// a pattern's columns for n joints and `levels` task levels ("q<j>" -> q1..qn)
std::vector<std::string> ExpandColumns(const std::vector<KeyInfo>& table, int n, int levels,
                                       int hands = 0);

// every table above and kFigures, as Markdown
std::string OutputKeysMarkdown();

}  // namespace sim
