#include "sim/experiment/rollout.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "sim/experiment/hold_prediction.h"

namespace sim {

PlantModel PlantModelFor(const Scenario& s, const controller::RobotModel& robot) {
  PlantModel plant = ReadPlantModel(s.plant.urdf, s.robot.tool_link);
  for (int i = 0; i < robot.n; ++i) {
    if (plant.n() != robot.n || plant.joints[i].name != robot.joint_names[i]) {
      throw ScenarioError(s.plant.urdf + ": the plant's joints are not the controller's chain (" +
                          std::to_string(plant.n()) + " joints against " + std::to_string(robot.n) +
                          ")");
    }
  }
  ApplyMismatch(s.plant, &plant);
  return plant;
}

void CalibrateContacts(const Scenario& s, const SceneParams& scene, mjModel* m) {
  if (!scene.hands.empty()) CalibrateHandContacts(m, s.hands);
  if (scene.pen_tip_radius_m > 0.0) CalibrateBoardContact(m, s.board);
}

Plant BuildPlant(const Scenario& s, const controller::RobotModel& robot, const SceneParams& scene) {
  Plant plant;
  plant.model = PlantModelFor(s, robot);
  plant.scene = CompileXml(ComposeSceneXml(plant.model, scene), s.plant.urdf);
  CalibrateContacts(s, scene, plant.scene.get());
  plant.board_top_z = scene.board_center.z();
  if (s.interface.feedforward == Feedforward::kOwnModel) {
    SceneParams own = scene;  // never rendered
    own.drawn = false;
    plant.own = CompileXml(ComposeSceneXml(ReadPlantModel(s.robot.urdf, s.robot.tool_link), own),
                           s.robot.urdf);
  }
  return plant;
}

namespace {

// the scenario's control periods
int Periods(const Scenario& s) {
  return static_cast<int>(std::lround(s.simulation.duration_s / s.simulation.control_period_s));
}

PlantSettings SettingsFor(const Scenario& s, const Plant& plant) {
  PlantSettings settings = s.plant_settings();
  settings.board_top_z = plant.board_top_z;
  return settings;
}

}  // namespace

Rollout::Rollout(const Scenario& s, const controller::RobotModel& robot, const Plant& plant,
                 std::vector<PushSpec> pushes, std::vector<HandSpec> hands, uint64_t seed)
    : steps_(Periods(s)),
      plant_(plant.scene.get(), plant.model, SettingsFor(s, plant), std::move(pushes), seed,
             plant.own.get(), std::move(hands)),
      controller_(robot, s.simulation.control_period_s, s.controller, s.tasks, s.reference),
      measurement_{0.0, Eigen::VectorXd(robot.n), Eigen::VectorXd(robot.n),
                   Eigen::VectorXd(robot.n)} {
  plant_.Reset(s.robot.start_q);
}

void Rollout::RunTo(int end, const std::vector<RolloutSink*>& sinks) {
  end = std::min(end, steps_);
  for (; k_ < end && status_ == "ok"; ++k_) {
    // sense, control
    plant_.Measure(&measurement_);
    if (k_ == 0) controller_.Reset(measurement_);
    const controller::Command& cmd = controller_.Step(measurement_);
    for (RolloutSink* sink : sinks) {
      sink->OnStep(StepView{k_, measurement_, cmd, controller_, plant_});
    }
    // act
    if (!plant_.Advance(cmd)) status_ = plant_.failure();
  }
}

void Rollout::Finish(const std::vector<RolloutSink*>& sinks) const {
  for (RolloutSink* sink : sinks) sink->OnEnd(controller_, plant_);
}

Rollout::Rollout(const Rollout& other, SimulatedRobot plant)
    : steps_(other.steps_),
      plant_(std::move(plant)),
      controller_(other.controller_),
      measurement_(other.measurement_),
      k_(other.k_),
      status_(other.status_) {}

Rollout Rollout::PushFree() const { return Rollout(*this, plant_.PushFree()); }

int FirstActingPeriod(const Scenario& s, const std::vector<PushSpec>& pushes,
                      const std::vector<HandSpec>& hands) {
  const double T = s.simulation.control_period_s;
  const int steps = Periods(s);
  double first = std::numeric_limits<double>::infinity();
  for (const PushSpec& p : pushes) first = std::min(first, p.start_s);
  for (const HandSpec& h : hands) first = std::min(first, h.start_s);
  if (!std::isfinite(first)) return steps;
  return std::clamp(static_cast<int>(std::floor(first / T)) - 1, 0, steps);
}

std::string RunRollout(const Scenario& s, const controller::RobotModel& robot, const Plant& plant,
                       const std::vector<PushSpec>& pushes, const std::vector<HandSpec>& hands,
                       uint64_t seed, const std::vector<RolloutSink*>& sinks) {
  Rollout rollout(s, robot, plant, pushes, hands, seed);
  rollout.RunTo(rollout.periods(), sinks);
  rollout.Finish(sinks);
  return rollout.status();
}

InkTrail RunInk(const Scenario& s, double board_top_z, double spacing) {
  return s.board.contact ? InkTrail::InContact(board_top_z, spacing)
                         : InkTrail(board_top_z, 0.001, spacing);
}

TraceSink::TraceSink(const Scenario& s, int n)
    : trace(Periods(s), n, static_cast<int>(s.tasks.size()), static_cast<int>(s.hands.size())),
      law_prev_(Eigen::VectorXd::Zero(n)),
      law_change_(n),
      law_step_(n),
      direction_(n),
      projected_(n),
      observer_gain_per_s_(s.controller.observer_gain_per_s),
      duration_s_(s.simulation.duration_s) {
  if (const controller::ComplianceParams* c = controller::FindCompliance(s.tasks)) compliance_ = *c;
}

void TraceSink::OnStep(const StepView& step) {
  const int k = step.k;
  const controller::StepReport& rep = step.controller.report();
  Trace& tr = trace;
  tr.t(k) = step.measurement.t;
  tr.q.row(k) = step.measurement.q;
  tr.qd.row(k) = step.measurement.qd;
  tr.q_cmd.row(k) = step.command.q;
  tr.qd_cmd.row(k) = step.command.qd;
  tr.tau.row(k) = step.measurement.tau;
  tr.tau_ext_true.row(k) = step.plant.tau_ext_true();
  tr.tau_ext_hat.row(k) = rep.tau_ext_hat;
  tr.q_true.row(k) = step.plant.q();
  tr.p_desired.row(k) = rep.p_desired;
  tr.p_tip.row(k) = rep.p_tip;
  tr.p_true.row(k) = step.plant.tip_position();
  tr.push_force.row(k) = step.plant.push_force();
  tr.error(k) = (rep.p_tip - rep.p_desired).norm();
  for (size_t i = 0; i < rep.levels.size(); ++i) {
    tr.scale(k, i) = rep.levels[i].scale;
    tr.sigma_min(k, i) = rep.levels[i].dls.sigma_min;
  }
  // the law's motion as commanded: its steps through the projector it acts in
  if (k == 0) {
    tr.law_motion.row(k).setZero();
  } else {
    law_change_ = rep.compliance_displacement - law_prev_;
    law_step_.noalias() = step.controller.compliance_projector() * law_change_;
    tr.law_motion.row(k) = tr.law_motion.row(k - 1) + law_step_.transpose();
  }
  law_prev_ = rep.compliance_displacement;
  tr.law_dq.row(k) = rep.compliance_displacement;
  tr.law_integral.row(k) = rep.compliance_integral;
  for (Eigen::Index h = 0; h < tr.hand_force.cols(); ++h) {
    const bool there = static_cast<size_t>(h) < step.plant.hands().specs().size();
    tr.hand_force(k, h) = there ? step.plant.hands().Force(h) : 0.0;
    tr.hand_depth(k, h) = there ? step.plant.hands().Depth(h) : 0.0;
  }
  tr.size = k + 1;
  acceleration_limited_periods += rep.acceleration_limited;
  acceleration_overridden_periods += rep.acceleration_overridden;
  // each hand's kappa = j^T P j as it starts, for the law's prediction of its hold
  const Hands& hands = step.plant.hands();
  kappa_.resize(hands.specs().size(), std::nan(""));
  for (size_t h = 0; h < kappa_.size(); ++h) {
    if (!std::isnan(kappa_[h]) || !hands.Started(h)) continue;
    hands.JointDirection(step.plant.data(), h, direction_);
    const auto j = direction_.head(law_prev_.size());
    projected_.noalias() = step.controller.compliance_projector() * j;
    kappa_[h] = j.dot(projected_);
  }
  // each push's projector at its own end (one that starts later may end sooner)
  const std::vector<PushSpec>& pushes = step.plant.pushes();
  push_projectors.resize(pushes.size());
  push_ended_.resize(pushes.size(), false);
  for (size_t p = 0; p < pushes.size(); ++p) {
    if (!push_ended_[p] && step.measurement.t >= pushes[p].start_s + pushes[p].duration_s) {
      push_projectors[p] = step.controller.compliance_projector();
      push_ended_[p] = true;
    }
  }
}

void TraceSink::OnEnd(const controller::Controller& controller, const SimulatedRobot& plant) {
  push_projectors.resize(plant.pushes().size());
  push_ended_.resize(plant.pushes().size(), false);
  for (size_t p = 0; p < push_projectors.size(); ++p)
    if (!push_ended_[p]) push_projectors[p] = controller.compliance_projector();
  monitor = plant.monitor();
  contacts = plant.hands().Records();
  for (size_t h = 0; h < contacts.size() && h < kappa_.size(); ++h) {
    if (compliance_ && !std::isnan(kappa_[h])) {
      contacts[h].predicted = PredictHold(plant.hands().specs()[h], kappa_[h], *compliance_,
                                          observer_gain_per_s_, duration_s_);
    }
  }
}

namespace {

// a per-joint value as one number when every joint has it, else the list
std::string ValuesText(const Eigen::VectorXd& v) {
  std::ostringstream out;
  out << std::setprecision(4);
  if (v.size() > 0 && (v.array() == v(0)).all()) {
    out << v(0);
  } else {
    out << "[";
    for (Eigen::Index i = 0; i < v.size(); ++i) out << (i ? " " : "") << v(i);
    out << "]";
  }
  return out.str();
}

struct LevelName {
  std::string operator()(const controller::TipPositionParams&) const { return "tip position"; }
  std::string operator()(const controller::TipPoseParams&) const { return "tip pose"; }
  std::string operator()(const controller::JointTrackingParams& p) const {
    return "joint " + std::to_string(p.joint + 1) + " wag";
  }
  std::string operator()(const controller::ComplianceParams& p) const {
    return p.model == controller::ViscoelasticModel::kMaxwell ? "Maxwell" : "Voigt";
  }
};

}  // namespace

std::vector<std::pair<std::string, std::string>> FrameCaption(const Scenario& s) {
  std::string law = "none: the arm stiff", levels;
  for (const controller::TaskParams& task : s.tasks) {
    levels += (levels.empty() ? "" : " > ") + std::visit(LevelName{}, task);
  }
  if (const controller::ComplianceParams* c = controller::FindCompliance(s.tasks)) {
    law = std::visit(LevelName{}, controller::TaskParams(*c)) + ": Md " + ValuesText(c->law.Md) +
          ", Cd " + ValuesText(c->law.Cd) + ", Kd " + ValuesText(c->law.Kd);
  }
  return {{"law", law}, {"levels", levels}};
}

std::vector<Eigen::Vector3d> SampledPath(const controller::Trajectory& reference, double duration,
                                         double spacing) {
  std::vector<Eigen::Vector3d> path;
  const int steps = std::max(2, static_cast<int>(std::ceil(duration / 1e-3)));
  for (int k = 0; k <= steps; ++k) {
    Eigen::Vector3d p, v;
    reference.Evaluate(duration * k / steps, &p, &v);
    if (path.empty() || (p - path.back()).norm() >= spacing || k == steps) path.push_back(p);
  }
  return path;
}

void FrameSink::OnStep(const StepView& step) {
  ink_.Add(step.plant.tip_position());
  if (step.measurement.t + 1e-9 >= next_frame_ / fps_) {
    const controller::StepReport& rep = step.controller.report();
    std::vector<PushArrow> arrows;
    for (const AppliedForce& a : step.plant.ActivePushes()) arrows.push_back({a.point, a.force});
    for (const Hands::View& h : step.plant.hands().Views()) arrows.push_back({h.surface, h.force});
    const auto start = std::chrono::steady_clock::now();
    renderer_->Render(step.plant.data(), (rep.p_tip - rep.p_desired).norm(), arrows, ink_);
    render_seconds_ +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ++next_frame_;
  }
}

}  // namespace sim
