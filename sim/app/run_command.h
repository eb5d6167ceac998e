// `testbed run` once its command line is read: one run, the line it says and its exit code. A
// batch's runs are this too, each in a process of its own (batch.h).
#pragma once

#include <exception>

#include "sim/experiment/run.h"
#include "sim/experiment/scenario.h"

namespace sim {

struct RunCommand {
  RunOptions options;
  bool force = false;  // write where the run's folder holds a run of another scenario
  bool quiet = false;  // say nothing of a run that is ok and drew its path
};

// Runs `s` (RunScenario, with `prepared` where given) and says on standard output how it went:
// always, or with `quiet` only where it failed or lost its path. Returns the exit code: 0 ok, 3
// the run failed. Throws on bad input (the scenario, its model, the results folder), nothing run.
int RunOnce(const Scenario& s, const RunCommand& command, const PreparedRun* prepared = nullptr);

// Says the error, each of its lines as "error: ..." on standard error, and returns the exit code
// of bad input, 2.
int SayError(const std::exception& e);

}  // namespace sim
