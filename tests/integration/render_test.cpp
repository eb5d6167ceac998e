// Off-screen rendering and the whiteboard drawing.
#include <GL/osmesa.h>
#include <gtest/gtest.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "sim/experiment/rollout.h"
#include "sim/experiment/run_summary.h"
#include "sim/experiment/scenario_reader.h"
#include "sim/plant/plant_model.h"
#include "sim/plant/scene.h"
#include "sim/render/offscreen.h"
#include "sim/render/renderer.h"
#include "sim/render/whiteboard.h"
#include "support/process.h"
#include "support/source_paths.h"

namespace sim {
namespace render_test {

namespace fs = std::filesystem;

const std::string kSource = testing_support::kSourceDir;

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Image ReadPng(const fs::path& path) {
  FILE* f = std::fopen(path.c_str(), "rb");
  EXPECT_NE(f, nullptr) << path;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, f);
  png_read_info(png, info);
  Image image(png_get_image_width(png, info), png_get_image_height(png, info));
  for (int y = 0; y < image.height; ++y) {
    png_read_row(png, image.pixels.data() + static_cast<size_t>(y) * image.width * 3, nullptr);
  }
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(f);
  return image;
}

struct Fixture {
  PlantModel plant = ReadPlantModel(kSource + "/models/iiwa14_pen.urdf", "pen_tip");
  ModelPtr model = CompileXml(ComposeSceneXml(plant, SceneParams{}), "scene");
  DataPtr data{mj_makeData(model.get())};
  Fixture() {
    const double q[7] = {0.0, 58.9, 0.0, -82.35, 0.0, 38.75, 0.0};
    for (int i = 0; i < 7; ++i) data->qpos[i] = q[i] * M_PI / 180.0;
    mj_forward(model.get(), data.get());
  }
};

// The scene's cameras as the scene file places them (sim/plant/scene.cpp), projected here with a
// pinhole of our own, not through MuJoCo's camera frames or the renderer's Project().
struct LookAt {
  Eigen::Vector3d pos, target;
  double fovy_deg;
};
const Eigen::Vector3d kBoard(0.61, 0.1, 0.008);  // SceneParams' board centre
const std::map<std::string, LookAt> kCameras = {
    {"overview", {{1.45, -1.1, 1.0}, {0.35, 0.02, 0.35}, 45.0}},
    {"side", {{0.45, -2.0, 0.5}, {0.45, 0.0, 0.45}, 45.0}},
    {"top", {kBoard + 2.5 * Eigen::Vector3d(0.5, 0.0, std::sqrt(3.0) / 2.0), kBoard, 14.0}}};

Eigen::Vector2d Pinhole(const LookAt& c, int width, int height, const Eigen::Vector3d& p) {
  const Eigen::Vector3d forward = (c.target - c.pos).normalized();
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d up = right.cross(forward);
  const Eigen::Vector3d d = p - c.pos;
  const double f = 0.5 * height / std::tan(0.5 * c.fovy_deg * M_PI / 180.0);
  return {0.5 * width + f * d.dot(right) / d.dot(forward),
          0.5 * height - f * d.dot(up) / d.dot(forward)};
}

// the renders of the measuring tests: 640 x 480
RenderOptions Vga() {
  RenderOptions options;
  options.width = 640;
  options.height = 480;
  return options;
}

TEST(Render, ThePenTipAppearsWhereTheCameraProjectsItAndTheFrameIsNotBlank) {
  Fixture f;
  RenderOptions options;
  options.width = 640;
  options.height = 480;
  options.cameras = {"side", "overview", "top"};
  FrameRenderer renderer(f.model.get(), options, "I",
                         (testing_support::TempPath("render_unit")).string());
  const int marker = mj_name2id(f.model.get(), mjOBJ_GEOM, VisualGeomName("marker", 0).c_str());
  ASSERT_GE(marker, 0);
  const Eigen::Vector3d p_tip = FindLink(f.model.get(), "pen_tip").position(f.data.get());
  for (const std::string camera : {"side", "overview", "top"}) {
    // the marker's pixels from a segmentation image: its lowest row is the pen tip
    const Image seg = renderer.Capture(f.data.get(), camera, {}, InkTrail(0.0), true);
    int lowest = -1;
    double column = 0.0;
    int count = 0;
    for (int y = 0; y < seg.height; ++y) {
      for (int x = 0; x < seg.width; ++x) {
        const Rgb c = seg.at(x, y);
        if (c.r + 256 * c.g != marker + 1) continue;
        if (y > lowest) lowest = y, column = 0.0, count = 0;
        if (y == lowest) column += x + 0.5, ++count;
      }
    }
    ASSERT_GT(count, 0) << camera << ": the marker is not in the picture";
    const Eigen::Vector2d expected =
        Pinhole(kCameras.at(camera), options.width, options.height, p_tip);
    // seen steeply from above (top), the lowest marker pixel is the near rim of the felt tip,
    // about 2 mm (4 pixels at this zoom) below the tip's centre
    const double tolerance = camera == "top" ? 5.0 : 3.0;
    EXPECT_NEAR(column / count, expected.x(), tolerance) << camera;
    EXPECT_NEAR(lowest + 0.5, expected.y(), tolerance) << camera;
    // the renderer's own projection (used for the overlays) agrees with ours
    const Eigen::Vector2d own = renderer.Project(f.data.get(), camera, p_tip);
    EXPECT_NEAR(own.x(), expected.x(), 0.5) << camera;
    EXPECT_NEAR(own.y(), expected.y(), 0.5) << camera;

    // the ordinary frame shows a scene, not a blank
    const Image frame = renderer.Capture(f.data.get(), camera, {}, InkTrail(0.0), false);
    std::set<int> colours;
    for (int y = 0; y < frame.height; y += 4) {
      for (int x = 0; x < frame.width; x += 4) {
        const Rgb c = frame.at(x, y);
        colours.insert(c.r << 16 | c.g << 8 | c.b);
      }
    }
    EXPECT_GT(colours.size(), 200u) << camera;
  }
}

// The red pixels of a push's arrow in a frame, along the arrow's direction on the screen: their
// first and last extent against the projections of its tail and its tip.
struct ArrowExtent {
  double tail, tip;  // pixels along the projected direction, from the projected tail
  double length;     // the projected length
  int pixels;
};

ArrowExtent MeasureArrow(const Image& frame, const Eigen::Vector2d& tail,
                         const Eigen::Vector2d& tip) {
  const Eigen::Vector2d axis = (tip - tail).normalized();
  const Eigen::Vector2d normal(-axis.y(), axis.x());
  ArrowExtent e{1e9, -1e9, (tip - tail).norm(), 0};
  for (int y = 0; y < frame.height; ++y) {
    for (int x = 0; x < frame.width; ++x) {
      const Rgb c = frame.at(x, y);
      if (c.r < 90 || c.r < 2.5 * c.g || c.r < 2.5 * c.b) continue;  // the arrow's red
      const Eigen::Vector2d d = Eigen::Vector2d(x + 0.5, y + 0.5) - tail;
      if (std::abs(d.dot(normal)) > 25.0) continue;
      e.tail = std::min(e.tail, d.dot(axis));
      e.tip = std::max(e.tip, d.dot(axis));
      ++e.pixels;
    }
  }
  return e;
}

TEST(Render, APushArrowEndsAtItsPointOfApplicationFourMillimetresANewton) {
  Fixture f;
  const RenderOptions options = Vga();
  FrameRenderer renderer(f.model.get(), options, "I", testing_support::TempPath("arrow").string());
  // a point in free space beside the arm, seen whole by the overview camera
  PushArrow push;
  push.point = Eigen::Vector3d(0.9, -0.3, 0.7);
  for (const Eigen::Vector3d force :
       {Eigen::Vector3d(40, 40, -40), Eigen::Vector3d(0, 0, -60), Eigen::Vector3d(-50, -50, 0)}) {
    push.force = force;
    const Image frame = renderer.Capture(f.data.get(), "overview", {push}, InkTrail(0.0));
    const LookAt& camera = kCameras.at("overview");
    const Eigen::Vector2d tail =
        Pinhole(camera, options.width, options.height, push.point - 0.004 * force);
    const Eigen::Vector2d tip = Pinhole(camera, options.width, options.height, push.point);
    const ArrowExtent e = MeasureArrow(frame, tail, tip);
    ASSERT_GT(e.pixels, 50) << force.transpose();
    ASSERT_GT(e.length, 60.0) << force.transpose();
    EXPECT_NEAR(e.tail, 0.0, 4.0) << force.transpose();
    EXPECT_NEAR(e.tip, e.length, 4.0) << force.transpose();
  }
}

// the overlay's text keeps its share of the frame: 150 % at 720 pixels high (the main job's), in
// proportion elsewhere within MuJoCo's sizes; on a 640x360 frame the caption leaves most of it
TEST(Render, TheOverlaysTextKeepsItsShareOfTheFrame) {
  EXPECT_EQ(OverlayFontScale(720), mjFONTSCALE_150);
  EXPECT_EQ(OverlayFontScale(1080), mjFONTSCALE_200);
  EXPECT_EQ(OverlayFontScale(480), mjFONTSCALE_100);
  EXPECT_EQ(OverlayFontScale(360), mjFONTSCALE_50);
  EXPECT_EQ(OverlayFontScale(120), mjFONTSCALE_50);
  EXPECT_EQ(OverlayFontScale(4320), mjFONTSCALE_300);
  Fixture f;
  RenderOptions options;
  options.width = 640;
  options.height = 360;
  FrameRenderer renderer(f.model.get(), options, "V", testing_support::TempPath("small").string());
  renderer.SetCaption(
      {{"law", "Voigt: Md 2, Cd 60, Kd 100"}, {"levels", "tip position > joint 1 wag > Voigt"}});
  const Image frame = renderer.Capture(f.data.get(), "overview", {}, InkTrail(0.0));
  const Image bare = [&] {
    FrameRenderer plain(f.model.get(), options, "V", testing_support::TempPath("small").string());
    return plain.Capture(f.data.get(), "overview", {}, InkTrail(0.0));
  }();
  // the pixels the caption's two lines changed (their rows, and the box widened for the longest):
  // at 150 % about a quarter of this frame (53 000 pixels), in proportion about a ninth
  int covered = 0;
  for (size_t i = 0; i < frame.pixels.size(); i += 3) {
    covered += frame.pixels[i] != bare.pixels[i] || frame.pixels[i + 1] != bare.pixels[i + 1] ||
               frame.pixels[i + 2] != bare.pixels[i + 2];
  }
  EXPECT_GT(covered, 0);
  EXPECT_LT(covered, frame.width * frame.height / 6) << covered;
  // at 320 x 180 (the font no smaller) the caption's lines would cover most of the frame: the
  // case, the time and the error alone
  options.width = 320;
  options.height = 180;
  // (one renderer at a time: each draws in the GL context it made)
  const Image small = [&] {
    FrameRenderer thumbnail(f.model.get(), options, "V",
                            testing_support::TempPath("small").string());
    thumbnail.SetCaption(
        {{"law", "Voigt: Md 2, Cd 60, Kd 100"}, {"levels", "tip position > joint 1 wag > Voigt"}});
    return thumbnail.Capture(f.data.get(), "overview", {}, InkTrail(0.0));
  }();
  const Image uncaptioned = [&] {
    FrameRenderer plain(f.model.get(), options, "V", testing_support::TempPath("small").string());
    return plain.Capture(f.data.get(), "overview", {}, InkTrail(0.0));
  }();
  EXPECT_TRUE(small.pixels == uncaptioned.pixels);
}

// The desired circle is drawn on the board where the camera projects it, and the overlay carries
// the law and the levels.
TEST(Render, TheDesiredCircleShowsOnTheBoardAndTheOverlayNamesTheLawAndTheLevels) {
  Fixture f;
  const RenderOptions options = Vga();
  FrameRenderer renderer(f.model.get(), options, "I", testing_support::TempPath("circle").string());
  const Image bare = renderer.Capture(f.data.get(), "top", {}, InkTrail(0.0));
  std::vector<Eigen::Vector3d> circle;  // the circle of case I: centre (0.61, 0.1), radius 0.1 m
  for (int k = 0; k <= 360; ++k) {
    const double a = k * M_PI / 180.0;
    circle.emplace_back(0.61 + 0.1 * std::cos(a), 0.1 + 0.1 * std::sin(a), 0.008);
  }
  renderer.SetDesiredPath(circle);
  const Image drawn = renderer.Capture(f.data.get(), "top", {}, InkTrail(0.0));
  int darker = 0, seen = 0;
  for (int k = 0; k < 360; k += 6) {
    const Eigen::Vector2d p = Pinhole(kCameras.at("top"), options.width, options.height, circle[k]);
    const int x = static_cast<int>(p.x()), y = static_cast<int>(p.y());
    const Rgb before = bare.at(x, y);
    if (before.r < 200) continue;  // the arm hides the board here
    ++seen;
    int least = 255;  // the darkest pixel within one of the projection
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) least = std::min<int>(least, drawn.at(x + dx, y + dy).r);
    }
    darker += least < before.r - 60;
  }
  ASSERT_GT(seen, 30);
  EXPECT_GT(darker, 0.9 * seen) << darker << " of " << seen;

  // the overlay: two more lines of text make its box taller
  auto box_rows = [](const Image& image) {
    int rows = 0;  // rows of the top-left corner whose pixels differ from the plain frame's
    for (int y = 0; y < image.height / 2; ++y) rows += image.at(12, y).r < 110;
    return rows;
  };
  const int plain = box_rows(drawn);
  renderer.SetCaption({{"law", "Maxwell: Md 2, Cd 60, Kd 100"}, {"levels", "tip position"}});
  const int captioned = box_rows(renderer.Capture(f.data.get(), "top", {}, InkTrail(0.0)));
  EXPECT_GT(captioned, plain + 30) << plain << " -> " << captioned;
}

