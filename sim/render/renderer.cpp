#include "sim/render/renderer.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace fs = std::filesystem;

namespace sim {

namespace {

// OSMesa, loaded when the first renderer is made: it brings LLVM (about 50 MB resident and 80 ms
// of relocations), which a run without frames should not pay. MuJoCo finds the GL functions in it
// by itself (OSMesaGetProcAddress).
struct OsMesa {
  decltype(&OSMesaCreateContextExt) create_context = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaDestroyContext) destroy_context = nullptr;
};

const OsMesa& LoadOsMesa() {
  static const OsMesa api = [] {
    void* lib = nullptr;
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so"}) {
      if ((lib = dlopen(name, RTLD_NOW | RTLD_GLOBAL)) != nullptr) break;
    }
    if (lib == nullptr)
      throw std::runtime_error(std::string("OSMesa: cannot load libOSMesa: ") + dlerror());
    OsMesa a;
    a.create_context =
        reinterpret_cast<decltype(a.create_context)>(dlsym(lib, "OSMesaCreateContextExt"));
    a.make_current = reinterpret_cast<decltype(a.make_current)>(dlsym(lib, "OSMesaMakeCurrent"));
    a.destroy_context =
        reinterpret_cast<decltype(a.destroy_context)>(dlsym(lib, "OSMesaDestroyContext"));
    if (!a.create_context || !a.make_current || !a.destroy_context) {
      dlclose(lib);
      throw std::runtime_error("OSMesa: libOSMesa lacks the context functions");
    }
    return a;
  }();
  return api;
}

// a polyline as line geoms of `width` pixels, `lift` metres above its points (leaving room for
// the arrows and hands drawn after it); specular < 0: MuJoCo's default
void AddPolyline(mjvScene& scn, const std::vector<Eigen::Vector3d>& points, double width,
                 double lift, const float rgba[4], float emission, float specular = -1.0f) {
  for (size_t i = 1; i < points.size() && scn.ngeom < scn.maxgeom - 16; ++i) {
    mjvGeom* g = scn.geoms + scn.ngeom++;
    mjv_initGeom(g, mjGEOM_LINE, nullptr, nullptr, nullptr, rgba);
    const Eigen::Vector3d& a = points[i - 1];
    const Eigen::Vector3d& b = points[i];
    mjv_makeConnector(g, mjGEOM_LINE, width, a.x(), a.y(), a.z() + lift, b.x(), b.y(),
                      b.z() + lift);
    g->category = mjCAT_DECOR;
    g->emission = emission;
    if (specular >= 0.0f) g->specular = specular;
  }
}

}  // namespace

struct FrameRenderer::Gl {
  OSMesaContext context = nullptr;
  std::vector<uint8_t> buffer;
  mjvScene scene;
  mjvOption option;
  mjvCamera camera;
  mjrContext render;
};

FrameRenderer::FrameRenderer(const mjModel* m, const RenderOptions& options,
                             const std::string& case_name, const std::string& out_dir)
    : model_(m),
      options_(options),
      case_name_(case_name),
      out_dir_(out_dir),
      gl_(std::make_unique<Gl>()) {
  if (options.width > m->vis.global.offwidth || options.height > m->vis.global.offheight) {
    throw std::runtime_error("render size exceeds the scene's off-screen buffer");
  }
  for (const std::string& c : options.cameras) {
    if (CameraId(c) < 0) throw std::runtime_error("the scene has no camera '" + c + "'");
  }

  // the OSMesa context first, then MuJoCo's rendering context in it
  const OsMesa& osmesa = LoadOsMesa();
  gl_->context = osmesa.create_context(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (gl_->context == nullptr) throw std::runtime_error("OSMesa: cannot create a context");
  gl_->buffer.resize(static_cast<size_t>(options.width) * options.height * 4);
  if (!osmesa.make_current(gl_->context, gl_->buffer.data(), GL_UNSIGNED_BYTE, options.width,
                           options.height)) {
    osmesa.destroy_context(gl_->context);
    throw std::runtime_error("OSMesa: cannot make the context current");
  }
  mjv_defaultScene(&gl_->scene);
  mjv_defaultOption(&gl_->option);
  mjv_defaultCamera(&gl_->camera);
  mjr_defaultContext(&gl_->render);
  mjv_makeScene(m, &gl_->scene, m->ngeom + 12000);
  mjr_makeContext(m, &gl_->render, mjFONTSCALE_150);
  mjr_setBuffer(mjFB_OFFSCREEN, &gl_->render);
  copy_ = mj_makeData(m);
  rgb_.resize(static_cast<size_t>(options.width) * options.height * 3);
  flipped_.resize(rgb_.size());
  for (const std::string& c : options.cameras) fs::create_directories(fs::path(out_dir_) / c);
  writer_ = std::thread(&FrameRenderer::Writer, this);
}

FrameRenderer::~FrameRenderer() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
  }
  cv_.notify_all();
  if (writer_.joinable()) writer_.join();
  mjr_freeContext(&gl_->render);
  mjv_freeScene(&gl_->scene);
  if (copy_ != nullptr) mj_deleteData(copy_);
  LoadOsMesa().destroy_context(gl_->context);
}

