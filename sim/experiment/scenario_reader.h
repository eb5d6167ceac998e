// Reading a scenario file: strict (yaml_reader.h), each section into the struct its code uses,
// each struct's own Validate() with the file, the line and the key added to its message.
// `--set key.path=value` overrides are applied to the YAML tree first, so they pass through the
// same checks. The robot's URDF is read for its joint count (every per-joint list must have one
// number per joint of it) and its ranges (the start posture must lie inside them).
#pragma once

#include <string>
#include <vector>

#include "sim/experiment/scenario.h"

namespace sim {

// Reads and validates a scenario. `overrides` are "key.path=value" strings (value in YAML).
Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides = {});
// The same from text; `path` names it in messages and anchors relative model paths.
Scenario ParseScenario(const std::string& text, const std::string& path,
                       const std::vector<std::string>& overrides = {});

// The scenario as it runs, every default included: the text of a run's scenario.yaml and of
// `testbed scenario`, itself a valid scenario that reruns the run exactly.
std::string ResolvedText(const Scenario& s);

}  // namespace sim
