// A scenario: everything one run needs, read from a YAML file (format: README, "Scenarios").
//
// Reading is strict: an unknown key (with a "did you mean"), a missing required key, a wrong type
// or a value out of range is a ScenarioError that names the file, the line and the key path, and
// says what was expected. `--set key.path=value` overrides are applied to the YAML tree first, so
// they pass through the same checks. The fully resolved scenario (defaults included) is kept as
// YAML so a run's output records exactly what ran.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Dense>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "controller/controller.h"

namespace sim {

class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PushSpec {
  double start_s = 0.0;
  double duration_s = 0.45;
  std::string body;                                  // MuJoCo body = URDF link name
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();  // point of application, body frame
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();  // peak force, world frame
  std::string profile = "half_sine";                 // half_sine | constant
};

struct NoiseSpec {
  double q_std_rad = 2e-6;      // joint position noise (std), rad
  double q_quantum_rad = 1e-6;  // encoder resolution, rad (0: none)
  double qd_std_rad_s = 1e-4;   // joint velocity noise, rad/s
  double tau_std_nm = 0.05;     // joint torque sensor noise, N m
  double tau_quantum_nm = 0.01; // torque sensor resolution, N m (0: none)
};

struct JitterSpec {
  double time_s = 0.10;             // push start times: uniform +/- this
  double amplitude_fraction = 0.10; // push force magnitudes: uniform factor 1 +/- this
  double direction_deg = 10.0;      // push directions: rotated about z by uniform +/- this
};

struct Scenario {
  std::string file;         // the scenario file as given
  std::string case_name;    // e.g. "I"; results go to <out>/case_<case_name>/
  std::string description;

  std::string urdf;         // resolved path
  std::string tool_link;
  Eigen::VectorXd q0;       // start configuration, rad
  Eigen::VectorXd servo_kp;  // N m/rad
  Eigen::VectorXd servo_kd;  // N m s/rad

  double duration_s = 17.3;
  double physics_timestep_s = 0.0005;
  uint64_t seed = 1;
  NoiseSpec noise;
  controller::ControllerParams controller;
  std::vector<PushSpec> pushes;
  JitterSpec jitter;

  YAML::Node resolved;  // every value, defaults included

  std::string directory_name() const { return "case_" + case_name; }
  double control_period_s() const { return controller.period_s; }
};

// Reads and validates a scenario. `overrides` are "key.path=value" strings (value in YAML).
Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides = {});
// The same from text; `path` names it in messages and anchors relative model paths.
Scenario ParseScenario(const std::string& text, const std::string& path,
                       const std::vector<std::string>& overrides = {});

// Checks what needs the robot model: joint count, start configuration within the ranges.
void ValidateAgainstRobot(const Scenario& s, const controller::RobotModel& robot);

}  // namespace sim