int FrameRenderer::CameraId(const std::string& name) const {
  return mj_name2id(model_, mjOBJ_CAMERA, name.c_str());
}

void FrameRenderer::Draw(const mjData* d, int camera, const std::vector<PushArrow>& pushes,
                         const InkTrail& ink, double circle_error, bool overlay) {
  // the scene from a copy of the state
  mj_copyData(copy_, model_, d);
  gl_->camera.type = mjCAMERA_FIXED;
  gl_->camera.fixedcamid = camera;
  mjv_updateScene(model_, copy_, &gl_->option, nullptr, &gl_->camera, mjCAT_ALL, &gl_->scene);
  mjvScene& scn = gl_->scene;

  // the desired path, a thin grey line 0.6 mm above the board (nearer, the depth buffer loses it
  // in places from 2.5 m), without a highlight washing it out; the ink over it
  const float path_rgba[4] = {0.35f, 0.35f, 0.35f, 1.0f};
  AddPolyline(scn, desired_, 2.0, 0.0006, path_rgba, 0.1f, 0.0f);
  const Rgb c = InkColour(case_name_);
  const float ink_rgba[4] = {c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, 1.0f};
  for (const auto& stroke : ink.strokes()) AddPolyline(scn, stroke, 3.0, 0.0012, ink_rgba, 0.4f);

  // the pushes: arrows ending at the point of application, 4 mm per newton
  const float arrow_rgba[4] = {0.9f, 0.1f, 0.1f, 1.0f};
  for (const PushArrow& p : pushes) {
    if (scn.ngeom >= scn.maxgeom || p.force.norm() < 1e-9) continue;
    mjvGeom* g = scn.geoms + scn.ngeom++;
    mjv_initGeom(g, mjGEOM_ARROW, nullptr, nullptr, nullptr, arrow_rgba);
    const Eigen::Vector3d from = p.point - 0.004 * p.force;
    mjv_makeConnector(g, mjGEOM_ARROW, 0.015, from.x(), from.y(), from.z(), p.point.x(),
                      p.point.y(), p.point.z());
    // MuJoCo 2.2's renderer draws an arrow half as long as the size[2] the connector sets (the
    // frames measured it: render_test's arrow test), so the length is doubled here
    g->size[2] *= 2.0f;
    g->category = mjCAT_DECOR;
  }

  // render, then the text
  const mjrRect viewport{0, 0, options_.width, options_.height};
  mjr_render(viewport, &scn, &gl_->render);
  if (overlay) {
    std::string labels = "case", values = case_name_;
    for (const auto& [label, value] : caption_) labels += "\n" + label, values += "\n" + value;
    char now[64];
    std::snprintf(now, sizeof(now), "\n%.3f s\n%.1f um", d->time, circle_error * 1e6);
    labels += "\ntime\ncircle error";
    values += now;
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, labels.c_str(), values.c_str(),
                &gl_->render);
  }
  mjr_readPixels(rgb_.data(), nullptr, viewport, &gl_->render);

  // rows bottom-up to top-down
  const size_t row = static_cast<size_t>(options_.width) * 3;
  for (int y = 0; y < options_.height; ++y) {
    std::copy_n(rgb_.data() + (options_.height - 1 - y) * row, row, flipped_.data() + y * row);
  }
}

