// The report of a results directory: figures and a table of every case beside the paper.
//
// testbed report DIR writes DIR/summary.csv (again, from what is there), the whiteboards of all
// cases side by side (DIR/figures/whiteboard_cases.png), the plots (tools/figures.py, with
// python3-matplotlib; with the frames' folder also a contact sheet per case), and DIR/report.md,
// which embeds them and says what each shows.
#pragma once

#include <string>

namespace sim {

// Returns the path of report.md. Throws std::runtime_error on a missing directory or a failed
// plotting step.
std::string WriteReport(const std::string& results_dir, const std::string& renders_dir);

}  // namespace sim