TEST(Render, TheCaptionOfACaseNamesItsLawWithItsCoefficientsAndItsLevelsInOrder) {
  const Scenario six = LoadScenario(kSource + "/scenarios/case_6.yaml");
  const auto caption = FrameCaption(six);
  ASSERT_EQ(caption.size(), 2u);
  EXPECT_EQ(caption[0],
            std::make_pair(std::string("law"), std::string("Maxwell: Md 2, Cd 60, Kd 100")));
  EXPECT_EQ(caption[1], std::make_pair(std::string("levels"),
                                       std::string("tip position > joint 1 wag > Maxwell")));
  const Scenario three = LoadScenario(kSource + "/scenarios/case_3.yaml",
                                      {"tasks.1.Kd=[100, 100, 100, 100, 100, 100, 50]"});
  EXPECT_EQ(FrameCaption(three)[0].second, "Voigt: Md 2, Cd 60, Kd [100 100 100 100 100 100 50]");
  EXPECT_EQ(FrameCaption(LoadScenario(kSource + "/scenarios/case_1.yaml"))[0].second,
            "none: the arm stiff");
}

std::string RunCommand(const std::string& args) {
  return std::string(testing_support::kTestbedBinary) + " run " + kSource +
         "/scenarios/case_1.yaml --quiet " + args;
}

