// Where the testbed finds what it reads beside its binary: the report's template and plotting
// script, in the checkout it was built from. Set by the build in a source of their own
// (sim/app/source_paths.cpp), so that no other compile depends on where the checkout is.
#pragma once

namespace sim {

extern const char kToolsDir[];        // tools/, absolute
extern const char kReportTemplate[];  // sim/app/report_template.yaml, absolute
extern const char kScenariosDir[];    // scenarios/, absolute: the paper's cases

}  // namespace sim
