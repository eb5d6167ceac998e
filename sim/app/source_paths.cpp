#include "sim/app/source_paths.h"

namespace sim {

const char kToolsDir[] = TESTBED_TOOLS_DIR;
const char kReportTemplate[] = TESTBED_REPORT_TEMPLATE;
const char kScenariosDir[] = TESTBED_SCENARIOS_DIR;

}  // namespace sim