// (the second time with one rasterizer thread, as a batch renders runs side by side: OSMesa's
// llvmpipe splits a frame into tiles among its threads, the pixels do not depend on how many)
TEST(Render, RenderingTwiceGivesTheSameBytesAndNeverChangesTheSimulation) {
  const fs::path a = testing_support::TempPath("render_a"),
                 b = testing_support::TempPath("render_b"),
                 plain = testing_support::TempPath("render_plain");
  for (const fs::path& p : {a, b, plain}) fs::remove_all(p);
  const std::string common = " --set simulation.duration_s=0.4 --set circle.duration_s=17.3";
  const std::string render = " --render --fps 10 --size 320x240 --cameras overview,board";
  ASSERT_EQ(std::system(RunCommand("--out " + (a / "results").string() + common + render +
                                   " --render-dir " + (a / "renders").string())
                            .c_str()),
            0);
  ASSERT_EQ(std::system(("LP_NUM_THREADS=1 " +
                         RunCommand("--out " + (b / "results").string() + common + render +
                                    " --render-dir " + (b / "renders").string()))
                            .c_str()),
            0);
  ASSERT_EQ(std::system(RunCommand("--out " + (plain / "results").string() + common).c_str()), 0);
  int frames = 0;
  for (const auto& e : fs::recursive_directory_iterator(a / "renders")) {
    if (e.path().extension() != ".png") continue;
    ++frames;
    const fs::path twin = b / "renders" / fs::relative(e.path(), a / "renders");
    EXPECT_EQ(Slurp(e.path()), Slurp(twin)) << e.path();
  }
  EXPECT_EQ(frames, 2 * 4);  // 0.4 s at 10 fps, two cameras
  // the sky behind the arm: the skybox's gradient (a scene compiled for frames has its textures),
  // not the black of an empty background
  const Image first = ReadPng(a / "renders" / "case_I" / "overview" / "frame_00000.png");
  double sky = 0.0;
  for (int x = 0; x < first.width; ++x) sky += first.pixels[3 * x + 2];
  EXPECT_GT(sky / first.width, 120.0) << "the top row's mean blue";
  EXPECT_TRUE(fs::exists(a / "renders" / "case_I" / "board" / "frame_00003.png"));
  EXPECT_EQ(Slurp(a / "results/case_I/rep_00/timeseries.csv"),
            Slurp(plain / "results/case_I/rep_00/timeseries.csv"));
  // the rendering's wall time is its own: the simulation's (and its real-time factor) leave
  // it out, so a rendered run's simulation time is that of a run without frames
  const RunSummary rendered = ReadRunSummary((a / "results/case_I/rep_00/summary.json").string());
  const RunSummary bare = ReadRunSummary((plain / "results/case_I/rep_00/summary.json").string());
  EXPECT_EQ(bare.render_wall_time_s, 0.0);
  EXPECT_GT(rendered.render_wall_time_s, 0.05);  // an OSMesa context and eight frames
  EXPECT_LT(rendered.wall_time_s, rendered.render_wall_time_s);
  EXPECT_NEAR(rendered.realtime_factor, 0.4 / rendered.wall_time_s, 1e-6);
}

// Between two frames of an unchanged scene nothing is drawn again: the scene under the text is
// put back from its copy (the text, blended anew, is not blended over the last), and the frame is
// the same bytes as the one before. Where the text's box then shrinks (a shorter circle error),
// the frame is still the one drawn whole.
TEST(Render, AnUnchangedSceneIsNotDrawnAgainAndTheTextIsBlendedOverTheSceneOnly) {
  Fixture f;
  RenderOptions options = Vga();
  const fs::path dir = testing_support::TempPath("backdrop");
  fs::remove_all(dir);
  const auto frame = [](const fs::path& d, int k) {
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%05d.png", k);
    return Slurp(d / "overview" / name);
  };
  {
    FrameRenderer renderer(f.model.get(), options, "I", (dir / "part").string());
    for (int k = 0; k < 3; ++k) renderer.Render(f.data.get(), 12345.6e-6, {}, InkTrail(0.0));
    EXPECT_DOUBLE_EQ(renderer.redrawn_share(), 1.0 / 3.0);     // the first frame alone
    renderer.Render(f.data.get(), 1.0e-6, {}, InkTrail(0.0));  // the text's box narrower
    renderer.Finish();
  }
  EXPECT_EQ(frame(dir / "part", 1), frame(dir / "part", 0));
  EXPECT_EQ(frame(dir / "part", 2), frame(dir / "part", 0));
  options.redraw_changed_only = false;
  {
    FrameRenderer renderer(f.model.get(), options, "I", (dir / "whole").string());
    renderer.Render(f.data.get(), 12345.6e-6, {}, InkTrail(0.0));
    renderer.Render(f.data.get(), 1.0e-6, {}, InkTrail(0.0));
    renderer.Finish();
  }
  EXPECT_EQ(frame(dir / "part", 0), frame(dir / "whole", 0));
  EXPECT_TRUE(frame(dir / "part", 3) == frame(dir / "whole", 1)) << "the narrower text's frame";
}

