// Batches: every scenario x repetition (x sweep point) as a process of its own, N at a time, then
// the tables. Each run is its `testbed run` command line's run: forked from the batch, which reads
// the scenario and builds its model once for all its repetitions, or, alone of its scenario,
// started as that command line.
//
// A run is a self-contained unit (one scenario, one seed, one output directory), so the same
// command lines can be run by any engine: `--emit-jobs FILE` writes them, one per line, instead
// of running them (GNU parallel, a Slurm job array; README), and `testbed summary DIR` then
// writes the tables of whatever finished.
//
// Layout: <out>/case_<case>/rep_<k>/ for a batch; for a sweep, <out>/point_<p>/case_<case>/rep_<k>/
// with <out>/sweep.yaml naming each point's parameter values.
// Tables: <out>/summary.csv (one row per case: mean, min and max over the repetitions of every
// figure; for a sweep one row per point and case), and for a sweep <out>/sweep.csv (tidy: one row
// per point and repetition, one column per parameter and per figure).
#pragma once

#include <string>
#include <vector>

#include "sim/app/sweep.h"
#include "sim/app/tables.h"
#include "sim/experiment/scenario.h"
#include "sim/experiment/trace.h"
#include "sim/render/renderer.h"

namespace sim {

struct BatchOptions {
  std::vector<std::string> scenarios;
  int reps = 10;
  int jobs = 1;
  std::string out_dir = "results";
  std::vector<std::string> overrides;    // --set, passed to every run
  std::vector<SweepParameter> sweep;     // the grid is their product
  std::string emit_jobs;                 // if set: write the command lines here, run nothing
  std::vector<std::string> render_args;  // if set: `testbed run` rendering options, for rep 0
  RenderOptions render;                  // ... as the runs read them (their folder absolute)
  bool render_all = false;               // ... or for every repetition
  std::string render_dir;  // where the runs' frames go: made once every job is checked, before
                           // any runs (a folder that cannot be made stops the batch, not each run)
  bool resume = false;     // skip the runs already finished with the same resolved scenario
  std::string reuse;       // copy the runs that this folder holds in the same place, finished as
                           // these would finish (the same resolved scenario), instead of running
  bool force = false;      // run even where out_dir holds runs this batch would mix with
  bool timeseries = true;  // false: the runs write no time series (--no-timeseries)
  bool push_free = true;   // false: the runs skip their push-free twin (--no-push-free)
  TimeseriesFormat timeseries_format = TimeseriesFormat::kCsv;  // --timeseries-format
  std::string executable;                                       // path of the testbed binary
};

// The most runs a batch takes (scenarios x repetitions x sweep points): 100 000 runs of the
// paper's length are about two hours of both cores here, and their jobs some 400 MB to hold.
constexpr int kMaxBatchRuns = 100000;

// Returns the process exit code: 0 if every run is ok, 3 if some failed, 130 if SIGINT stopped
// it (the runs under way are stopped, the tables of what finished are written).
int RunBatch(const BatchOptions& options);

// Throws std::runtime_error when out_dir already holds, where this run would write, a run of
// another scenario (its recorded scenario.yaml differs): a run never silently replaces it.
void RefuseOtherScenario(const Scenario& s, const std::string& out_dir, int rep);

}  // namespace sim
