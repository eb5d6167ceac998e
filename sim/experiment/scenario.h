// A scenario: everything one run needs, as its YAML file says it (format: README, "Scenarios").
// Each section of the file is one struct here, and each struct is the one that its code uses:
// `tasks:` are controller::TaskParams, `controller:` is controller::ControllerParams, `circle:`
// (or `lemniscate:`) the controller's reference, `robot.servo` and `simulation.noise` the plant's
// settings, `pushes:` the plant's pushes. Each struct validates itself; the reader
// (scenario_reader.h) adds the file, the line and the key to its message.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Dense>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "controller/controller.h"
#include "sim/plant/simulated_robot.h"

namespace sim {

class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RobotSection {
  std::string urdf;  // resolved path (relative paths are relative to the scenario file)
  std::string tool_link = "pen_tip";
  Eigen::VectorXd start_q;  // rad (start_q_deg)
  ServoParams servo;
};

struct SimulationSection {
  double duration_s = 17.3;
  double control_period_s = 0.002;
  double physics_timestep_s = 0.0005;
  uint64_t seed = 1;
  // the tracking verdict's bound: a run whose RMS circle error passes it did not draw its path
  double max_circle_error_m = 0.001;
  NoiseParams noise;
  void Validate() const;  // throws controller::ParameterError naming the key
};

// Repetition k runs with seed + k, its pushes jittered within these bounds.
struct JitterParams {
  double time_s = 0.10;              // push start times: uniform +/- this
  double amplitude_fraction = 0.10;  // push force magnitudes: uniform factor 1 +/- this
  double direction_deg = 10.0;       // push directions: rotated about z by uniform +/- this
  void Validate() const;
};

struct Scenario {
  std::string file;       // the scenario file as given
  std::string case_name;  // e.g. "I"; results go to <out>/case_<case_name>/
  std::string description;

  RobotSection robot;
  SimulationSection simulation;
  InterfaceParams interface;  // `interface`: latency, the servo's feedforward, elastic joints
  ModelMismatch plant;        // `plant`: how the simulated robot differs from robot.urdf
  BoardContactParams board;   // `board`: the pen touching the board
  controller::ReferenceParams reference;  // `circle:` (the default) or `lemniscate:`
  controller::ControllerParams controller;
  std::vector<controller::TaskParams> tasks;  // priority order, highest first
  std::vector<PushSpec> pushes;
  std::vector<HandSpec> hands;  // `hands:` (sim/plant/hands.h)
  JitterParams jitter;          // `repetitions.jitter`

  YAML::Node resolved;                  // every value, defaults included
  std::map<std::string, int> lines;     // key path -> line in the file (1-based), for messages
  std::vector<std::string> overridden;  // "<origin>\t<key>" of each --set or profile, for them

  // "file:line: 'key': what", for a check made after reading (the key's line when known)
  [[noreturn]] void Fail(const std::string& key, const std::string& what) const;
  PlantSettings plant_settings() const {
    return {simulation.control_period_s, robot.servo, simulation.noise, interface, board};
  }
};

}  // namespace sim