// MuJoCo's renderer at 320 x 240 on the fixture's scene from the overview camera, called here
// directly (not through the FrameRenderer): the scene, with room for 100 geoms more
struct DirectRendering {
  static constexpr int kWidth = 320, kHeight = 240;
  Fixture f;
  const OffscreenContext context{kWidth, kHeight};
  mjvScene scn;
  mjvOption option;
  mjvCamera camera;
  mjrContext con;
  const mjrRect viewport{0, 0, kWidth, kHeight};
  DirectRendering() {
    mjv_defaultScene(&scn);
    mjv_defaultOption(&option);
    mjv_defaultCamera(&camera);
    mjr_defaultContext(&con);
    mjv_makeScene(f.model.get(), &scn, f.model->ngeom + 100);
    mjr_makeContext(f.model.get(), &con, mjFONTSCALE_100);
    mjr_setBuffer(mjFB_OFFSCREEN, &con);
    camera.type = mjCAMERA_FIXED;
    camera.fixedcamid = mj_name2id(f.model.get(), mjOBJ_CAMERA, "overview");
    mjv_updateScene(f.model.get(), f.data.get(), &option, nullptr, &camera, mjCAT_ALL, &scn);
  }
  ~DirectRendering() {
    mjr_freeContext(&con);
    mjv_freeScene(&scn);
  }
  std::vector<uint8_t> Pixels() {
    std::vector<uint8_t> rgb(static_cast<size_t>(kWidth) * kHeight * 3);
    mjr_readPixels(rgb.data(), nullptr, viewport, &con);
    return rgb;
  }
  FrameBuffers Buffers() const {
    return {con.offFBO, con.offColor, kWidth, kHeight, con.shadowFBO, con.shadowSize};
  }
};

// A redraw confined to a rectangle (sim/render/gl_clip.h) changes the pixels of the rectangle, each
// as the whole frame has it, and no pixel outside it: every geom recoloured, redrawn in
// rectangles that cut through the arm, the board and the table, at even and odd offsets.
// (Mesa 22.3's llvmpipe, with 4x multisampling, writes half the samples of the column left of and
// the row below a scissor rectangle wherever a triangle or a line crosses them.)
TEST(Render, ARedrawInARectangleChangesItsPixelsAndNoOthers) {
  DirectRendering r;
  ASSERT_TRUE(Intercepting()) << "MuJoCo takes its GL functions through gl_clip";
  ASSERT_GT(r.f.model->vis.quality.offsamples, 1) << "the frames are multisampled";
  std::vector<mjvGeom> plain(r.scn.geoms, r.scn.geoms + r.scn.ngeom), recoloured = plain;
  for (mjvGeom& g : recoloured) {
    for (int k = 0; k < 3; ++k) g.rgba[k] = 1.0f - 0.8f * g.rgba[k];
  }
  const auto draw = [&](const std::vector<mjvGeom>& geoms) {
    std::copy(geoms.begin(), geoms.end(), r.scn.geoms);
    mjr_render(r.viewport, &r.scn, &r.con);
  };
  draw(plain);
  const std::vector<uint8_t> before = r.Pixels();
  draw(recoloured);
  const std::vector<uint8_t> after = r.Pixels();
  ASSERT_NE(before, after);
  const FrameBuffers buffers = r.Buffers();
  Backdrop edges;
  const std::vector<Capsule> no_casters;  // (the shadows as they were)
  for (const PixelRect& rect : {PixelRect{100, 60, 220, 180}, PixelRect{101, 33, 187, 97},
                                PixelRect{0, 0, 160, 121}, PixelRect{57, 90, 320, 200}}) {
    SCOPED_TRACE(testing::Message() << "columns " << rect.x0 << "-" << rect.x1 << ", rows "
                                    << rect.y0 << "-" << rect.y1);
    draw(plain);
    std::copy(recoloured.begin(), recoloured.end(), r.scn.geoms);
    {
      const RedrawOnly only(rect, buffers, no_casters, &edges);
      mjr_render(r.viewport, &r.scn, &r.con);
    }
    const std::vector<uint8_t> redrawn = r.Pixels();
    int outside = 0, inside = 0, changed = 0;
    for (int y = 0; y < r.kHeight; ++y) {
      for (int x = 0; x < r.kWidth; ++x) {
        const size_t i = (static_cast<size_t>(y) * r.kWidth + x) * 3;
        const bool in = x >= rect.x0 && x < rect.x1 && y >= rect.y0 && y < rect.y1;
        const std::vector<uint8_t>& expected = in ? after : before;
        if (!std::equal(expected.begin() + i, expected.begin() + i + 3, redrawn.begin() + i)) {
          ++(in ? inside : outside);
        }
        changed += in && !std::equal(before.begin() + i, before.begin() + i + 3, after.begin() + i);
      }
    }
    EXPECT_EQ(outside, 0) << "pixels outside the rectangle changed";
    EXPECT_EQ(inside, 0) << "pixels inside it are not the whole frame's";
    EXPECT_GT(changed, rect.area() / 2) << "(the recolouring shows in the rectangle)";
  }
  edges.Release();
}

// Inside a redraw's rectangle the line width and the lighting that MuJoCo sets around each line
// geom reach GL only when something is drawn (sim/render/gl_clip.h): lines of four widths, lit
// geoms between them, drawn in a rectangle over the whole frame, are the frame drawn whole, and GL
// is left with the width and the lighting that the whole frame leaves it.
TEST(Render, LinesRedrawnInARectangleHaveTheWidthsAndTheLightingOfTheWholeFrame) {
  DirectRendering r;
  ASSERT_TRUE(Intercepting()) << "MuJoCo takes its GL functions through gl_clip";
  // lines across the board, 1 to 4 pixels wide, and after every fifth a lit sphere
  const float line_rgba[4] = {0.1f, 0.2f, 0.8f, 1.0f}, ball_rgba[4] = {0.9f, 0.5f, 0.1f, 1.0f};
  for (int i = 0; i < 40; ++i) {
    mjvGeom* g = r.scn.geoms + r.scn.ngeom++;
    const double y = -0.1 + 0.005 * i;
    mjv_initGeom(g, mjGEOM_LINE, nullptr, nullptr, nullptr, line_rgba);
    mjv_makeConnector(g, mjGEOM_LINE, 1 + i % 4, 0.5, y, 0.01, 0.75, y + 0.05, 0.01);
    g->category = mjCAT_DECOR;
    if (i % 5 == 4) {
      g = r.scn.geoms + r.scn.ngeom++;
      const mjtNum size[3] = {0.012, 0, 0}, pos[3] = {0.45, y, 0.05};
      mjv_initGeom(g, mjGEOM_SPHERE, size, pos, nullptr, ball_rgba);
      g->category = mjCAT_DECOR;
    }
  }
  const auto get_floats =
      reinterpret_cast<void (*)(GLenum, GLfloat*)>(OSMesaGetProcAddress("glGetFloatv"));
  const auto is_enabled =
      reinterpret_cast<GLboolean (*)(GLenum)>(OSMesaGetProcAddress("glIsEnabled"));
  const auto state = [&] {
    GLfloat width = 0.0f;
    get_floats(GL_LINE_WIDTH, &width);
    return std::make_pair(width, is_enabled(GL_LIGHTING));
  };
  mjr_render(r.viewport, &r.scn, &r.con);
  const std::vector<uint8_t> whole = r.Pixels();
  const auto whole_state = state();
  // the same frame recoloured (its shadows as they are), then redrawn in its own colours
  const std::vector<mjvGeom> plain(r.scn.geoms, r.scn.geoms + r.scn.ngeom);
  for (int i = 0; i < r.scn.ngeom; ++i) {
    for (int k = 0; k < 3; ++k) r.scn.geoms[i].rgba[k] = 1.0f - 0.8f * r.scn.geoms[i].rgba[k];
  }
  mjr_render(r.viewport, &r.scn, &r.con);
  ASSERT_NE(r.Pixels(), whole);
  std::copy(plain.begin(), plain.end(), r.scn.geoms);
  const FrameBuffers buffers = r.Buffers();
  Backdrop edges;
  const std::vector<Capsule> no_casters;
  {
    const RedrawOnly only(PixelRect{0, 0, r.kWidth, r.kHeight}, buffers, no_casters, &edges);
    mjr_render(r.viewport, &r.scn, &r.con);
  }
  EXPECT_TRUE(r.Pixels() == whole)
      << "the lines redrawn in the rectangle are not the whole frame's";
  EXPECT_EQ(state(), whole_state) << "GL's line width and lighting after the redraw";
  edges.Release();
}

