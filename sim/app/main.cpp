// testbed: runs scenarios of the null-space compliance testbed headless.
//
//   testbed run SCENARIO --out DIR [--seed N] [--rep K] [--set key.path=value ...] [--force]
//               [--profile FILE[:group,...]]
//   testbed batch SCENARIO... --out DIR [--reps 10] [--jobs N] [--set ...] [--profile ...]
//                 [--sweep key.path=v1,v2 ...] [--sweep-file FILE] [--emit-jobs FILE]
//   testbed summary DIR                          the tables of the runs under DIR
//   testbed report DIR                           report.md with the figures
//   testbed check DIR --baseline FILE [--junit FILE] [--update [--new-setup]]   the regression gate
//   testbed scene SCENARIO [-o scene.xml]      the generated MuJoCo scene, for viewing
//   testbed scenario SCENARIO [--set ...]      the scenario as it runs, every default included
//   testbed keys                               every key and column of the output files
//
// Exit codes: 0 success; 1 the regression gate found a figure worse than its tolerance;
// 2 bad input (scenario, model, baseline, results directory, command line), nothing run or
// written; 3 a run failed (unstable, limit violated): its summary says why.
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>

#include "controller/robot_model.h"
#include "sim/app/batch.h"
#include "sim/app/gate.h"
#include "sim/app/report.h"
#include "sim/app/run_command.h"
#include "sim/experiment/output_keys.h"
#include "sim/experiment/profile.h"
#include "sim/experiment/results.h"
#include "sim/experiment/rollout.h"
#include "sim/experiment/run.h"
#include "sim/experiment/scenario_reader.h"
#include "sim/experiment/yaml_reader.h"
#include "sim/files/atomic.h"
#include "sim/plant/plant_model.h"
#include "sim/plant/scene.h"

