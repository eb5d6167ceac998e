// The regression gate: a batch's figures against a committed baseline.
//
// The baseline (YAML, see tests/regression/baseline.yaml) lists per case the figures to watch:
//   mean: the mean over the repetitions, with the standard deviation over the repetitions it was
//         measured from and a tolerance derived from it; worse when |mean - value| > tolerance,
//         so the verdict does not depend on how many repetitions ran;
//   each: a bound every run must keep; worse when a run's figure > value + tolerance.
// Every case also requires all its runs to have status ok. The check prints a table of every
// figure, writes a JUnit XML file (one test case per case) and returns the exit code: 0 when no
// figure is worse than its tolerance, 1 when some is. Malformed input (no such directory, a case
// of the baseline missing from the results, an unreadable summary.json or baseline) and runs that
// are not comparable with the baseline (another length, another robot set-up than it records)
// throw GateError, with a message naming the file.
#pragma once

#include <stdexcept>
#include <string>

namespace sim {

class GateError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct GateOptions {
  std::string results_dir;
  std::string baseline;
  std::string junit;       // default: <results_dir>/junit.xml
  bool update = false;     // rewrite the baseline from the results (values, spreads, tolerances)
  bool new_setup = false;  // an update may replace the baseline's set-up with the runs'
};

int CheckRegression(const GateOptions& options, std::string* report);

}  // namespace sim