// A frame redraws only what changed since the frame before (sim/render/damage.h): the arm, its
// shadow, the ink, the arrows, the hands, the text. Every frame is the frame drawn whole, to the
// byte: case VI (the wag, a push's arrow from 2.72 s, the ink growing, the arm's shadow on the
// table and the board), a hand pressing the elbow (a translucent sphere and its shadow), and
// case V with the pen on the board from the top camera.
TEST(Render, AFrameRedrawnWhereItChangedIsTheFrameDrawnWhole) {
  struct Run {
    std::string scenario, settings;
    int frames;
  };
  // at 1280 x 720 the text lies apart from the arm (its backdrop is put back), at 640 x 360 they
  // overlap (the scene under the text is drawn again)
  const std::vector<Run> runs = {
      {"case_6.yaml",
       "--set simulation.duration_s=3.4 --set circle.duration_s=17.3 --size 1280x720", 34},
      {"human/press_maxwell.yaml", "--set simulation.duration_s=3.0 --size 640x360", 30},
      // the pen on the board (its ink where it touches), seen from above
      {"case_5.yaml",
       "--set simulation.duration_s=2.0 --set board.contact=true --cameras top --size 640x360",
       20}};
  for (const Run& r : runs) {
    SCOPED_TRACE(r.scenario);
    const fs::path dir = testing_support::TempPath("render_in_part");
    fs::remove_all(dir);
    for (const char* way : {"part", "whole"}) {
      const auto run = testing_support::Shell(
          std::string(testing_support::kTestbedBinary) + " run " + kSource + "/scenarios/" +
          r.scenario + " --quiet " + r.settings + " --render --fps 10 --out " +
          (dir / way / "results").string() + " --render-dir " + (dir / way / "renders").string() +
          (std::string(way) == "whole" ? " --render-whole" : ""));
      ASSERT_EQ(run.code, 0) << run.output;
    }
    int frames = 0;
    for (const auto& e : fs::recursive_directory_iterator(dir / "part" / "renders")) {
      if (e.path().extension() != ".png") continue;
      ++frames;
      const fs::path whole =
          dir / "whole" / "renders" / fs::relative(e.path(), dir / "part" / "renders");
      EXPECT_TRUE(Slurp(e.path()) == Slurp(whole)) << e.path() << " differs from " << whole;
    }
    EXPECT_EQ(frames, r.frames);
    const auto summary = [&](const char* way) {
      for (const auto& e : fs::recursive_directory_iterator(dir / way / "results")) {
        if (e.path().filename() == "summary.json") return ReadRunSummary(e.path().string());
      }
      return RunSummary{};
    };
    EXPECT_EQ(summary("whole").render_redrawn_share, 1.0);
    // the part redrawn: the first frame whole, then the arm and its shadow (a fifth to a third of
    // the frame at 1280 x 720; at 640 x 360 the text is as large and lies over the arm)
    const double share = summary("part").render_redrawn_share;
    EXPECT_GT(share, 0.05);
    EXPECT_LT(share, 0.75);
  }
}

// --mp4: a video of each camera beside its frames, one video frame per PNG (tools/setup.sh
// installs ffmpeg), encoded as the frames are made: the same bytes as ffmpeg makes of the PNGs
// converted to YUV 4:2:0 each whole, and the pictures of the PNGs within x264's loss
TEST(Render, Mp4AssemblesOneVideoPerCameraFromItsFrames) {
  const fs::path dir = testing_support::TempPath("render_mp4");
  constexpr int w = 320, h = 240, frames = 4;  // 0.4 s at 10 fps
  const auto run = testing_support::Shell(
      RunCommand("--out " + (dir / "results").string() +
                 " --set simulation.duration_s=0.4 --render --fps 10 --size 320x240 --mp4"
                 " --cameras overview,top --render-dir " +
                 (dir / "renders").string()));
  ASSERT_EQ(run.code, 0) << run.output;
  for (const char* camera : {"overview", "top"}) {
    SCOPED_TRACE(camera);
    const fs::path video = dir / "renders/case_I" / (std::string(camera) + ".mp4");
    ASSERT_TRUE(fs::exists(video)) << video << "\n" << run.output;
    const auto probe = testing_support::Shell(
        "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
        "stream=nb_read_frames,width,height,pix_fmt,color_space,color_range -of csv=p=0 '" +
        video.string() + "'");
    EXPECT_EQ(probe.code, 0) << probe.output;
    EXPECT_EQ(probe.output, "320,240,yuv420p,tv,smpte170m,4\n");
    // the PNGs, each converted whole
    const fs::path yuv = dir / (std::string(camera) + ".yuv");
    std::string converted;
    for (int k = 0; k < frames; ++k) {
      char name[32];
      std::snprintf(name, sizeof(name), "frame_%05d.png", k);
      const Image png = ReadPng(dir / "renders/case_I" / camera / name);
      ASSERT_EQ(png.width, w);
      Yuv420Frames whole(w, h);
      const std::vector<uint8_t>& planes = whole.Convert(png.pixels);
      converted.append(planes.begin(), planes.end());
    }
    std::ofstream(yuv, std::ios::binary) << converted;
    const fs::path again = dir / (std::string(camera) + "_from_its_pngs.mp4");
    const auto encoded = testing_support::Shell(
        "ffmpeg -loglevel error -y -f rawvideo -pix_fmt yuv420p -s 320x240 -framerate 10 -i '" +
        yuv.string() +
        "' -c:v libx264 -preset veryfast -threads 1 -colorspace smpte170m -color_range tv "
        "-f mp4 '" +
        again.string() + "'");
    ASSERT_EQ(encoded.code, 0) << encoded.output;
    EXPECT_TRUE(testing_support::Slurp(video.string()) == testing_support::Slurp(again.string()));
    // the video's pictures, decoded, against the frames': x264's loss alone
    const fs::path decoded = dir / (std::string(camera) + "_decoded.yuv");
    ASSERT_EQ(testing_support::Shell("ffmpeg -loglevel error -y -i '" + video.string() +
                                     "' -f rawvideo -pix_fmt yuv420p '" + decoded.string() + "'")
                  .code,
              0);
    const std::string pictures = Slurp(decoded);
    ASSERT_EQ(pictures.size(), converted.size());
    double squares = 0.0;
    for (size_t i = 0; i < pictures.size(); ++i) {
      const double e = static_cast<uint8_t>(pictures[i]) - static_cast<uint8_t>(converted[i]);
      squares += e * e;
    }
    const double psnr = 10.0 * std::log10(255.0 * 255.0 * pictures.size() / squares);
    EXPECT_GT(psnr, 38.0);
  }
  fs::remove_all(dir);
}

