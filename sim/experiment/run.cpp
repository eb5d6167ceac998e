#include "sim/experiment/run.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <random>
#include <sstream>

#include "controller/controller.h"
#include "controller/parameter_error.h"
#include "sim/experiment/figures.h"
#include "sim/experiment/results.h"
#include "sim/experiment/rollout.h"
#include "sim/experiment/scenario_reader.h"
#include "sim/files/atomic.h"
#include "sim/files/build_id.h"
#include "sim/files/digest.h"
#include "sim/render/whiteboard.h"

namespace sim {
namespace {

// A necessary condition of a reachable reference, for any serial arm: no point of it farther
// from the second joint's origin than the sum of the link lengths beyond it and the tool.
void CheckReach(const Scenario& s, const controller::RobotModel& robot,
                const controller::RobotData& data, const controller::Trajectory& reference) {
  if (robot.n < 2) return;
  const Eigen::Vector3d anchor = data.X_WB[2].translation();
  double reach = robot.tool.X_body_frame.translation().norm();
  for (int i = 2; i < robot.n; ++i) reach += robot.X_parent_joint[i].translation().norm();
  const double T = reference.duration();
  for (int k = 0; k <= 360; ++k) {
    Eigen::Vector3d p, v;
    reference.Evaluate(T * k / 360.0, &p, &v);
    const double d = (p - anchor).norm();
    if (d > reach) {
      std::ostringstream msg;
      msg << "the "
          << (std::holds_alternative<controller::CircleParams>(s.reference) ? "circle"
                                                                            : "lemniscate")
          << " leaves the robot's reach: a point of it is " << d
          << " m from joint 2, the arm reaches " << reach << " m at most";
      s.Fail(std::holds_alternative<controller::CircleParams>(s.reference)
                 ? "circle.radius_m"
                 : "lemniscate.half_width_m",
             msg.str());
    }
  }
}

double Uniform(std::mt19937_64& rng) {
  return (static_cast<double>(rng() >> 11) + 0.5) / 9007199254740992.0;
}

Eigen::Vector3d StartTip(const Scenario& s, const controller::RobotModel& robot,
                         controller::RobotData* data) {
  controller::ForwardKinematics(robot, *data, s.robot.start_q);
  return controller::FramePose(*data, robot.tool).translation();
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
  // in time order, as they act (a push settles until the next that starts after it ends)
  std::stable_sort(out.begin(), out.end(),
                   [](const PushSpec& a, const PushSpec& b) { return a.start_s < b.start_s; });
  return out;
}

std::string PushesAfterTheEnd(const Scenario& s) {
  std::vector<std::string> keys;
  for (size_t p = 0; p < s.pushes.size(); ++p) {
    if (s.pushes[p].start_s >= s.simulation.duration_s)
      keys.push_back("pushes." + std::to_string(p));
  }
  if (keys.empty()) return "";
  std::string list = keys[0];
  for (size_t k = 1; k < keys.size(); ++k)
    list += (k + 1 == keys.size() ? " and " : ", ") + keys[k];
  return list + (keys.size() == 1 ? " starts" : " start") +
         " at or after the run's end (simulation.duration_s: " +
         controller::MessageNumber(s.simulation.duration_s) +
         " s): " + (keys.size() == 1 ? "it never acts" : "they never act");
}

SceneParams SceneFor(const Scenario& s, const controller::RobotModel& robot) {
  controller::RobotData data(robot);
  const Eigen::Vector3d p0 = StartTip(s, robot, &data);
  const Eigen::Vector3d center = controller::MakeReference(s.reference, p0)->center();
  SceneParams scene;
  scene.timestep_s = s.simulation.physics_timestep_s;
  scene.rotor_on_link = !s.interface.elastic();  // elastic joints: the rotors are the drives'
  scene.link_damping = s.interface.joint_damping;
  for (const HandSpec& h : s.hands) scene.hands.push_back({h.radius_m, h.body});
  for (const PushSpec& p : s.pushes) scene.link_sites.push_back(p.body);
  if (s.board.contact) scene.pen_tip_radius_m = s.board.tip_radius_m;
  // the board's surface at the tip's start; with contact, the preload above it
  scene.board_center =
      Eigen::Vector3d(center.x(), center.y(), p0.z() + (s.board.contact ? s.board.preload_m : 0.0));
  return scene;
}

std::string SceneXml(const Scenario& s, const controller::RobotModel& robot) {
  const SceneParams scene = SceneFor(s, robot);
  const std::string xml = ComposeSceneXml(PlantModelFor(s, robot), scene);
  const ModelPtr m = CompileXml(xml, s.plant.urdf);
  CalibrateContacts(s, scene, m.get());
  return WithContactParameters(xml, m.get());
}

// every configuration error thrown where it is built, as the scenario's
struct PreparedRun {
  controller::RobotModel robot;  // as the controller sees it
  Eigen::Vector3d p0;            // the tip's start
  std::unique_ptr<controller::Trajectory> reference;
  Plant plant;  // and the robot as it is simulated
  // the frames it was built for: whether they are drawn, and their size
  bool drawn = false;
  int width = 0, height = 0;
};

namespace {

// what a run with the frames' options `render` may use (the size sets the model's offscreen
// buffer, drawn or not)
bool PreparedFor(const PreparedRun& p, const RenderOptions& render) {
  return p.drawn == render.enabled && p.width == render.width && p.height == render.height;
}

}  // namespace

std::shared_ptr<const PreparedRun> PrepareRun(const Scenario& s, const RenderOptions& render) {
  auto prepared = std::make_shared<PreparedRun>();
  PreparedRun& p = *prepared;
  p.drawn = render.enabled;
  p.width = render.width;
  p.height = render.height;
  p.robot = controller::LoadUrdf(s.robot.urdf, s.robot.tool_link);
  controller::RobotData data(p.robot);
  p.p0 = StartTip(s, p.robot, &data);
  p.reference = controller::MakeReference(s.reference, p.p0);
  CheckReach(s, p.robot, data, *p.reference);
  SceneParams scene = SceneFor(s, p.robot);
  scene.offscreen_width = std::max(scene.offscreen_width, render.width);
  scene.offscreen_height = std::max(scene.offscreen_height, render.height);
  scene.drawn = render.enabled;
  p.plant = BuildPlant(s, p.robot, scene);
  const mjModel* model = p.plant.scene.get();
  try {
    const Pushes checked(model, s.pushes);  // every push on a body the scene has
  } catch (const controller::ParameterError& e) {
    s.Fail(e.Within("pushes").key(), e.what());
  }
  try {
    const Hands checked(model, s.hands);  // and every hand
  } catch (const controller::ParameterError& e) {
    s.Fail(e.Within("hands").key(), e.what());
  }
  return prepared;
}

void CheckScenario(const Scenario& s) { PrepareRun(s); }

RunResult RunScenario(const Scenario& s, const RunOptions& options, const PreparedRun* given) {
  const auto wall_start = std::chrono::steady_clock::now();
  std::shared_ptr<const PreparedRun> own;
  if (given == nullptr || !PreparedFor(*given, options.render)) own = PrepareRun(s, options.render);
  const PreparedRun& prepared = own ? *own : *given;
  const controller::RobotModel& robot = prepared.robot;
  const Eigen::Vector3d& p0 = prepared.p0;
  const controller::Trajectory* const reference = prepared.reference.get();
  const Plant& plant = prepared.plant;
  const mjModel* model = plant.scene.get();

  // the run, and for pushes the same run without them (same seed, same noise)
  const uint64_t seed = s.simulation.seed + static_cast<uint64_t>(options.rep);
  const std::vector<PushSpec> pushes = JitteredPushes(s, seed);
  std::unique_ptr<FrameRenderer> renderer;
  double render_wall = 0.0;  // the frames' own time, kept apart from the simulation's
  if (options.render.enabled) {
    const auto start = std::chrono::steady_clock::now();
    renderer = std::make_unique<FrameRenderer>(
        model, options.render, s.case_name,
        RenderDirectory(options.render.dir, s.case_name, options.rep).string());
    renderer->SetCaption(FrameCaption(s));
    renderer->SetRun(
        std::filesystem::absolute(RunDirectory(options.out_dir, s.case_name, options.rep))
            .lexically_normal(),
        seed, ContentDigest(ResolvedText(s)));
    renderer->SetDesiredPath(SampledPath(*reference, s.simulation.duration_s, kRenderedInkSpacing));
    render_wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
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
  TraceSink run(s, robot.n);
  std::unique_ptr<FrameSink> frames;
  std::vector<RolloutSink*> sinks{&run};
  if (renderer) {
    frames = std::make_unique<FrameSink>(
        renderer.get(), RunInk(s, plant.board_top_z, kRenderedInkSpacing), options.render.fps);
    sinks.push_back(frames.get());
  }
  // the run; for pushes or hands also the same run without them (same seed, same noise), which
  // is the run itself until the first of them acts: forked from it there
  Rollout rollout(s, robot, plant, pushes, s.hands, seed);
  // (the hands' twin gives the time series its q_ref columns alone: none without a time series)
  const bool twinned =
      (!pushes.empty() || (!s.hands.empty() && options.write && options.write_timeseries)) &&
      options.push_free;
  rollout.RunTo(twinned ? FirstActingPeriod(s, pushes, s.hands) : rollout.periods(), sinks);
  std::optional<Rollout> twin;
  std::unique_ptr<TraceSink> push_free;
  if (twinned) {
    twin.emplace(rollout.PushFree());
    push_free = std::make_unique<TraceSink>(run);
  }
  rollout.RunTo(rollout.periods(), sinks);
  rollout.Finish(sinks);
  const std::string status = rollout.status();
  if (renderer) {
    const auto start = std::chrono::steady_clock::now();
    renderer->Finish();
    render_wall += frames->render_seconds() +
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  if (twin) {
    twin->RunTo(twin->periods(), {push_free.get()});
    twin->Finish({push_free.get()});
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count() -
      render_wall;

  // figures
  RunResult result;
  result.status = status;
  RunSummary& summary = result.summary;
  summary.case_name = s.case_name;
  summary.scenario = s.file;
  summary.rep = options.rep;
  summary.seed = seed;
  summary.status = status;
  summary.testbed_version = TESTBED_VERSION;
  summary.testbed_build = ThisBuild();
  summary.duration_s = run.trace.size * s.simulation.control_period_s;
  RunFigures& f = summary.figures;
  TrackingFigures(run.trace, *reference, &f);
  f.max_velocity_ratio = run.monitor.max_velocity_ratio;
  f.max_measured_velocity_ratio = run.monitor.max_measured_velocity_ratio;
  f.max_torque_ratio = run.monitor.max_torque_ratio;
  f.min_range_margin_rad = run.monitor.min_range_margin_rad;
  f.min_command_range_margin_rad = run.monitor.min_command_range_margin_rad;
  f.acceleration_limited_periods = run.acceleration_limited_periods;
  f.acceleration_overridden_periods = run.acceleration_overridden_periods;
  const controller::ComplianceParams* compliance = controller::FindCompliance(s.tasks);
  summary.pushes =
      PushFigures(run.trace, push_free ? &push_free->trace : nullptr, pushes, run.push_projectors,
                  compliance ? compliance->law.Cd : Eigen::VectorXd(), &f);
  ObserverFigures(run.trace, &f);
  // the tracking verdict: did the pen draw the path?
  if (status != "ok") {
    summary.tracking = kTrackingNotJudged;
  } else if (f.main_task_min_scale < 1.0 - 1e-9) {
    std::ostringstream why;
    why << "tracking_failed: the main task was scaled (down to " << f.main_task_min_scale << ")";
    summary.tracking = why.str();
  } else if (f.circle_error_rms_m > s.simulation.max_circle_error_m) {
    std::ostringstream why;
    why << "tracking_failed: RMS circle error " << f.circle_error_rms_m << " m above the bound "
        << s.simulation.max_circle_error_m << " m (simulation.max_circle_error_m)";
    summary.tracking = why.str();
  }
  if (s.board.contact) {
    BoardFigures(run.trace, plant.board_top_z, s.board.tip_stiffness_n_m, &f);
  } else {
    NoBoardFigures(&f);
  }
  summary.contacts = run.contacts;
  ContactFigures(run.contacts, &f);
  summary.board_z_m = p0.z();
  const Eigen::Vector3d center = reference->center();
  summary.circle_center_m = {center.x(), center.y(), center.z()};
  if (const auto* circle = std::get_if<controller::CircleParams>(&s.reference)) {
    summary.circle_radius_m = circle->radius_m;
  }
  summary.wall_time_s = wall;
  summary.realtime_factor = wall > 0.0 ? summary.duration_s / wall : 0.0;
  summary.render_wall_time_s = render_wall;
  summary.render_redrawn_share = renderer ? renderer->redrawn_share() : 0.0;

  // files, all or nothing
  result.directory = RunDirectory(options.out_dir, s.case_name, options.rep).string();
  if (options.write) {
    const std::string staging = BeginAtomicDirectory(result.directory);
    try {
      if (options.write_timeseries) {
        const TimeseriesFormat format = options.timeseries_format;
        WriteFileAtomic(staging + "/" + TimeseriesFile(format), [&](std::ostream& out) {
          run.trace.Write(format, out, push_free ? &push_free->trace : nullptr);
        });
      }
      // the whiteboard as the pen left it
      InkTrail ink = RunInk(s, plant.board_top_z, 0.0005);
      for (int k = 0; k < run.trace.size; ++k) ink.Add(run.trace.p_true.row(k).transpose());
      BoardView view;
      view.center = center.head<2>();
      const std::vector<Eigen::Vector3d> desired =
          DesiredPath(run.trace.p_desired.topRows(run.trace.size));
      WritePng(staging + "/whiteboard.png",
               DrawWhiteboard(view, desired, {{&ink, InkColour(s.case_name)}}), kRunPngCompression);
      WriteFileAtomic(staging + "/scenario.yaml", ResolvedText(s));
      WriteFileAtomic(staging + "/summary.json", SummaryJson(summary));
      CommitAtomicDirectory(staging, result.directory);
    } catch (...) {
      AbandonAtomicDirectory(staging);
      throw;
    }
  }
  return result;
}

}  // namespace sim
