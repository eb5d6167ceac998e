#include "sim/app/run_command.h"

#include <cstdio>
#include <sstream>
#include <string>

#include "sim/app/batch.h"
#include "sim/experiment/results.h"

namespace sim {

int RunOnce(const Scenario& s, const RunCommand& command, const PreparedRun* prepared) {
  const RunOptions& options = command.options;
  if (!command.force) RefuseOtherScenario(s, options.out_dir, options.rep);
  if (const std::string note = PushesAfterTheEnd(s); !note.empty())
    std::fprintf(stderr, "note: %s: %s\n", s.file.c_str(), note.c_str());
  const RunResult r = RunScenario(s, options, prepared);
  if (!command.quiet || !r.ok() || !r.summary.tracked()) {
    std::printf("%s rep_%02d: %s%s  circle error rms %.3g m, max %.3g m  -> %s\n",
                CaseDirectoryName(s.case_name).c_str(), options.rep, r.status.c_str(),
                r.summary.tracked() || !r.ok() ? "" : (", " + r.summary.tracking).c_str(),
                r.summary.figures.circle_error_rms_m, r.summary.figures.circle_error_max_m,
                r.directory.c_str());
  }
  return r.ok() ? 0 : 3;
}

int SayError(const std::exception& e) {  // (a scenario's errors, one a line)
  std::istringstream lines(e.what());
  for (std::string line; std::getline(lines, line);)
    std::fprintf(stderr, "error: %s\n", line.c_str());
  return 2;
}

}  // namespace sim