// an ffmpeg that fails half-way (here one that writes a few bytes and exits 1) leaves the last
// video as it was and nothing half-written beside it; new frames without a video remove it
TEST(Render, AFailedVideoLeavesTheLastOneAsItWas) {
  const fs::path dir = testing_support::TempPath("render_mp4_failed");
  fs::remove_all(dir);
  const std::string run = RunCommand("--force --out " + (dir / "results").string() +
                                     " --set simulation.duration_s=0.2 --render --fps 10"
                                     " --size 160x120 --mp4 --render-dir " +
                                     (dir / "renders").string());
  ASSERT_EQ(testing_support::Shell(run).code, 0);
  const fs::path video = dir / "renders/case_I/overview.mp4";
  ASSERT_TRUE(fs::exists(video));
  const std::string good = testing_support::Slurp(video.string());
  fs::create_directories(dir / "bin");
  {
    std::ofstream fake(dir / "bin/ffmpeg");
    fake << "#!/bin/sh\nfor last; do :; done\nprintf broken > \"$last\"\nexit 1\n";
  }
  fs::permissions(dir / "bin/ffmpeg", fs::perms::owner_all);
  const auto failed =
      testing_support::Shell("PATH=" + (dir / "bin").string() + ":\"$PATH\" " + run);
  EXPECT_NE(failed.output.find("ffmpeg failed for overview"), std::string::npos) << failed.output;
  EXPECT_TRUE(testing_support::Slurp(video.string()) == good) << "the last video was replaced";
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir / "renders/case_I"))
    files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"overview", "overview.mp4"}));
  // new frames without --mp4: the last video, of other frames, goes with them
  const std::string frames_only =
      run.substr(0, run.find(" --mp4")) + run.substr(run.find(" --mp4") + 6);
  ASSERT_EQ(testing_support::Shell(frames_only).code, 0);
  EXPECT_FALSE(fs::exists(video));
  fs::remove_all(dir);
}

// a rendered run owns its cameras' folders: those an earlier run into the same results folder
// drew and this one does not are removed with their videos (their run.json would name this run);
// another run's, rendered into the same place, are left as they are
TEST(Render, ARunRemovesTheCamerasItsEarlierSelfDrewAndItDoesNot) {
  const fs::path dir = testing_support::TempPath("render_cameras");
  fs::remove_all(dir);
  auto run = [&](const std::string& results, const std::string& cameras) {
    return RunCommand("--force --out " + (dir / results).string() +
                      " --set simulation.duration_s=0.2 --render --fps 10 --size 160x120 " +
                      "--cameras " + cameras + " --render-dir " + (dir / "renders").string());
  };
  ASSERT_EQ(testing_support::Shell(run("other", "side")).code, 0);
  ASSERT_EQ(testing_support::Shell(run("results", "overview,board --mp4")).code, 0);
  const fs::path frames = dir / "renders/case_I";
  ASSERT_TRUE(fs::exists(frames / "board" / "frame_00000.png"));
  ASSERT_TRUE(fs::exists(frames / "board.mp4"));
  ASSERT_TRUE(fs::exists(frames / "side" / "frame_00000.png"));
  ASSERT_EQ(testing_support::Shell(run("results", "overview")).code, 0);
  EXPECT_TRUE(fs::exists(frames / "overview" / "frame_00000.png"));
  EXPECT_FALSE(fs::exists(frames / "board")) << "the run before's camera";
  EXPECT_FALSE(fs::exists(frames / "board.mp4")) << "and its video";
  EXPECT_TRUE(fs::exists(frames / "side" / "frame_00000.png")) << "another run's camera";
  // and the same where the results folder was reached by another path (a link)
  fs::create_directory_symlink(dir / "results", dir / "link");
  ASSERT_EQ(testing_support::Shell(run("link", "overview,board")).code, 0);
  ASSERT_TRUE(fs::exists(frames / "board" / "frame_00000.png"));
  ASSERT_EQ(testing_support::Shell(run("results", "overview")).code, 0);
  EXPECT_FALSE(fs::exists(frames / "board")) << "the run before's camera, through the link";
  fs::remove_all(dir);
}

// a sequence replaces the last one whole: a shorter run leaves none of a longer one's frames
// behind, and a run killed while it renders leaves the last sequence as it was
TEST(Render, ASequenceReplacesTheLastOneWhole) {
  const fs::path dir = testing_support::TempPath("render_replace");
  fs::remove_all(dir);
  auto run = [&](double duration) {
    return RunCommand("--force --out " + (dir / "results").string() +
                      " --set simulation.duration_s=" + std::to_string(duration) +
                      " --render --fps 10 --size 160x120 --render-dir " +
                      (dir / "renders").string());
  };
  const fs::path frames = dir / "renders/case_I/overview";
  auto listing = [&] {
    std::map<std::string, std::string> out;
    for (const auto& e : fs::directory_iterator(frames))
      out[e.path().filename().string()] = testing_support::Slurp(e.path());
    return out;
  };
  ASSERT_EQ(testing_support::Shell(run(0.4)).code, 0);
  ASSERT_EQ(listing().size(), 4u + 1u);  // and run.json: which run the frames are of
  const nlohmann::json made_by = nlohmann::json::parse(listing().at("run.json"));
  EXPECT_EQ(made_by.at("run").get<std::string>(),
            fs::absolute(dir / "results" / "case_I" / "rep_00").lexically_normal().string());
  EXPECT_EQ(
      made_by.at("seed"),
      testing_support::ReadJson(dir / "results" / "case_I" / "rep_00" / "summary.json").at("seed"));
  ASSERT_EQ(testing_support::Shell(run(0.2)).code, 0);
  const auto two = listing();
  EXPECT_EQ(two.size(), 2u + 1u);
  // killed while it renders a run of 17 s and encodes its video (once its frames have begun):
  // the two frames stay, nothing else beside them once the next run has cleared what it left
  const auto killed = testing_support::Shell(
      run(17.3) + " --mp4 & pid=$!; for i in $(seq 300); do [ -e '" +
      (dir / "renders/case_I").string() + "'/.overview.tmp-$pid/frame_00002.png ] && break; " +
      "sleep 0.1; done; kill -KILL $pid; wait $pid");
  EXPECT_EQ(killed.code, 128 + 9) << killed.output;
  EXPECT_TRUE(listing() == two);
  ASSERT_EQ(testing_support::Shell(run(0.2)).code, 0);  // and the next run cleans up after it
  auto entries = [&] {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir / "renders/case_I"))
      out.push_back(e.path().filename().string());
    return out;
  };
  EXPECT_EQ(entries(), std::vector<std::string>{"overview"});
  EXPECT_TRUE(listing() == two);  // (none of the killed run's frames)
  // a renderer that goes unfinished (a run that throws while it renders) leaves the last
  // sequence and nothing of its own
  {
    Fixture f;
    RenderOptions options;
    options.width = 160;
    options.height = 120;
    options.mp4 = true;  // (and nothing of its video)
    FrameRenderer renderer(f.model.get(), options, "I", (dir / "renders/case_I").string());
    for (int k = 0; k < 3; ++k) renderer.Render(f.data.get(), 0.0, {}, InkTrail(0.0));
  }
  EXPECT_TRUE(listing() == two);
  EXPECT_EQ(entries(), std::vector<std::string>{"overview"});
  fs::remove_all(dir);
}