void FrameRenderer::Render(const mjData* d, double circle_error,
                           const std::vector<PushArrow>& pushes, const InkTrail& ink) {
  for (const std::string& name : options_.cameras) {
    Draw(d, CameraId(name), pushes, ink, circle_error, true);
    char file[32];
    std::snprintf(file, sizeof(file), "frame_%05d.png", frame_);
    Job job{(fs::path(out_dir_) / name / file).string(), flipped_};
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait(lock, [this] { return queue_.size() < 8; });
    if (!writer_error_.empty()) throw std::runtime_error(writer_error_);
    queue_.push_back(std::move(job));
    cv_.notify_all();
  }
  ++frame_;
}

void FrameRenderer::Writer() {
  while (true) {
    Job job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait(lock, [this] { return !queue_.empty() || done_; });
      if (queue_.empty()) return;
      job = std::move(queue_.front());
      queue_.pop_front();
    }
    cv_.notify_all();
    try {
      WritePng(job.path, options_.width, options_.height, job.rgb.data(), kFramePngCompression);
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mutex_);
      writer_error_ = e.what();
    }
  }
}

void FrameRenderer::Finish() {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    done_ = true;
  }
  cv_.notify_all();
  if (writer_.joinable()) writer_.join();
  if (!writer_error_.empty()) throw std::runtime_error(writer_error_);
  if (!options_.mp4) return;
  if (std::system("command -v ffmpeg > /dev/null 2>&1") != 0) {
    std::fprintf(stderr, "ffmpeg is not installed: no MP4 assembled\n");
    return;
  }
  for (const std::string& name : options_.cameras) {
    const fs::path dir = fs::path(out_dir_) / name;
    const std::string command =
        "ffmpeg -loglevel error -y -framerate " + std::to_string(options_.fps) + " -i '" +
        (dir / "frame_%05d.png").string() + "' -c:v libx264 -pix_fmt yuv420p '" +
        (fs::path(out_dir_) / (name + ".mp4")).string() + "'";
    if (std::system(command.c_str()) != 0)
      std::fprintf(stderr, "ffmpeg failed for %s\n", name.c_str());
  }
}

Image FrameRenderer::Capture(const mjData* d, const std::string& camera,
                             const std::vector<PushArrow>& pushes, const InkTrail& ink,
                             bool segmentation) {
  const int id = CameraId(camera);
  if (id < 0) throw std::runtime_error("the scene has no camera '" + camera + "'");
  gl_->scene.flags[mjRND_SEGMENT] = segmentation;
  gl_->scene.flags[mjRND_IDCOLOR] = segmentation;
  Draw(d, id, pushes, ink, 0.0, !segmentation);
  gl_->scene.flags[mjRND_SEGMENT] = 0;
  gl_->scene.flags[mjRND_IDCOLOR] = 0;
  Image image;
  image.width = options_.width;
  image.height = options_.height;
  image.pixels = flipped_;
  if (segmentation) {
    // pixel value segid + 1 -> the geom's id + 1 in the model (0: none)
    for (size_t i = 0; i < image.pixels.size(); i += 3) {
      const int seg = image.pixels[i] + (image.pixels[i + 1] << 8) + (image.pixels[i + 2] << 16);
      int geom = 0;
      if (seg > 0 && seg - 1 < gl_->scene.ngeom &&
          gl_->scene.geoms[seg - 1].objtype == mjOBJ_GEOM) {
        geom = gl_->scene.geoms[seg - 1].objid + 1;
      }
      image.pixels[i] = geom & 255, image.pixels[i + 1] = (geom >> 8) & 255,
      image.pixels[i + 2] = 0;
    }
  }
  return image;
}

Eigen::Vector2d FrameRenderer::Project(const mjData* d, const std::string& camera,
                                       const Eigen::Vector3d& p) const {
  // pinhole of the fixed camera: looks along -z, x right, y up, vertical field of view fovy
  const int id = CameraId(camera);
  const Eigen::Vector3d pos(d->cam_xpos + 3 * id);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->cam_xmat + 9 * id);
  const Eigen::Vector3d x = R.transpose() * (p - pos);
  const double f = 0.5 * options_.height / std::tan(0.5 * model_->cam_fovy[id] * M_PI / 180.0);
  return {0.5 * options_.width + f * x.x() / -x.z(), 0.5 * options_.height - f * x.y() / -x.z()};
}

}  // namespace sim
