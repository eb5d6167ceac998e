// One rollout: the scenario's controller against the simulated robot, period by period, each
// period shown to the sinks (the trace, the frames) before the command is applied.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "controller/controller.h"
#include "sim/experiment/scenario.h"
#include "sim/experiment/trace.h"
#include "sim/plant/simulated_robot.h"
#include "sim/render/ink.h"
#include "sim/render/renderer.h"

namespace sim {

struct StepView {
  int k;  // period index
  const controller::Measurement& measurement;
  const controller::Command& command;
  const controller::Controller& controller;
  const SimulatedRobot& plant;
};

class RolloutSink {
 public:
  virtual ~RolloutSink() = default;
  virtual void OnStep(const StepView& step) = 0;
  virtual void OnEnd(const controller::Controller&, const SimulatedRobot&) {}
};

// The simulated robot a scenario describes: the plant's own model (plant.urdf, changed as the
// scenario's `plant:` section says), its compiled scene, and the robot's own model (robot.urdf,
// the one the controller reads) that its servo's feedforward uses.
struct Plant {
  PlantModel model;
  ModelPtr scene;
  ModelPtr own;
  double board_top_z = 0.0;  // the board's surface in the scene
};

// The plant's model; throws ScenarioError when its joints are not the controller's chain.
PlantModel PlantModelFor(const Scenario& s, const controller::RobotModel& robot);
// `scene`: SceneFor(s, robot) (run.h), perhaps with a larger offscreen buffer
Plant BuildPlant(const Scenario& s, const controller::RobotModel& robot, const SceneParams& scene);
// the scene's contacts made the hands' and the pen's springs (soft_contact.h), as BuildPlant does
void CalibrateContacts(const Scenario& s, const SceneParams& scene, mjModel* m);

// A rollout under way: the scenario's controller against its simulated robot, period by period,
// each period shown to the sinks before its command is applied.
class Rollout {
 public:
  // Throws controller::ParameterError for a push on a body the scene lacks.
  Rollout(const Scenario& s, const controller::RobotModel& robot, const Plant& plant,
          std::vector<PushSpec> pushes, std::vector<HandSpec> hands, uint64_t seed);

  // Runs the periods before `end` (at most the scenario's), or to the first failure.
  void RunTo(int end, const std::vector<RolloutSink*>& sinks);
  // The end, shown to the sinks.
  void Finish(const std::vector<RolloutSink*>& sinks) const;

  // The same rollout from now on without its pushes and hands: a copy of the controller and of
  // the plant (its state, its noise's generator). Up to the first period a push or hand acts in
  // (FirstActingPeriod), the push-free run of the same seed is this run: forked there, it is
  // that run without simulating its first part again.
  Rollout PushFree() const;

  int period() const { return k_; }  // the next period to run
  int periods() const { return steps_; }
  // "ok", or why the plant had to stop
  const std::string& status() const { return status_; }

 private:
  Rollout(const Rollout& other, SimulatedRobot plant);

  int steps_;
  SimulatedRobot plant_;
  controller::Controller controller_;
  controller::Measurement measurement_;
  int k_ = 0;
  std::string status_ = "ok";
};

// The first control period in which a push or hand may act (their earliest start, one period
// early for rounding); the number of periods when there are none.
int FirstActingPeriod(const Scenario& s, const std::vector<PushSpec>& pushes,
                      const std::vector<HandSpec>& hands);

// A whole rollout; returns its status ("ok", or why the plant had to stop). Throws
// controller::ParameterError for a push on a body the scene lacks.
std::string RunRollout(const Scenario& s, const controller::RobotModel& robot, const Plant& plant,
                       const std::vector<PushSpec>& pushes, const std::vector<HandSpec>& hands,
                       uint64_t seed, const std::vector<RolloutSink*>& sinks);

// The ink a run leaves: within 1 mm of the board at the tip's start, or where the tip presses
// the board when the pen touches it (`board.contact`).
InkTrail RunInk(const Scenario& s, double board_top_z, double spacing);

// The time series, the push projectors and the counts the figures need.
class TraceSink : public RolloutSink {
 public:
  TraceSink(const Scenario& s, int n);
  void OnStep(const StepView& step) override;
  void OnEnd(const controller::Controller& controller, const SimulatedRobot& plant) override;

  Trace trace;
  std::vector<Eigen::MatrixXd>
      push_projectors;  // the compliance level's projector at each push's end
  LimitMonitor monitor;
  // the hands' contacts, at the end; a press under a compliance law with the law's prediction
  // (hold_prediction.h), from kappa = j^T P j when the hand starts
  std::vector<ContactRecord> contacts;
  int acceleration_limited_periods = 0, acceleration_overridden_periods = 0;

 private:
  Eigen::VectorXd law_prev_, law_change_, law_step_;  // (law_step_ = P law_change_: no allocation)
  Eigen::VectorXd direction_,
      projected_;                 // a hand's joint-space direction as it starts, P times it
  std::vector<bool> push_ended_;  // whose projector push_projectors holds
  std::optional<controller::ComplianceParams> compliance_;
  double observer_gain_per_s_ = 0.0, duration_s_ = 0.0;
  std::vector<double> kappa_;  // per hand, once it has started (NaN before)
};

// Frames at the state just measured, with the ink so far and the pushes' arrows.
// The frames' caption of a scenario: ("law", "Maxwell: Md 2, Cd 60, Kd 100") (or "none: the arm
// stiff"), ("levels", "tip position > joint 1 wag > Maxwell").
std::vector<std::pair<std::string, std::string>> FrameCaption(const Scenario& s);

// The reference's path over [0, duration] every `spacing` metres of its length, for frames.
std::vector<Eigen::Vector3d> SampledPath(const controller::Trajectory& reference, double duration,
                                         double spacing);

class FrameSink : public RolloutSink {
 public:
  FrameSink(FrameRenderer* renderer, InkTrail ink, double fps)
      : renderer_(renderer), ink_(std::move(ink)), fps_(fps) {}
  void OnStep(const StepView& step) override;
  double render_seconds() const { return render_seconds_; }  // wall time spent rendering

 private:
  FrameRenderer* renderer_;
  InkTrail ink_;
  double fps_;
  int next_frame_ = 0;
  double render_seconds_ = 0.0;
};

}  // namespace sim
