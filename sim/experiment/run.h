// One run: one scenario, one repetition (seed), one output directory, no shared state.
//
// The run and, when it has pushes, the same run without them (same seed, same noise: the
// displacement figures' reference); every figure (figures.h) into a typed summary
// (run_summary.h); the files written all or nothing (results.h): timeseries.csv, whiteboard.png,
// scenario.yaml, summary.json.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "controller/robot_model.h"
#include "sim/experiment/run_summary.h"
#include "sim/experiment/scenario.h"
#include "sim/experiment/trace.h"
#include "sim/plant/scene.h"
#include "sim/render/renderer.h"

namespace sim {

struct RunOptions {
  std::string out_dir = "results";  // results go to <out_dir>/case_<case>/rep_<rep>/
  int rep = 0;                      // repetition: seed = scenario seed + rep, pushes jittered
  bool write = true;                // write the run's files
  bool write_timeseries = true;     // ... and among them the time series (sweeps may skip it)
  TimeseriesFormat timeseries_format = TimeseriesFormat::kCsv;  // timeseries.csv or .npy
  // for pushes or hands, also the same run without them (false: the figures against it, the
  // displacements and response times, are left out; every other figure is the same)
  bool push_free = true;
  RenderOptions render;  // frames of the run (off by default)
};

struct RunResult {
  RunSummary summary;
  std::string status;  // "ok", or why the run failed
  std::string directory;
  bool ok() const { return status == "ok"; }
};

// The scene a run of `s` simulates: its physics step, and the whiteboard under the reference at
// the pen tip's start height.
SceneParams SceneFor(const Scenario& s, const controller::RobotModel& robot);
// the plant's scene as MJCF text, its contacts as a run calibrates them (`testbed scene`)
std::string SceneXml(const Scenario& s, const controller::RobotModel& robot);

// Pushes of repetition `rep`: start times, magnitudes and directions jittered from the seed.
std::vector<PushSpec> JitteredPushes(const Scenario& s, uint64_t seed);

// The pushes of `s` that start at or after the run's end, and so never act, as a note for the
// user ("pushes.2 and pushes.3 start at or after the run's end ..."); "" where none does.
std::string PushesAfterTheEnd(const Scenario& s);

// What a run of a scenario needs before it simulates: the robot as the controller sees it, the
// tip's start, the reference and the simulated plant (its compiled model). It depends on the
// scenario and on whether, and how large, frames are drawn; not on the repetition. A batch builds
// it once for a scenario's repetitions and each run it starts uses it (batch.h).
struct PreparedRun;

// Builds it. Throws what RunScenario would throw on its configuration (a model that does not
// load, a path the arm cannot reach, a push on a body the scene lacks) without simulating.
std::shared_ptr<const PreparedRun> PrepareRun(const Scenario& s, const RenderOptions& render = {});

// The same, the preparation dropped.
void CheckScenario(const Scenario& s);

// Runs a scenario headless. Throws on configuration errors (bad model, bad scenario) before
// anything is simulated or written; a run that fails while simulating returns its status.
// `prepared`: PrepareRun's of the same scenario, used where it was built for the run's frames (or
// their absence); otherwise the run prepares its own. The run is the same either way.
RunResult RunScenario(const Scenario& s, const RunOptions& options,
                      const PreparedRun* prepared = nullptr);

}  // namespace sim