// Fig. 11: each case on a board of its own
TEST(Whiteboard, TheCasesSideBySideEachShowItsOwnInkOverTheDesiredCircle) {
  const BoardView view;  // 0.3 m a panel at 2000 pixels a metre
  std::vector<Eigen::Vector3d> circle;
  for (int k = 0; k <= 720; ++k) {
    const double a = k * M_PI / 360.0;
    circle.emplace_back(0.61 + 0.1 * std::cos(a), 0.1 + 0.1 * std::sin(a), 0.0);
  }
  const std::vector<std::string> cases = {"I", "II", "III", "IV", "V", "VI"};
  std::vector<DrawnRun> runs;
  for (size_t c = 0; c < cases.size(); ++c) {
    DrawnRun run{InkTrail(0.0), circle};
    // each case draws a part of the circle of its own: case c the arc [60c, 60c + 60] degrees
    for (int k = 120 * static_cast<int>(c); k <= 120 * static_cast<int>(c) + 120; ++k)
      run.ink.Add(circle[k]);
    runs.push_back(std::move(run));
  }
  std::vector<CasePanel> panels;
  for (size_t c = 0; c < cases.size(); ++c) panels.push_back({cases[c], &runs[c]});
  const Image grid = DrawCaseGrid(view, panels);
  ASSERT_GE(grid.width, 3 * 600);
  ASSERT_GE(grid.height, 2 * 600);
  const int step_x = (grid.width + 6) / 3, step_y = (grid.height + 6) / 2;
  for (size_t c = 0; c < cases.size(); ++c) {
    const int x0 = static_cast<int>(c % 3) * step_x, y0 = static_cast<int>(c / 3) * step_y;
    const Rgb ink = InkColour(cases[c]);
    int inked = 0, guide = 0;
    for (int k = 0; k < 720; k += 4) {
      const Eigen::Vector2d p = view.Pixel(circle[k]);
      const Rgb seen = grid.at(x0 + static_cast<int>(p.x()), y0 + static_cast<int>(p.y()));
      const bool on_arc =
          k >= 120 * static_cast<int>(c) + 4 && k <= 120 * static_cast<int>(c) + 116;
      const bool is_ink = std::abs(seen.r - ink.r) < 40 && std::abs(seen.g - ink.g) < 40 &&
                          std::abs(seen.b - ink.b) < 40;
      if (on_arc) inked += is_ink;
      if (!on_arc && k % 120 > 8 && k % 120 < 112) guide += seen.r < 235 && seen.r == seen.g;
    }
    EXPECT_GE(inked, 28) << "case " << cases[c] << ": its ink on its own arc";
    EXPECT_GE(guide, 100) << "case " << cases[c] << ": the grey circle elsewhere";
  }
}

// The frames' PNG writer (sim/render/image.h: the chunks written there, deflated by libdeflate)
// read back by libpng, which checks every chunk's CRC: the same pixels, at every level, for sizes
// down to a pixel, one image after another (its buffers kept, of another size before); a file
// that cannot be written throws and leaves nothing beside it.
TEST(Png, ASequencesImagesReadBackByLibpngAsThePixelsTheyWereWrittenFrom) {
  const fs::path dir = testing_support::TempPath("png");
  fs::remove_all(dir);
  fs::create_directories(dir);
  uint32_t noise = 12345;
  for (const int level : {0, 1, 6, 12}) {
    PngSequenceWriter png(level);
    for (const auto& [w, h] : {std::pair{1280, 720}, {1, 1}, {7, 3}, {1280, 720}}) {
      SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h) + " at level " +
                   std::to_string(level));
      Image image(w, h);
      for (size_t i = 0; i < image.pixels.size(); ++i) {
        noise = noise * 1664525u + 1013904223u;
        // a flat half (long matches) and a noisy one (literals)
        image.pixels[i] = i < image.pixels.size() / 2 ? 200 : static_cast<uint8_t>(noise >> 24);
      }
      const fs::path path = dir / "image.png";
      png.Write(path.string(), w, h, image.pixels.data());
      const Image back = ReadPng(path);
      EXPECT_EQ(back.width, w);
      EXPECT_EQ(back.height, h);
      EXPECT_TRUE(back.pixels == image.pixels);
      // (nothing beside it)
      EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
    }
  }
  PngSequenceWriter png(1);
  const Image two(2, 2);
  EXPECT_THROW(png.Write((dir / "no" / "such" / "image.png").string(), 2, 2, two.pixels.data()),
               std::runtime_error);
  EXPECT_FALSE(fs::exists(dir / "no"));
  // a place it cannot take (a folder there): nothing left beside it
  fs::create_directories(dir / "taken.png");
  EXPECT_THROW(png.Write((dir / "taken.png").string(), 2, 2, two.pixels.data()),
               std::runtime_error);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 2)
      << "a staging file left beside the folder taken.png";
  fs::remove_all(dir);
}

// BT.601's limited range, exactly: Y, Cb, Cr of a pixel (Cb and Cr of the mean of a 2 x 2 block)
struct ExactYuv {
  double y, cb, cr;
};
ExactYuv Bt601(double r, double g, double b) {
  const double luma = 0.299 * r + 0.587 * g + 0.114 * b;
  return {16.0 + 219.0 * luma / 255.0, 128.0 + 224.0 * (b - luma) / (1.772 * 255.0),
          128.0 + 224.0 * (r - luma) / (1.402 * 255.0)};
}

