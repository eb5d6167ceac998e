// Every figure of a run (SPEC section 7), computed from its trace in memory, and the statistics of
// a figure over repetitions. The figures' keys, units and meanings are run_summary.h's kFigures.
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "controller/trajectory.h"
#include "sim/experiment/run_summary.h"
#include "sim/experiment/trace.h"
#include "sim/plant/pushes.h"

namespace sim {

// The tracking error |p(q) - p_d| and the drawn path's deviation from the reference; the main
// task's smallest scale factor.
void TrackingFigures(const Trace& trace, const controller::Trajectory& reference, RunFigures* out);

// The observer's error over the whole run.
void ObserverFigures(const Trace& trace, RunFigures* out);

// The pen on the board (board.contact): contact share, lift-offs, mean normal force, from the
// true tip against the surface at top_z (k: the tip's stiffness).
void BoardFigures(const Trace& tr, double top_z, double k, RunFigures* out);
// a run without the board's contact: its figures none (NaN, null in summary.json), not 0
void NoBoardFigures(RunFigures* out);

// The hands' contacts as run figures: the largest peak, end-of-hold force and peak over its limit
// (none, NaN, without hands).
void ContactFigures(const std::vector<ContactRecord>& contacts, RunFigures* out);

// Per push. `reference` is the same run without pushes (may be null: the figures against it, its
// displacements and responses, are then none, NaN in `out`), `projectors[k]` the compliance
// level's null-space projector at the end of push k, and `Cd` the compliance law's damping (empty
// without a compliance level). `pushes` in time order: a push's settling runs until the next
// that starts after it has ended. Fills the max_* figures of `out`.
std::vector<PushRecord> PushFigures(const Trace& trace, const Trace* reference,
                                    const std::vector<PushSpec>& pushes,
                                    const std::vector<Eigen::MatrixXd>& projectors,
                                    const Eigen::VectorXd& Cd, RunFigures* out);

// A figure's statistic over runs: mean, min, max; none if no run has it.
struct Spread {
  int count = 0;
  double mean = 0.0, min = 0.0, max = 0.0;
  double Get(const std::string& statistic) const;  // "mean", "min" or "max"
};
Spread SpreadOf(const std::vector<const RunSummary*>& runs, const std::string& key);

}  // namespace sim