namespace {

sim::TimeseriesFormat TimeseriesFormatNamed(const std::string& name) {
  return name == "npy" ? sim::TimeseriesFormat::kNpy : sim::TimeseriesFormat::kCsv;
}

// --size WIDTHxHEIGHT and --cameras a,b as the renderer takes them: "" or what is wrong
std::string ReadRenderOptions(const std::string& size, const std::string& cameras, bool mp4,
                              sim::RenderOptions* o) {
  int w = 0, h = 0;
  char x = 0;
  std::istringstream in(size);
  if (!(in >> w >> x >> h) || x != 'x' || !(in >> std::ws).eof())
    return "--size '" + size + "': expected WIDTHxHEIGHT, e.g. 1280x720";
  if (w < 16 || h < 16 || w > 7680 || h > 4320)
    return "--size '" + size + "': expected a size from 16x16 to 7680x4320";
  if (mp4 && (w % 2 != 0 || h % 2 != 0))
    return "--size '" + size + "': --mp4 needs an even width and height (H.264 in 4:2:0)";
  o->width = w;
  o->height = h;
  o->cameras.clear();
  std::string known;
  for (const char* c : sim::kSceneCameras) known += (known.empty() ? "" : ", ") + std::string(c);
  std::istringstream list(cameras);
  for (std::string c; std::getline(list, c, ',');) {
    if (c.empty()) continue;
    if (std::find(std::begin(sim::kSceneCameras), std::end(sim::kSceneCameras), c) ==
        std::end(sim::kSceneCameras))
      return "--cameras '" + cameras + "': the scene has no camera '" + c + "' (it has " + known +
             ")";
    if (std::find(o->cameras.begin(), o->cameras.end(), c) != o->cameras.end())
      return "--cameras '" + cameras + "': camera '" + c + "' named twice";
    o->cameras.push_back(c);
  }
  if (o->cameras.empty())
    return "--cameras '" + cameras + "': expected camera names (" + known + ")";
  return "";
}

std::string SelfPath(const char* argv0) {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(argv0) : p.string();
}

// a path option given an empty value (an unset shell variable): refused, not read as absent
const CLI::Validator kNonEmpty(
    [](const std::string& value) {
      return value.empty() ? std::string("expected a path, got an empty value") : std::string();
    },
    "PATH");

// a whole number from lo to hi, or a number from lo to hi: named with what it got ("--reps ten"
// is not a number, not "out of range")
// (the number as read here is the one the option gets: written out again in decimal, since
// CLI11 would read 010 as octal)
// (a seed: from 0 to 2^64 - 1, as simulation.seed takes it; CLI11 would take -1 as 2^64 - 1)
template <typename Int = long>
CLI::Validator WholeNumber(Int lo, Int hi) {
  return CLI::Validator(
      [lo, hi](std::string& value) {
        Int v = 0;
        const char* end = value.data() + value.size();
        const auto [at, ec] = std::from_chars(value.data(), end, v);
        if (ec != std::errc() || at != end || v < lo || v > hi) {
          return "expected a whole number from " + std::to_string(lo) + " to " +
                 std::to_string(hi) + ", got '" + value + "'";
        }
        value = std::to_string(v);
        return std::string();
      },
      "INT in [" + std::to_string(lo) + " - " + std::to_string(hi) + "]");
}
CLI::Validator Number(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& value) {
        // (a decimal number: strtod, and CLI11 after it, would read 0x10 as sixteen)
        double v = 0.0;
        const char* last = value.data() + value.size();
        const auto [at, ec] = std::from_chars(value.data(), last, v, std::chars_format::general);
        if (ec != std::errc() || at != last || !(v >= lo && v <= hi)) {
          char range[64];
          std::snprintf(range, sizeof(range), "%g to %g", lo, hi);
          return "expected a number from " + std::string(range) + ", got '" + value + "'";
        }
        value = sim::Shortest(v);
        return std::string();
      },
      [lo, hi] {
        char range[64];
        std::snprintf(range, sizeof(range), "NUMBER in [%g - %g]", lo, hi);
        return std::string(range);
      }());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Null-space compliance testbed: a redundant arm (by default the KUKA LBR iiwa 14) in MuJoCo"};
  app.require_subcommand(1);

  std::string scenario_path, out_dir = "results", scene_out, emit_jobs, sweep_file, baseline, junit,
                             reuse;
  std::vector<std::string> overrides, scenarios, sweeps;
  std::string profile;
  std::vector<std::string> profiles;  // (as given: once at most)
  bool update = false, new_setup = false, resume = false;
  // rendering
  bool render = false, render_all = false, mp4 = false, render_whole = false;
  std::string cameras = "overview", size = "1280x720", render_dir = "renders";
  double fps = 30.0;
  auto add_render_options = [&](CLI::App* cmd) {
    cmd->add_option("--cameras", cameras,
                    "cameras, comma-separated (default overview; also side, top, board)");
    cmd->add_option("--fps", fps, "frames per second (default 30)")->transform(Number(0.1, 1000.0));
    cmd->add_option("--size", size, "frame size WIDTHxHEIGHT (default 1280x720)");
    cmd->add_option("--render-dir", render_dir, "where frames go (default renders)")
        ->check(kNonEmpty);
    cmd->add_flag("--mp4", mp4, "also assemble an MP4 per camera (needs ffmpeg)");
    cmd->add_flag("--render-whole", render_whole,
                  "draw every frame whole (slower, the same frames: by default a frame redraws "
                  "only what changed since the one before)");
  };
  uint64_t seed = 0;
  int rep = 0, reps = 10, jobs = 1;
  bool quiet = false, no_timeseries = false, no_push_free = false, no_jitter = false, force = false;
  std::string timeseries_format = "csv";

  CLI::App* run = app.add_subcommand("run", "run one scenario headless");
  run->add_option("scenario", scenario_path, "scenario YAML file")
      ->required()
      ->check(CLI::ExistingFile);
  run->add_option("--out", out_dir,
                  "results directory (required: no run lands where it would replace another's)")
      ->required()
      ->check(kNonEmpty);
  run->add_flag("--force", force,
                "write into --out even where it holds a run of another scenario (replacing it)");
  CLI::Option* seed_opt =
      run->add_option("--seed", seed, "override the scenario's seed")
          ->transform(WholeNumber<uint64_t>(0, std::numeric_limits<uint64_t>::max()));
  run->add_option("--rep", rep, "repetition number (seed offset, jittered pushes)")
      ->transform(WholeNumber(0, 9999));
  // (each --set, --sweep and --profile takes one value: a list option would also take the scenario
  // after it, and say that the scenario is missing)
  run->add_option("--set", overrides, "override a scenario value: key.path=value")
      ->allow_extra_args(false);
  run->add_option("--profile", profiles,
                  "apply a profile's settings first: FILE or FILE:group,group (README, 'Robot "
                  "interface profiles')")
      ->check(kNonEmpty)
      ->allow_extra_args(false);
  run->add_flag("--quiet", quiet, "print nothing on success");
  run->add_flag("--no-jitter", no_jitter,
                "the pushes' start, size and direction as the file writes them, in every "
                "repetition (not jittered within repetitions.jitter)");
  run->add_flag("--no-timeseries", no_timeseries,
                "write no time series (the figures are the same)");
  run->add_flag("--no-push-free", no_push_free,
                "do not run the same run without its pushes and hands: the figures against it "
                "(displacements, response times) are left out, the others are the same");
  run->add_option("--timeseries-format", timeseries_format,
                  "csv (timeseries.csv, the default) or npy (timeseries.npy: NumPy's format, "
                  "float32 fields named as the CSV's columns; a fraction of the time and size)")
      ->check(CLI::IsMember({"csv", "npy"}));
  run->add_flag("--render", render, "write a PNG sequence of the run (OSMesa, headless)");
  add_render_options(run);

  CLI::App* batch = app.add_subcommand("batch", "run scenarios x repetitions in parallel");
  batch->add_option("scenarios", scenarios, "scenario YAML files")
      ->required()
      ->check(CLI::ExistingFile);
  batch->add_option("--reps", reps, "repetitions per scenario (default 10)")
      ->transform(WholeNumber(1, 10000));
  batch->add_option("--jobs", jobs, "parallel runs (default 1)")->transform(WholeNumber(1, 256));
  batch->add_option("--out", out_dir, "results directory (required)")->required()->check(kNonEmpty);
  batch->add_flag("--force", force,
                  "run into --out even where it holds runs of another scenario or more "
                  "repetitions than --reps (they would be mixed into the tables)");
  batch->add_option("--set", overrides, "override a scenario value in every run: key.path=value")
      ->allow_extra_args(false);
  batch
      ->add_option("--profile", profiles,
                   "apply a profile's settings to every run first: FILE or FILE:group,group")
      ->check(kNonEmpty)
      ->allow_extra_args(false);
  batch->add_option("--sweep", sweeps, "sweep a value over a grid: key.path=v1,v2,... (repeatable)")
      ->allow_extra_args(false);
  batch->add_option("--sweep-file", sweep_file, "sweep file: YAML key.path: [values]")
      ->check(CLI::ExistingFile);
  batch
      ->add_option("--emit-jobs", emit_jobs,
                   "write the run commands to FILE, one per line, and run nothing")
      ->check(kNonEmpty);
  batch->add_flag("--resume", resume, "keep the runs that already finished, run the others");
  batch
      ->add_option("--reuse", reuse,
                   "copy the runs that DIR (another batch's --out) holds in the same place, where "
                   "they ran the same scenario with what these runs write, instead of running them")
      ->check(kNonEmpty);
  batch->add_flag("--no-jitter", no_jitter,
                  "the pushes' start, size and direction as the files write them, in every "
                  "repetition (not jittered within repetitions.jitter)");
  batch->add_flag("--no-timeseries", no_timeseries, "the runs write no time series (large sweeps)");
  batch->add_flag("--no-push-free", no_push_free,
                  "the runs skip their push-free twin: no figures against it (displacements, "
                  "response times), the others the same, in about half the time");
  batch
      ->add_option("--timeseries-format", timeseries_format,
                   "the runs' time series: csv (the default) or npy (NumPy's format)")
      ->check(CLI::IsMember({"csv", "npy"}));
  batch->add_flag("--render", render, "render the first repetition of each case");
  batch->add_flag("--render-all", render_all, "render every repetition");
  add_render_options(batch);

  CLI::App* summary =
      app.add_subcommand("summary", "write summary.csv (and sweep.csv) for the runs under DIR");
  summary->add_option("dir", out_dir, "results directory")->required()->check(kNonEmpty);

  CLI::App* report = app.add_subcommand("report", "write DIR/report.md with figures and tables");
  report->add_option("dir", out_dir, "results directory")->required()->check(kNonEmpty);
  report->add_option("--render-dir", render_dir, "where the frames are (default renders)")
      ->check(kNonEmpty);

  CLI::App* check = app.add_subcommand("check", "compare a batch's figures with a baseline");
  check->add_option("dir", out_dir, "results directory")->required()->check(kNonEmpty);
  check->add_option("--baseline", baseline, "baseline YAML file")->required()->check(kNonEmpty);
  check->add_option("--junit", junit, "JUnit XML output (default: DIR/junit.xml)")
      ->check(kNonEmpty);
  CLI::Option* update_flag =
      check->add_flag("--update", update, "rewrite the baseline from the results");
  check
      ->add_flag("--new-setup", new_setup,
                 "with --update: the runs' set-up replaces the baseline's (after a change of the "
                 "set-up's defaults)")
      ->needs(update_flag);

  CLI::App* scene = app.add_subcommand("scene", "write the generated MuJoCo scene of a scenario");
  scene->add_option("scenario", scenario_path, "scenario YAML file")
      ->required()
      ->check(CLI::ExistingFile);
  scene->add_option("-o,--output", scene_out, "output file (default: standard output)")
      ->check(kNonEmpty);
  scene->add_option("--set", overrides, "override a scenario value: key.path=value")
      ->allow_extra_args(false);
  scene->add_option("--profile", profiles, "apply a profile's settings first")
      ->check(kNonEmpty)
      ->allow_extra_args(false);

  CLI::App* resolved = app.add_subcommand(
      "scenario",
      "print a scenario as it runs: every value, defaults, --set and --profile applied");
  resolved->add_option("scenario", scenario_path, "scenario YAML file")
      ->required()
      ->check(CLI::ExistingFile);
  resolved->add_option("--set", overrides, "override a scenario value: key.path=value")
      ->allow_extra_args(false);
  resolved->add_option("--profile", profiles, "apply a profile's settings first")
      ->check(kNonEmpty)
      ->allow_extra_args(false);
  resolved->add_flag("--no-jitter", no_jitter, "the pushes as the file writes them (not jittered)");

  CLI::App* keys = app.add_subcommand(
      "keys", "print every key of summary.json and every column of the CSV files, with units");

  // a misspelt command: named, with the commands (CLI11 would say that one is required)
  if (argc >= 2 && argv[1][0] != '-') {
    std::string names, best;
    int best_distance = 3;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
      if (sub->get_name() == argv[1]) {
        names.clear();
        break;
      }
      names += (names.empty() ? "" : ", ") + sub->get_name();
      if (const int d = sim::EditDistance(argv[1], sub->get_name()); d < best_distance)
        best = sub->get_name(), best_distance = d;
    }
    if (!names.empty()) {
      std::fprintf(stderr, "error: '%s' is not a command%s; the commands: %s (testbed --help)\n",
                   argv[1], best.empty() ? "" : (" (did you mean '" + best + "'?)").c_str(),
                   names.c_str());
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  if (profiles.size() > 1) {
    std::fprintf(stderr,
                 "error: --profile given %zu times: give one, its groups joined by commas "
                 "(--profile FILE:latency,servo)\n",
                 profiles.size());
    return 2;
  }
  if (!profiles.empty()) profile = profiles.front();

  // the frames' options: checked where they are given, and only with frames asked for
  sim::RenderOptions render_options;
  for (CLI::App* cmd : {run, batch}) {
    if (!cmd->parsed()) continue;
    const bool frames = render || render_all;
    for (const char* option :
         {"--cameras", "--fps", "--size", "--mp4", "--render-whole", "--render-dir"}) {
      if (!frames && cmd->count(option) > 0) {
        std::fprintf(stderr, "error: %s without --render%s: no frames to make\n", option,
                     cmd == batch ? " or --render-all" : "");
        return 2;
      }
    }
    const std::string wrong = ReadRenderOptions(size, cameras, mp4, &render_options);
    if (frames && !wrong.empty()) {
      std::fprintf(stderr, "error: %s\n", wrong.c_str());
      return 2;
    }
  }
  {
    render_options.fps = fps;
    render_options.dir = render_dir;
    render_options.mp4 = mp4;
    render_options.redraw_changed_only = !render_whole;
  }
  std::vector<std::string> render_args = {
      "--cameras", cameras, "--fps",        sim::Shortest(fps),
      "--size",    size,    "--render-dir", std::filesystem::absolute(render_dir).string()};
  if (mp4) render_args.push_back("--mp4");
  if (render_whole) render_args.push_back("--render-whole");

  if (*keys) {
    std::cout << sim::OutputKeysMarkdown();
    return 0;
  }
  try {
    // (a profile's setting gives way to --no-jitter, as to a --set)
    if (no_jitter) {
      for (const char* key : {"repetitions.jitter.time_s", "repetitions.jitter.amplitude_fraction",
                              "repetitions.jitter.direction_deg"}) {
        overrides.push_back(std::string("--no-jitter\t") + key + "=0");
      }
    }
    if (!profile.empty()) overrides = sim::WithProfile(sim::ReadProfile(profile), overrides);
    if (*resolved) {
      const sim::Scenario s = sim::LoadScenario(scenario_path, overrides);
      std::cout << sim::ResolvedText(s);
      return 0;
    }
    if (*run) {
      if (*seed_opt) overrides.push_back("--seed\tsimulation.seed=" + std::to_string(seed));
      const sim::Scenario s = sim::LoadScenario(scenario_path, overrides);
      sim::RunCommand command;
      command.force = force;
      command.quiet = quiet;
      command.options.out_dir = out_dir;
      command.options.rep = rep;
      command.options.render = render_options;
      command.options.render.enabled = render;
      command.options.write_timeseries = !no_timeseries;
      command.options.push_free = !no_push_free;
      command.options.timeseries_format = TimeseriesFormatNamed(timeseries_format);
      return sim::RunOnce(s, command);
    }
    if (*batch) {
      sim::BatchOptions options;
      options.scenarios = scenarios;
      options.reps = reps;
      options.jobs = jobs;
      options.out_dir = out_dir;
      options.overrides = overrides;
      for (const std::string& text : sweeps) options.sweep.push_back(sim::ParseSweep(text));
      if (!sweep_file.empty()) {
        for (auto& p : sim::ReadSweepFile(sweep_file)) options.sweep.push_back(p);
      }
      options.emit_jobs = emit_jobs;
      options.resume = resume;
      options.reuse = reuse;
      options.force = force;
      options.timeseries = !no_timeseries;
      options.push_free = !no_push_free;
      options.timeseries_format = TimeseriesFormatNamed(timeseries_format);
      if (render || render_all) {
        options.render_args = render_args;
        options.render = render_options;
        options.render.dir = std::filesystem::absolute(render_dir).string();
        options.render_all = render_all;
        options.render_dir = render_dir;
      }
      options.executable = SelfPath(argv[0]);
      return sim::RunBatch(options);
    }
    if (*summary) {
      std::printf("%s\n", sim::WriteBatchSummary(out_dir).c_str());
      return 0;
    }
    if (*report) {
      if (report->count("--render-dir") > 0 && !std::filesystem::is_directory(render_dir)) {
        std::fprintf(stderr, "note: --render-dir %s: no such folder: the report has no frames\n",
                     render_dir.c_str());
      }
      std::printf("%s\n", sim::WriteReport(out_dir, render_dir).c_str());
      return 0;
    }
    if (*check) {
      sim::GateOptions options{out_dir, baseline, junit, update, new_setup};
      std::string report;
      const int code = sim::CheckRegression(options, &report);
      std::printf("%s", report.c_str());
      return code;
    }
    if (*scene) {
      const sim::Scenario s = sim::LoadScenario(scenario_path, overrides);
      const controller::RobotModel robot = controller::LoadUrdf(s.robot.urdf, s.robot.tool_link);
      const std::string xml = sim::SceneXml(s, robot);
      if (scene_out.empty()) {
        std::cout << xml;
      } else {
        sim::WriteFileAtomic(scene_out, xml);
      }
      return 0;
    }
  } catch (const std::exception& e) {
    return sim::SayError(e);
  }
  return 1;
}