TEST(Video, FramesInYuv420AreBt601LimitedRangeEachChromaSampleOfItsBlocksMean) {
  constexpr int w = 64, h = 32;
  std::vector<uint8_t> rgb(w * h * 3);
  uint32_t noise = 777;
  for (size_t i = 0; i < rgb.size(); ++i) {
    noise = noise * 1664525u + 1013904223u;
    rgb[i] = static_cast<uint8_t>(noise >> 24);
  }
  // the colour cube's corners in the first row (each 2 x 2 block one colour)
  const uint8_t corners[8][3] = {{0, 0, 0},   {255, 255, 255}, {255, 0, 0},   {0, 255, 0},
                                 {0, 0, 255}, {255, 255, 0},   {0, 255, 255}, {255, 0, 255}};
  for (int k = 0; k < 8; ++k) {
    for (int dy = 0; dy < 2; ++dy) {
      for (int dx = 0; dx < 2; ++dx) std::copy_n(corners[k], 3, &rgb[(dy * w + 2 * k + dx) * 3]);
    }
  }
  Yuv420Frames frames(w, h);
  const std::vector<uint8_t> yuv = frames.Convert(rgb);
  ASSERT_EQ(yuv.size(), static_cast<size_t>(w * h * 3 / 2));
  const uint8_t* cb = yuv.data() + w * h;
  const uint8_t* cr = cb + w * h / 4;
  // each value the exact one rounded (the fixed point's coefficients are within 0.01 of a level)
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const uint8_t* p = &rgb[(y * w + x) * 3];
      EXPECT_NEAR(yuv[y * w + x], Bt601(p[0], p[1], p[2]).y, 0.51) << x << ", " << y;
    }
  }
  for (int y = 0; y < h / 2; ++y) {
    for (int x = 0; x < w / 2; ++x) {
      double mean[3] = {0, 0, 0};
      for (const int at : {2 * y * w + 2 * x, 2 * y * w + 2 * x + 1, (2 * y + 1) * w + 2 * x,
                           (2 * y + 1) * w + 2 * x + 1}) {
        for (int c = 0; c < 3; ++c) mean[c] += rgb[at * 3 + c] / 4.0;
      }
      const ExactYuv exact = Bt601(mean[0], mean[1], mean[2]);
      EXPECT_NEAR(cb[y * w / 2 + x], exact.cb, 0.51) << x << ", " << y;
      EXPECT_NEAR(cr[y * w / 2 + x], exact.cr, 0.51) << x << ", " << y;
    }
  }
  // black, white and red as the standard gives them
  EXPECT_EQ(yuv[0], 16);
  EXPECT_EQ(cb[0], 128);
  EXPECT_EQ(cr[0], 128);
  EXPECT_EQ(yuv[2], 235);
  EXPECT_EQ(cb[1], 128);
  EXPECT_EQ(cr[1], 128);
  EXPECT_EQ(yuv[4], 81);
  EXPECT_EQ(cb[2], 90);
  EXPECT_EQ(cr[2], 240);
  EXPECT_THROW(Yuv420Frames(63, 32), std::invalid_argument);
  EXPECT_THROW(frames.Convert(std::vector<uint8_t>(10)), std::invalid_argument);
}

// a frame converted where it differs from the last is the frame converted whole: changes of one
// pixel at either row of a pair, at odd and even columns, at the edges, in rectangles, none
TEST(Video, AFrameConvertedWhereItChangedIsTheFrameConvertedWhole) {
  constexpr int w = 96, h = 40;
  std::vector<uint8_t> rgb(w * h * 3, 90);
  uint32_t noise = 4242;
  auto next = [&noise] { return noise = noise * 1664525u + 1013904223u; };
  Yuv420Frames sequence(w, h);
  sequence.Convert(rgb);
  struct Change {
    int x0, y0, x1, y1;  // the pixels [x0, x1) x [y0, y1) get new values
  };
  std::vector<Change> changes = {{0, 0, 1, 1},     {w - 1, h - 1, w, h}, {5, 7, 6, 8},
                                 {6, 8, 7, 9},     {31, 2, 33, 3},       {0, 11, w, 12},
                                 {10, 20, 70, 35}, {0, 0, 0, 0},         {w - 2, 0, w, h}};
  for (int k = 0; k < 40; ++k) {
    const int x0 = next() % w, y0 = next() % h;
    changes.push_back({x0, y0, x0 + 1 + static_cast<int>(next() % (w - x0)),
                       y0 + 1 + static_cast<int>(next() % (h - y0))});
  }
  for (const Change& c : changes) {
    SCOPED_TRACE(std::to_string(c.x0) + "," + std::to_string(c.y0) + " to " + std::to_string(c.x1) +
                 "," + std::to_string(c.y1));
    for (int y = c.y0; y < c.y1; ++y) {
      for (int x = c.x0; x < c.x1; ++x) {
        for (int ch = 0; ch < 3; ++ch) rgb[(y * w + x) * 3 + ch] = next() >> 24;
      }
    }
    Yuv420Frames whole(w, h);
    EXPECT_TRUE(sequence.Convert(rgb) == whole.Convert(rgb));
  }
}

TEST(Whiteboard, CaseOneInkFormsTheCircle) {
  const fs::path out = testing_support::TempPath("whiteboard");
  fs::remove_all(out);
  ASSERT_EQ(std::system(RunCommand("--out " + out.string()).c_str()), 0);
  const Image image = ReadPng(out / "case_I/rep_00/whiteboard.png");
  // least-squares circle through the ink pixels (Kasa): x^2 + y^2 + D x + E y + F = 0
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  int ink = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const Rgb c = image.at(x, y);
      if (c.r > 120 || c.g > 120 || c.b > 120) continue;  // black ink of case I, not the grey guide
      const Eigen::Vector3d row(x + 0.5, y + 0.5, 1.0);
      const double rhs = -(row.x() * row.x() + row.y() * row.y());
      A += row * row.transpose();
      b += row * rhs;
      ++ink;
    }
  }
  ASSERT_GT(ink, 1000);
  const Eigen::Vector3d s = A.ldlt().solve(b);
  const Eigen::Vector2d centre(-s(0) / 2, -s(1) / 2);
  const double radius = std::sqrt(centre.squaredNorm() - s(2));
  // the drawing is 0.30 m of board centred on the circle's centre (0.61, 0.10) m at 2000 pixels a
  // metre, x to the right and y up: the circle's centre falls on the image's middle
  ASSERT_EQ(image.width, 600);
  EXPECT_NEAR(centre.x(), (0.61 - (0.61 - 0.15)) * 2000.0, 2.0);
  EXPECT_NEAR(centre.y(), ((0.10 + 0.15) - 0.10) * 2000.0, 2.0);
  EXPECT_NEAR(radius, 0.100 * 2000.0, 2.0);

  // the ink in the order it was laid: it starts at the pen's start point (0.61, 0) m and goes
  // round counter-clockwise seen from above (a positive signed area), once
  const DrawnRun drawn = ReadDrawnRun((out / "case_I/rep_00").string(), 0.008);
  ASSERT_FALSE(drawn.ink.strokes().empty());
  std::vector<Eigen::Vector3d> laid;
  for (const auto& stroke : drawn.ink.strokes())
    laid.insert(laid.end(), stroke.begin(), stroke.end());
  EXPECT_LT((laid.front().head<2>() - Eigen::Vector2d(0.61, 0.0)).norm(), 1e-3);
  double area = 0.0;
  for (size_t i = 0; i + 1 < laid.size(); ++i)
    area += laid[i].x() * laid[i + 1].y() - laid[i + 1].x() * laid[i].y();
  EXPECT_NEAR(0.5 * area, M_PI * 0.1 * 0.1, 0.02 * M_PI * 0.1 * 0.1);
}

}  // namespace render_test
}  // namespace sim
