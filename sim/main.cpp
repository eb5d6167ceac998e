// testbed: runs scenarios of the null-space compliance testbed headless.
//
//   testbed run SCENARIO [--out DIR] [--seed N] [--rep K] [--set key.path=value ...]
//   testbed batch SCENARIO... [--reps 10] [--jobs N] [--out DIR] [--set ...]
//   testbed scene SCENARIO [-o scene.xml]      the generated MuJoCo scene, for viewing
//
// Exit codes: 0 success; 2 bad input (scenario, model, command line), nothing run or written;
// 3 a run failed (unstable, limit violated): its summary says why; 1 an unexpected error.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <unistd.h>

#include "controller/robot_model.h"
#include "sim/batch.h"
#include "sim/results.h"
#include "sim/run.h"
#include "sim/scenario.h"
#include "sim/scene.h"

namespace {

std::string SelfPath(const char* argv0) {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(argv0) : p.string();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Null-space compliance testbed: KUKA LBR iiwa 14 in MuJoCo"};
  app.require_subcommand(1);

  std::string scenario_path, out_dir = "results", scene_out;
  std::vector<std::string> overrides, scenarios;
  uint64_t seed = 0;
  int rep = 0, reps = 10, jobs = 1;
  bool quiet = false;

  CLI::App* run = app.add_subcommand("run", "run one scenario headless");
  run->add_option("scenario", scenario_path, "scenario YAML file")->required()->check(CLI::ExistingFile);
  run->add_option("--out", out_dir, "results directory (default: results)");
  CLI::Option* seed_opt = run->add_option("--seed", seed, "override the scenario's seed");
  run->add_option("--rep", rep, "repetition number (seed offset, jittered pushes)")->check(CLI::Range(0, 9999));
  run->add_option("--set", overrides, "override a scenario value: key.path=value");
  run->add_flag("--quiet", quiet, "print nothing on success");

  CLI::App* batch = app.add_subcommand("batch", "run scenarios x repetitions in parallel");
  batch->add_option("scenarios", scenarios, "scenario YAML files")->required()->check(CLI::ExistingFile);
  batch->add_option("--reps", reps, "repetitions per scenario (default 10)")->check(CLI::Range(1, 10000));
  batch->add_option("--jobs", jobs, "parallel runs (default 1)")->check(CLI::Range(1, 256));
  batch->add_option("--out", out_dir, "results directory (default: results)");
  batch->add_option("--set", overrides, "override a scenario value in every run: key.path=value");

  CLI::App* scene = app.add_subcommand("scene", "write the generated MuJoCo scene of a scenario");
  scene->add_option("scenario", scenario_path, "scenario YAML file")->required()->check(CLI::ExistingFile);
  scene->add_option("-o,--output", scene_out, "output file (default: standard output)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  try {
    if (*run) {
      if (*seed_opt) overrides.push_back("simulation.seed=" + std::to_string(seed));
      const sim::Scenario s = sim::LoadScenario(scenario_path, overrides);
      sim::RunOptions options;
      options.out_dir = out_dir;
      options.rep = rep;
      const sim::RunResult r = sim::RunScenario(s, options);
      if (!quiet || !r.ok()) {
        std::printf("%s rep_%02d: %s  circle error rms %.3g m, max %.3g m  -> %s\n",
                    s.directory_name().c_str(), rep, r.status.c_str(),
                    r.summary["circle_error_rms_m"].get<double>(),
                    r.summary["circle_error_max_m"].get<double>(), r.directory.c_str());
      }
      return r.ok() ? 0 : 3;
    }
    if (*batch) {
      sim::BatchOptions options;
      options.scenarios = scenarios;
      options.reps = reps;
      options.jobs = jobs;
      options.out_dir = out_dir;
      options.overrides = overrides;
      options.executable = SelfPath(argv[0]);
      return sim::RunBatch(options);
    }
    if (*scene) {
      const sim::Scenario s = sim::LoadScenario(scenario_path);
      const controller::RobotModel robot = controller::LoadUrdf(s.urdf, s.tool_link);
      sim::SceneParams params;
      params.timestep_s = s.physics_timestep_s;
      const std::string xml = sim::ComposeSceneXml(s.urdf, robot, params);
      sim::CompileXml(xml, s.urdf);
      if (scene_out.empty()) {
        std::cout << xml;
      } else {
        sim::WriteFileAtomic(scene_out, xml);
      }
      return 0;
    }
  } catch (const sim::ScenarioError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  return 1;
}
