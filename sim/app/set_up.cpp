#include "sim/app/set_up.h"

#include <algorithm>
#include <filesystem>
#include <iterator>

#include "sim/experiment/yaml_reader.h"

namespace sim {
namespace {

constexpr const char* kSetUpSections[] = {"robot", "simulation", "interface", "plant", "board"};
// in those sections, yet the experiment's
constexpr const char* kExperimentKeys[] = {"robot.start_q_deg", "simulation.duration_s"};
// neither: what leaves the experiment the same
constexpr const char* kNeither[] = {"case", "description", "simulation.seed",
                                    "simulation.max_circle_error_m", "repetitions"};
constexpr const char* kRobotModel = "robot.urdf";

template <size_t N>
bool Among(const char* const (&keys)[N], const std::string& key) {
  return std::find(std::begin(keys), std::end(keys), key) != std::end(keys);
}

bool IsSetUp(const std::string& key) {
  const std::string section = key.substr(0, key.find('.'));
  return Among(kSetUpSections, section) && !Among(kExperimentKeys, key);
}

// (lists of maps, the tasks, pushes and hands, item by item where `items`: tasks.1.Kd; the
// set-up's keys are those of the gate's baselines, a list whole)
void Flatten(const YAML::Node& node, const std::string& key, bool items, ScenarioValues* values) {
  if (Among(kNeither, key)) return;
  const std::string prefix = key.empty() ? "" : key + ".";
  if (node.IsMap()) {
    for (const auto& entry : node)
      Flatten(entry.second, prefix + entry.first.Scalar(), items, values);
    return;
  }
  if (items && node.IsSequence() && node.size() > 0 && node[0].IsMap()) {
    for (size_t i = 0; i < node.size(); ++i)
      Flatten(node[i], prefix + std::to_string(i), items, values);
    (*values)[key + " (items)"] = std::to_string(node.size());
    return;
  }
  const bool urdf = key.size() >= 5 && key.compare(key.size() - 5, 5, ".urdf") == 0;
  (*values)[key] = FlowText(
      urdf && node.IsScalar() ? YAML::Node(std::filesystem::path(node.Scalar()).filename().string())
                              : node);
}

}  // namespace

ScenarioValues SetUpOf(const YAML::Node& scenario) {
  ScenarioValues all, setup;
  Flatten(scenario, "", false, &all);
  for (const auto& [key, value] : all) {
    if (IsSetUp(key)) setup[key] = value;
  }
  return setup;
}

ScenarioValues ExperimentOf(const YAML::Node& scenario) {
  ScenarioValues all, experiment;
  Flatten(scenario, "", true, &all);
  for (const auto& [key, value] : all) {
    if (!IsSetUp(key) || key == kRobotModel) experiment[key] = value;
  }
  return experiment;
}

}  // namespace sim
