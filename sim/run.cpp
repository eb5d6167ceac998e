#include "sim/run.h"

#include <unistd.h>

#include <chrono>
#include <sstream>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

#include "controller/controller.h"
#include "sim/results.h"
#include "sim/scene.h"
#include "sim/whiteboard.h"

namespace sim {
namespace {

// the run of one simulation, with or without pushes
struct Simulation {
  Trace trace;
  std::vector<Eigen::MatrixXd> push_projectors;
  std::string status = "ok";
  LimitMonitor monitor;
  // periods whose command met the acceleration limits only by leaving the new solution, and
  // those where even that failed and the main task was given priority over them
  int acceleration_limited_periods = 0, acceleration_overridden_periods = 0;
};

Simulation Simulate(const Scenario& s, const controller::RobotModel& robot, const mjModel* m,
                    const std::vector<PushSpec>& push_specs, uint64_t seed,
                    FrameRenderer* renderer = nullptr, double board_z = 0.0, double fps = 30.0) {
  const double T = s.control_period_s();
  const int steps = static_cast<int>(std::lround(s.duration_s / T));
  Simulation out{Trace(steps, robot.n, static_cast<int>(s.controller.tasks.size())), {}, "ok", {}, 0, 0};

  std::vector<Push> pushes;
  for (const PushSpec& spec : push_specs) pushes.push_back(Push{spec});
  SimulatedRobot plant(m, robot, s, pushes, seed);
  controller::Controller ctrl(robot, s.controller);
  plant.Reset(s.q0);

  controller::Measurement meas{0.0, Eigen::VectorXd(robot.n), Eigen::VectorXd(robot.n),
                               Eigen::VectorXd(robot.n)};
  Trace& tr = out.trace;
  Eigen::VectorXd law_prev = Eigen::VectorXd::Zero(robot.n);
  size_t next_push_end = 0;
  InkTrail ink(board_z, 0.001, kRenderedInkSpacing);
  int next_frame = 0;
  for (int k = 0; k < steps; ++k) {
    // sense, control
    plant.Measure(&meas);
    if (k == 0) ctrl.Reset(meas);
    const controller::Command& cmd = ctrl.Step(meas);
    const controller::StepReport& rep = ctrl.report();

    // log
    tr.t(k) = meas.t;
    tr.q.row(k) = meas.q;
    tr.qd.row(k) = meas.qd;
    tr.q_cmd.row(k) = cmd.q;
    tr.qd_cmd.row(k) = cmd.qd;
    tr.tau.row(k) = meas.tau;
    tr.tau_ext_true.row(k) = plant.tau_ext_true();
    tr.tau_ext_hat.row(k) = rep.tau_ext_hat;
    tr.q_true.row(k) = plant.q();
    tr.p_desired.row(k) = rep.p_desired;
    tr.p_tip.row(k) = rep.p_tip;
    tr.p_true.row(k) = plant.tip_position();
    tr.push_force.row(k) = plant.push_force();
    tr.error(k) = (rep.p_tip - rep.p_desired).norm();
    for (size_t i = 0; i < rep.levels.size(); ++i) {
      tr.scale(k, i) = rep.levels[i].scale;
      tr.sigma_min(k, i) = rep.levels[i].dls.sigma_min;
    }
    if (k == 0) {
      tr.law_motion.row(k).setZero();
      law_prev = rep.compliance_displacement;
    } else {
      tr.law_motion.row(k) = tr.law_motion.row(k - 1) +
                             (ctrl.compliance_projector() * (rep.compliance_displacement - law_prev)).transpose();
      law_prev = rep.compliance_displacement;
    }
    tr.size = k + 1;
    out.acceleration_limited_periods += rep.acceleration_limited;
    out.acceleration_overridden_periods += rep.acceleration_overridden;
    while (next_push_end < pushes.size() &&
           meas.t >= pushes[next_push_end].spec.start_s + pushes[next_push_end].spec.duration_s) {
      out.push_projectors.push_back(ctrl.compliance_projector());
      ++next_push_end;
    }

    // frames at the state just measured (on a copy: the simulation is not touched)
    if (renderer != nullptr) {
      ink.Add(plant.tip_position());
      if (meas.t + 1e-9 >= next_frame / fps) {
        std::vector<PushArrow> arrows;
        for (const auto& a : plant.ActivePushes()) arrows.push_back({a.point, a.force});
        renderer->Render(plant.data(), tr.error(k), arrows, ink);
        ++next_frame;
      }
    }

    // act
    if (!plant.Advance(cmd)) {
      out.status = plant.failure();
      break;
    }
  }
  while (out.push_projectors.size() < pushes.size()) {
    out.push_projectors.push_back(ctrl.compliance_projector());
  }
  out.monitor = plant.monitor();
  return out;
}

// A necessary condition of a reachable circle, for any serial arm: no point of it farther from
// the second joint's origin than the sum of the link lengths beyond it and the tool.
void CheckReach(const Scenario& s, const controller::RobotModel& robot,
                const controller::RobotData& data, const controller::CircleTrajectory& circle) {
  if (robot.n < 2) return;
  const Eigen::Vector3d anchor = data.X_WB[2].translation();
  double reach = robot.tool.X_body_frame.translation().norm();
  for (int i = 2; i < robot.n; ++i) reach += robot.X_parent_joint[i].translation().norm();
  const double T = s.controller.circle.duration_s;
  for (int k = 0; k <= 360; ++k) {
    Eigen::Vector3d p, v;
    circle.Evaluate(T * k / 360.0, &p, &v);
    const double d = (p - anchor).norm();
    if (d > reach) {
      std::ostringstream msg;
      msg << s.file << ": 'circle.radius_m': the circle leaves the robot's reach: a point of it is "
          << d << " m from joint 2, the arm reaches " << reach << " m at most";
      throw ScenarioError(msg.str());
    }
  }
}

double Uniform(std::mt19937_64& rng) {
  return (static_cast<double>(rng() >> 11) + 0.5) / 9007199254740992.0;
}

}  // namespace

std::vector<PushSpec> JitteredPushes(const Scenario& s, uint64_t seed) {
  // a stream of its own, so the sensor noise does not depend on the pushes
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  std::vector<PushSpec> out;
  for (PushSpec p : s.pushes) {
    const double dt = s.jitter.time_s * (2.0 * Uniform(rng) - 1.0);
    const double gain = 1.0 + s.jitter.amplitude_fraction * (2.0 * Uniform(rng) - 1.0);
    const double angle = s.jitter.direction_deg * M_PI / 180.0 * (2.0 * Uniform(rng) - 1.0);
    p.start_s = std::max(0.0, p.start_s + dt);
    p.force_n = gain * (Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()) * p.force_n);
    out.push_back(p);
  }
  return out;
}

