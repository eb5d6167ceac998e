// Rendering benchmarks (Google Benchmark), at 1280x720 and 640x480, on case VI's scene at its start
// posture with a whole circle of ink and one push arrow (the heaviest frame of a run):
//   - MuJoCo's bare frame: mjv_updateScene + mjr_render + mjr_readPixels, nothing added;
//   - our frame without its PNG: FrameRenderer::Capture (state copy, scene, ink, arrows,
//   read-back);
//   - our frame as a run makes it: FrameRenderer::Render (with the overlay) and its PNG on the
//     writer thread, timed up to the last file written;
//   - the PNG encoding alone;
// and a rendered run (case VI, 3 s at 30 frames/s) against the bare time of its frames and against
// the same run with every frame drawn whole, which tools/bench.sh reads from these figures. They
// report; they do not fail.
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "controller/reference.h"
#include "controller/rigid_body.h"
#include "sim/experiment/run.h"
#include "sim/experiment/scenario_reader.h"
#include "sim/plant/plant_model.h"
#include "sim/plant/scene.h"
#include "sim/render/image.h"
#include "sim/render/offscreen.h"
#include "sim/render/renderer.h"
#include "tests/benchmarks/scratch.h"

namespace {

namespace fs = std::filesystem;

const std::string kSource = TESTBED_SOURCE_DIR;

// case VI's scene, as a run composes it, at its start posture
struct Scene {
  sim::Scenario scenario = sim::LoadScenario(kSource + "/scenarios/case_6.yaml");
  controller::RobotModel robot =
      controller::LoadUrdf(scenario.robot.urdf, scenario.robot.tool_link);
  sim::ModelPtr model;
  sim::DataPtr data;
  sim::InkTrail ink{0.0};
  std::vector<sim::PushArrow> pushes;

