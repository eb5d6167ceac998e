// What of a run's scenario is the robot and its surroundings (its set-up) and what is the
// experiment done on them. The gate compares a batch's set-up with its baseline's; the report
// gives the paper's figures beside a case only where its runs are the paper's experiment.
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <string>

namespace sim {

// A scenario's values: keys dotted as in --set, each value as YAML flow text, a URDF by its file
// name (clones differ in their paths).
using ScenarioValues = std::map<std::string, std::string>;

// The robot and its surroundings, not the experiment on them (the start, the tasks, the path, the
// pushes and hands, the seed, the length, the error bound): the robot and its servo, the
// interface, the plant, the board, the periods and the noise. A profile changes these.
ScenarioValues SetUpOf(const YAML::Node& scenario);

// The experiment: the robot's model and what is done with it (the start, the controller and its
// tasks, the path, the pushes and hands, the length), not its set-up otherwise (above) nor what
// leaves the experiment the same (the case's name and description, the seed, the repetitions'
// jitter, the error bound that stops a run).
ScenarioValues ExperimentOf(const YAML::Node& scenario);

}  // namespace sim