std::string RepDirectory(const Scenario& s, const RunOptions& options) {
  char rep[16];
  std::snprintf(rep, sizeof(rep), "rep_%02d", options.rep);
  return (std::filesystem::path(options.out_dir) / s.directory_name() / rep).string();
}

std::string RenderDirectory(const Scenario& s, const RunOptions& options) {
  std::filesystem::path dir = std::filesystem::path(options.render.dir) / s.directory_name();
  if (options.rep > 0) {
    char rep[16];
    std::snprintf(rep, sizeof(rep), "rep_%02d", options.rep);
    dir /= rep;
  }
  return dir.string();
}

SceneParams SceneFor(const Scenario& s, const controller::RobotModel& robot) {
  controller::RobotData data(robot);
  controller::ForwardKinematics(robot, data, s.q0);
  const Eigen::Vector3d p0 = controller::FramePose(data, robot.tool).translation();
  const controller::CircleTrajectory circle(s.controller.circle, p0);
  SceneParams scene;
  scene.timestep_s = s.physics_timestep_s;
  scene.board_center = Eigen::Vector3d(circle.center().x(), circle.center().y(), p0.z());
  return scene;
}

RunResult RunScenario(const Scenario& s, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();

  // the robot, as the controller sees it, and the scene generated from the same URDF
  const controller::RobotModel robot = controller::LoadUrdf(s.urdf, s.tool_link);
  ValidateAgainstRobot(s, robot);
  try {
    s.controller.Validate(robot);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(s.file + ": " + e.what());
  }
  controller::RobotData data(robot);
  controller::ForwardKinematics(robot, data, s.q0);
  const Eigen::Vector3d p0 = controller::FramePose(data, robot.tool).translation();
  const controller::CircleTrajectory circle(s.controller.circle, p0);
  CheckReach(s, robot, data, circle);
  SceneParams scene = SceneFor(s, robot);
  scene.offscreen_width = std::max(scene.offscreen_width, options.render.width);
  scene.offscreen_height = std::max(scene.offscreen_height, options.render.height);
  const ModelPtr model = CompileXml(ComposeSceneXml(s.urdf, robot, scene), s.urdf);

  // the run, and for pushes the same run without them (same seed, same noise)
  const uint64_t seed = s.seed + static_cast<uint64_t>(options.rep);
  const std::vector<PushSpec> pushes = JitteredPushes(s, seed);
  std::unique_ptr<FrameRenderer> renderer;
  if (options.render.enabled) {
    renderer = std::make_unique<FrameRenderer>(model.get(), options.render, s.case_name,
                                               RenderDirectory(s, options));
  }
  // the results can be written, before anything runs
  if (options.write) {
    std::error_code ec;
    std::filesystem::create_directories(options.out_dir, ec);
    if (ec || ::access(options.out_dir.c_str(), W_OK) != 0) {
      throw std::runtime_error(options.out_dir + ": cannot create the output directory" +
                               (ec ? ": " + ec.message() : std::string(": not writable")));
    }
  }
  const Simulation run =
      Simulate(s, robot, model.get(), pushes, seed, renderer.get(), p0.z(), options.render.fps);
  if (renderer) renderer->Finish();
  std::unique_ptr<Simulation> reference;
  if (!pushes.empty()) {
    reference = std::make_unique<Simulation>(Simulate(s, robot, model.get(), {}, seed));
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  // figures
  RunResult result;
  result.status = run.status;
  nlohmann::json& j = result.summary;
  j["case"] = s.case_name;
  j["scenario"] = s.file;
  j["rep"] = options.rep;
  j["seed"] = seed;
  j["status"] = run.status;
  j["testbed_version"] = TESTBED_VERSION;
  j["duration_s"] = run.trace.size * s.control_period_s();
  j.update(CircleFigures(run.trace, CircleGeometry{circle.center(), circle.radius()}));
  j["max_velocity_ratio"] = run.monitor.max_velocity_ratio;
  j["max_measured_velocity_ratio"] = run.monitor.max_measured_velocity_ratio;
  j["max_torque_ratio"] = run.monitor.max_torque_ratio;
  j["min_range_margin_rad"] = run.monitor.min_range_margin_rad;
  j["min_command_range_margin_rad"] = run.monitor.min_command_range_margin_rad;
  j["acceleration_limited_periods"] = run.acceleration_limited_periods;
  j["acceleration_overridden_periods"] = run.acceleration_overridden_periods;
  Eigen::VectorXd Cd;
  for (const auto& t : s.controller.tasks) {
    if (t.is_compliance()) Cd = t.viscoelastic.Cd;
  }
  std::vector<Push> applied;
  for (const PushSpec& p : pushes) applied.push_back(Push{p});
  j.update(PushFigures(run.trace, reference ? &reference->trace : nullptr, applied,
                       run.push_projectors, Cd));
  {
    const Trace& tr = run.trace;
    const double err2 = (tr.tau_ext_hat.topRows(tr.size) - tr.tau_ext_true.topRows(tr.size)).squaredNorm();
    j["observer_rms_error_run_nm"] = tr.size ? std::sqrt(err2 / tr.size) : 0.0;
  }
  j["board_z_m"] = p0.z();
  j["circle_center_m"] = {circle.center().x(), circle.center().y(), circle.center().z()};
  j["circle_radius_m"] = circle.radius();
  j["wall_time_s"] = wall;
  j["realtime_factor"] = wall > 0.0 ? j["duration_s"].get<double>() / wall : 0.0;
  j["status"] = result.status;

  // files, all or nothing
  result.directory = RepDirectory(s, options);
  if (options.write) {
    const std::string staging = BeginAtomicDirectory(result.directory);
    try {
      if (options.write_timeseries) {
        WriteFileAtomic(staging + "/timeseries.csv", [&](std::ostream& out) {
          run.trace.WriteCsv(out, reference ? &reference->trace : nullptr);
        });
      }
      // the whiteboard as the pen left it
      InkTrail ink(p0.z());
      for (int k = 0; k < run.trace.size; ++k) ink.Add(run.trace.p_true.row(k).transpose());
      BoardView view;
      view.center = circle.center().head<2>();
      WritePng(staging + "/whiteboard.png",
               DrawWhiteboard(view, circle.center(), circle.radius(), {{&ink, InkColour(s.case_name)}}));
      YAML::Emitter yaml;
      yaml << s.resolved;
      WriteFileAtomic(staging + "/scenario.yaml", std::string(yaml.c_str()) + "\n");
      WriteFileAtomic(staging + "/summary.json", j.dump(2) + "\n");
      CommitAtomicDirectory(staging, result.directory);
    } catch (...) {
      AbandonAtomicDirectory(staging);
      throw;
    }
  }
  return result;
}

}  // namespace sim