  Scene() {
    controller::RobotData rd(robot);
    controller::ForwardKinematics(robot, rd, scenario.robot.start_q);
    const Eigen::Vector3d p0 = controller::FramePose(rd, robot.tool).translation();
    const auto reference = controller::MakeReference(scenario.reference, p0);
    const sim::PlantModel plant =
        sim::ReadPlantModel(scenario.robot.urdf, scenario.robot.tool_link);
    model = sim::CompileXml(sim::ComposeSceneXml(plant, sim::SceneFor(scenario, robot)),
                            scenario.robot.urdf);
    data.reset(mj_makeData(model.get()));
    for (int i = 0; i < robot.n; ++i) data->qpos[i] = scenario.robot.start_q(i);
    mj_forward(model.get(), data.get());
    // the whole circle drawn, as in a run's last frames
    ink = sim::InkTrail(p0.z(), 0.001, sim::kRenderedInkSpacing);
    for (int k = 0; k <= 4000; ++k) {
      Eigen::Vector3d p, v;
      reference->Evaluate(reference->duration() * k / 4000.0, &p, &v);
      ink.Add(p);
    }
    pushes.push_back({Eigen::Vector3d(0.3, 0.0, 0.6), Eigen::Vector3d(0.0, 90.0, 0.0)});
  }
};

const Scene& TheScene() {
  static const Scene s;
  return s;
}

sim::RenderOptions Options(int width, int height, const fs::path& dir) {
  sim::RenderOptions o;
  o.enabled = true;
  o.dir = dir.string();
  o.width = width;
  o.height = height;
  return o;
}

void SizeArgs(benchmark::internal::Benchmark* b) {
  b->Args({1280, 720})->Args({640, 480})->Unit(benchmark::kMillisecond)->UseRealTime();
}

// MuJoCo alone: the same scene, camera and visual options, nothing added, read back
void BM_BareMujocoFrame(benchmark::State& state) {
  const Scene& s = TheScene();
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  std::unique_ptr<sim::OffscreenContext> context;
  try {
    context = std::make_unique<sim::OffscreenContext>(w, h);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  std::vector<uint8_t> rgb(static_cast<size_t>(w) * h * 3);
  mjvScene scene;
  mjvOption option;
  mjvCamera camera;
  mjrContext render;
  mjv_defaultScene(&scene);
  mjv_defaultOption(&option);
  mjv_defaultCamera(&camera);
  mjr_defaultContext(&render);
  mjv_makeScene(s.model.get(), &scene, s.model->ngeom + 12000);
  mjr_makeContext(s.model.get(), &render, mjFONTSCALE_150);
  mjr_setBuffer(mjFB_OFFSCREEN, &render);
  camera.type = mjCAMERA_FIXED;
  camera.fixedcamid = mj_name2id(s.model.get(), mjOBJ_CAMERA, "overview");
  const mjrRect viewport{0, 0, w, h};
  for (auto _ : state) {
    mjv_updateScene(s.model.get(), s.data.get(), &option, nullptr, &camera, mjCAT_ALL, &scene);
    mjr_render(viewport, &scene, &render);
    mjr_readPixels(rgb.data(), nullptr, viewport, &render);
    benchmark::DoNotOptimize(rgb.data());
  }
  mjr_freeContext(&render);
  mjv_freeScene(&scene);
}
BENCHMARK(BM_BareMujocoFrame)->Apply(SizeArgs);

// ours, without the PNG: copy of the state, scene, ink, arrows, read-back
void BM_OurFrameCapture(benchmark::State& state) {
  const Scene& s = TheScene();
  const fs::path dir = bench::Scratch("capture");
  sim::FrameRenderer r(s.model.get(), Options(state.range(0), state.range(1), dir), "VI",
                       dir.string());
  for (auto _ : state) {
    const sim::Image image = r.Capture(s.data.get(), "overview", s.pushes, s.ink);
    benchmark::DoNotOptimize(image.pixels.data());
  }
  r.Finish();
  state.counters["ink_segments"] = static_cast<double>(s.ink.size());
}
BENCHMARK(BM_OurFrameCapture)->Apply(SizeArgs);

// ours as a run makes them: 60 frames with the overlay, PNGs written on the writer thread,
// timed until the last file is on disk (per frame); each drawn whole (the state does not move
// between them, so a redraw where it changed would draw nothing: BM_RenderedRun times that)
void BM_OurFrameWritten(benchmark::State& state) {
  const Scene& s = TheScene();
  constexpr int kFrames = 60;
  for (auto _ : state) {
    state.PauseTiming();
    const fs::path dir = bench::Scratch("written");
    sim::RenderOptions whole = Options(state.range(0), state.range(1), dir);
    whole.redraw_changed_only = false;
    sim::FrameRenderer r(s.model.get(), whole, "VI", dir.string());
    state.ResumeTiming();
    for (int k = 0; k < kFrames; ++k) r.Render(s.data.get(), 1e-5, s.pushes, s.ink);
    r.Finish();
  }
  state.SetItemsProcessed(state.iterations() * kFrames);
  state.counters["frame_ms"] =
      benchmark::Counter(static_cast<double>(state.iterations() * kFrames) * 1e-3,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_OurFrameWritten)
    ->Args({1280, 720})
    ->Args({640, 480})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(2);

// the PNG encoding of one frame alone (at the writer thread's level)
void BM_PngEncode(benchmark::State& state) {
  const Scene& s = TheScene();
  const fs::path dir = bench::Scratch("png");
  sim::FrameRenderer r(s.model.get(), Options(state.range(0), state.range(1), dir), "VI",
                       dir.string());
  const sim::Image image = r.Capture(s.data.get(), "overview", s.pushes, s.ink);
  r.Finish();
  const std::string path = (dir / "frame.png").string();
  sim::PngSequenceWriter png(sim::kFramePngCompression);
  for (auto _ : state) png.Write(path, image.width, image.height, image.pixels.data());
}
BENCHMARK(BM_PngEncode)->Apply(SizeArgs);

// a rendered run: case VI for 3 s at 30 frames/s, 1280x720, the overview camera (91 frames);
// the same run without rendering is BM_UnrenderedRun
sim::Scenario ShortCaseSix() {
  return sim::LoadScenario(kSource + "/scenarios/case_6.yaml", {"simulation.duration_s=3"});
}

// whole: every frame drawn whole (--render-whole), else only where it changed (the default)
void RenderedRun(benchmark::State& state, bool whole) {
  const sim::Scenario s = ShortCaseSix();
  int frames = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const fs::path dir = bench::Scratch("run");
    sim::RunOptions o;
    o.write = false;
    o.render = Options(1280, 720, dir / "renders");
    o.render.redraw_changed_only = !whole;
    state.ResumeTiming();
    const sim::RunResult r = sim::RunScenario(s, o);
    benchmark::DoNotOptimize(r.summary.figures.circle_error_rms_m);
    state.PauseTiming();
    frames = 0;
    for (const auto& e : fs::recursive_directory_iterator(dir / "renders")) {
      frames += e.path().extension() == ".png";
    }
    state.ResumeTiming();
  }
  state.counters["frames"] = frames;
}
void BM_RenderedRun(benchmark::State& state) { RenderedRun(state, false); }
void BM_RenderedRunWhole(benchmark::State& state) { RenderedRun(state, true); }
BENCHMARK(BM_RenderedRun)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);
BENCHMARK(BM_RenderedRunWhole)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

void BM_UnrenderedRun(benchmark::State& state) {
  const sim::Scenario s = ShortCaseSix();
  sim::RunOptions o;
  o.write = false;
  for (auto _ : state) {
    const sim::RunResult r = sim::RunScenario(s, o);
    benchmark::DoNotOptimize(r.summary.figures.circle_error_rms_m);
  }
}
BENCHMARK(BM_UnrenderedRun)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

}  // namespace

int main(int argc, char** argv) { return bench::RunAndClean(argc, argv); }
