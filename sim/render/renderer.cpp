#include "sim/render/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>

#include "sim/files/atomic.h"
#include "sim/render/damage.h"
#include "sim/render/offscreen.h"

namespace fs = std::filesystem;

namespace sim {

namespace {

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

// a bound of the rectangle mjr_overlay covers at the top left with two columns of lines (its
// text and the dark box behind it), in window pixels from the bottom left: MuJoCo 2.2 draws each
// column in a box 5 + its widest line + 8 pixels wide, 5 + its lines' heights and 5 between them
// high, 5 pixels from the frame's top and left edges, the second column 2 pixels into the first's;
// and the rows of its last two lines in the second column (`last_lines`)
constexpr int kOverlayPad = 5, kOverlayMargin = 4;
PixelRect OverlayBound(const std::string& labels, const std::string& values, const mjrContext& con,
                       int width, int height, PixelRect* last_lines = nullptr) {
  auto box = [&con](const std::string& text, int* h) {
    int w = 0, line = 0, lines = 1;
    for (const char ch : text) {
      if (ch == '\n') {
        ++lines, line = 0;
        continue;
      }
      const int c = static_cast<unsigned char>(ch);
      line += c < 127 ? con.charWidth[c] : con.charHeight;
      w = std::max(w, line);
    }
    *h = kOverlayPad + lines * con.charHeight + (lines - 1) * kOverlayPad;
    return kOverlayPad + w + 8;
  };
  int h_labels = 0, h_values = 0;
  const int values_x = kOverlayPad + box(labels, &h_labels) - 2;
  const int w = values_x + box(values, &h_values) + kOverlayMargin;
  const int h = kOverlayPad + 1 + std::max(h_labels, h_values) + kOverlayMargin;
  const PixelRect frame{0, 0, width, height};
  const PixelRect bound = PixelRect{0, height - h, w, height}.Intersected(frame);
  if (last_lines != nullptr) {
    // (two pixels more on each side than the lines' own boxes)
    const int rows = kOverlayMargin + 2 * con.charHeight + 2 * kOverlayPad + 2;
    *last_lines = PixelRect{values_x - 2, bound.y0, bound.x1, bound.y0 + rows}.Intersected(bound);
  }
  return bound;
}

// the text before its last two lines
std::string WithoutLastTwoLines(const std::string& text) {
  const size_t last = text.rfind('\n');
  if (last == std::string::npos || last == 0) return "";
  const size_t before = text.rfind('\n', last - 1);
  return before == std::string::npos ? "" : text.substr(0, before);
}

}  // namespace

int OverlayFontScale(int height) {
  const int proportional = 150 * height / 720;
  return std::clamp(proportional / 50 * 50, static_cast<int>(mjFONTSCALE_50),
                    static_cast<int>(mjFONTSCALE_300));
}

struct FrameRenderer::Gl {
  Gl(int width, int height) : context(width, height) {}
  OffscreenContext context;  // (made first, gone last)
  mjvScene scene;
  mjvOption option;
  mjvCamera camera;
  mjrContext render;
  SceneDamage damage;
  Backdrop backdrop;  // the scene under the text
  Backdrop edges;     // the pixels around a redraw (gl_clip.h)
};

FrameRenderer::FrameRenderer(const mjModel* m, const RenderOptions& options,
                             const std::string& case_name, const std::string& out_dir)
    : model_(m),
      options_(options),
      case_name_(case_name),
      out_dir_(out_dir),
      caption_labels_("case"),
      caption_values_(case_name) {
  if (options.width > m->vis.global.offwidth || options.height > m->vis.global.offheight) {
    throw std::runtime_error("render size exceeds the scene's off-screen buffer");
  }
  for (const std::string& c : options.cameras) {
    if (CameraId(c) < 0) throw std::runtime_error("the scene has no camera '" + c + "'");
  }
  gl_ = std::make_unique<Gl>(options.width, options.height);

  // (the OSMesa context first, then MuJoCo's rendering context in it)
  mjv_defaultScene(&gl_->scene);
  mjv_defaultOption(&gl_->option);
  mjv_defaultCamera(&gl_->camera);
  mjr_defaultContext(&gl_->render);
  mjv_makeScene(m, &gl_->scene, m->ngeom + 12000);
  mjr_makeContext(m, &gl_->render, OverlayFontScale(options.height));
  mjr_setBuffer(mjFB_OFFSCREEN, &gl_->render);
  copy_ = mj_makeData(m);
  rgb_.resize(static_cast<size_t>(options.width) * options.height * 3);
  flipped_.resize(rgb_.size());
  // a sequence is written beside the last one and replaces it whole when it is done, so no
  // frame of an earlier run (a longer one, or one this run did not finish) is left among its own;
  // each process writes its own (two runs rendering one case at once each leave a whole one),
  // and clears those of processes gone (killed while they rendered)
  fs::create_directories(out_dir_);
  for (const auto& entry : fs::directory_iterator(out_dir_)) {
    const std::string name = entry.path().filename().string();
    for (const std::string& c : options.cameras) {
      if (name.rfind("." + c + ".", 0) == 0 && LeftByAGoneProcess(name)) {
        std::error_code ec;
        fs::remove_all(entry.path(), ec);
      }
    }
  }
  for (const std::string& c : options.cameras) {
    BeginAtomicDirectory((fs::path(out_dir_) / c).string());  // (Staging(c))
    // the video is encoded as the frames are written (into a file of its own until Finish)
    if (options.mp4) {
      videos_.push_back(std::make_unique<VideoEncoder>(VideoStaging(c).string(), options.width,
                                                       options.height, options.fps));
    }
  }
  writer_ = std::thread(&FrameRenderer::Writer, this);
}

FrameRenderer::~FrameRenderer() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
  }
  cv_.notify_all();
  if (writer_.joinable()) writer_.join();
  videos_.clear();   // (ffmpeg stopped where a video is not finished)
  if (!finished_) {  // a sequence not finished leaves the last one as it was
    std::error_code ec;
    for (const std::string& c : options_.cameras) {
      fs::remove_all(Staging(c), ec);
      fs::remove(VideoStaging(c), ec);
    }
  }
  gl_->backdrop.Release();
  gl_->edges.Release();
  mjr_freeContext(&gl_->render);
  mjv_freeScene(&gl_->scene);
  if (copy_ != nullptr) mj_deleteData(copy_);
}

void FrameRenderer::SetCaption(const std::vector<std::pair<std::string, std::string>>& caption) {
  // the caption's lines where they fit in 60 % of the frame's width and half its height with the
  // lines below them (MuJoCo's font is no smaller than 50 %)
  std::string labels = "case", values = case_name_;
  for (const auto& [label, value] : caption) labels += "\n" + label, values += "\n" + value;
  const PixelRect bound =
      OverlayBound(labels + "\ntime\ncircle error", values + "\n0.000 s\n0.0 um", gl_->render,
                   options_.width, options_.height);
  const bool fits =
      bound.x1 <= 0.6 * options_.width && bound.y1 - bound.y0 <= 0.5 * options_.height;
  caption_labels_ = fits ? labels : "case";
  caption_values_ = fits ? values : case_name_;
}

fs::path FrameRenderer::Staging(const std::string& camera) const {
  return StagingPath(fs::path(out_dir_) / camera);
}

fs::path FrameRenderer::VideoStaging(const std::string& camera) const {
  return StagingPath(fs::path(out_dir_) / (camera + ".mp4"));
}

FrameBuffers FrameRenderer::Buffers() const {
  const mjrContext& con = gl_->render;
  return {con.offFBO, con.offColor, options_.width, options_.height, con.shadowFBO, con.shadowSize};
}

int FrameRenderer::CameraId(const std::string& name) const {
  return mj_name2id(model_, mjOBJ_CAMERA, name.c_str());
}

void FrameRenderer::Draw(const mjData* d, int camera, const std::vector<PushArrow>& pushes,
                         const InkTrail& ink, double circle_error, bool overlay, bool in_part) {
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

  // the text: the case and the caption (SetCaption), the time and the circle error
  std::string labels = caption_labels_, values = caption_values_;
  char now[64];
  std::snprintf(now, sizeof(now), "\n%.3f s\n%.1f um", d->time, circle_error * 1e6);
  labels += "\ntime\ncircle error";
  values += now;

  // the scene where it changed since the last frame (all of it, but for a sequence of one
  // camera), the text over it, the pixels
  const mjrRect viewport{0, 0, options_.width, options_.height};
  PixelRect last_lines;
  const PixelRect text = overlay ? OverlayBound(labels, values, gl_->render, options_.width,
                                                options_.height, &last_lines)
                                 : PixelRect{};
  // where the text differs from the last frame's in its last two lines alone (the time and the
  // error), only they need be drawn again, over the scene put back under them
  // (and where both columns have as many lines: their last two then lie at the box's bottom)
  const std::string fixed = labels + '\0' + WithoutLastTwoLines(values);
  if (fixed != last_fixed_text_ || std::count(labels.begin(), labels.end(), '\n') !=
                                       std::count(values.begin(), values.end(), '\n'))
    last_lines = PixelRect{};
  last_fixed_text_ = fixed;
  PixelRect text_drawn;  // where the text is to be drawn (empty: all of it)
  const std::vector<PixelRect> changed = RenderScene(&scn, text, last_lines, in_part, &text_drawn);
  if (overlay) {
    const std::vector<Capsule> none;
    std::optional<RedrawOnly> only;  // (the text's part, where that is all to draw)
    if (!text_drawn.empty()) only.emplace(text_drawn, Buffers(), none, &gl_->edges);
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, labels.c_str(), values.c_str(),
                &gl_->render);
  }
  for (const PixelRect& rect : changed) {
    if (rect.empty()) continue;
    const int w = rect.x1 - rect.x0;
    if (w == options_.width && rect.y1 - rect.y0 == options_.height) {
      mjr_readPixels(rgb_.data(), nullptr, viewport, &gl_->render);
      continue;
    }
    part_.resize(static_cast<size_t>(w) * (rect.y1 - rect.y0) * 3);
    mjr_readPixels(part_.data(), nullptr, {rect.x0, rect.y0, w, rect.y1 - rect.y0}, &gl_->render);
    for (int y = rect.y0; y < rect.y1; ++y) {
      std::copy_n(part_.data() + static_cast<size_t>(y - rect.y0) * w * 3, w * 3,
                  rgb_.data() + (static_cast<size_t>(y) * options_.width + rect.x0) * 3);
    }
  }

  // rows bottom-up to top-down
  const size_t row = static_cast<size_t>(options_.width) * 3;
  for (int y = 0; y < options_.height; ++y) {
    std::copy_n(rgb_.data() + (options_.height - 1 - y) * row, row, flipped_.data() + y * row);
  }
}

std::vector<PixelRect> FrameRenderer::RenderScene(mjvScene* scn, const PixelRect& text,
                                                  const PixelRect& text_changed, bool in_part,
                                                  PixelRect* text_drawn) {
  *text_drawn = PixelRect{};
  const mjrRect viewport{0, 0, options_.width, options_.height};
  const PixelRect whole{0, 0, options_.width, options_.height};
  mjrContext& con = gl_->render;
  drawn_pixels_ += whole.area();
  // the text's rectangle and the last frame's (where its box shrank, the old box must go)
  const PixelRect last_text = last_text_;
  last_text_ = text;
  // a part (where MuJoCo takes its GL functions through gl_clip's wrappers): what changed, and
  // the scene under the text where the last frame's cannot be put back
  if (in_part && options_.redraw_changed_only && Intercepting()) {
    SceneDamage& damage = gl_->damage;
    const PixelRect changed =
        damage.WithWholeLines(damage.Update(*scn, con, options_.width, options_.height));
    if (!(changed == whole)) {
      // the scene without the lines that cannot draw in `rect` (each line is a draw of its own,
      // in two passes: most of what a small redraw costs)
      const FrameBuffers buffers = Buffers();
      auto redraw = [&](const PixelRect& rect) {
        const RedrawOnly only(rect, buffers, damage.moved(), &gl_->edges);
        damage.KeptFor(rect, *scn, &kept_);
        struct Swap {  // the scene's own geoms back, whatever mjr_render does
          mjvScene* scn;
          mjvGeom* geoms;
          int ngeom;
          ~Swap() { scn->geoms = geoms, scn->ngeom = ngeom; }
        } swap{scn, scn->geoms, scn->ngeom};
        scn->geoms = kept_.data();
        scn->ngeom = static_cast<int>(kept_.size());
        mjr_render(viewport, scn, &con);
      };
      // (each redraw changes its rectangle's pixels alone, so the two may come in any order)
      const PixelRect under = text.United(last_text);
      const bool restore = !under.empty() && text == last_text &&
                           changed.Intersected(text).empty() && gl_->backdrop.Holds(text);
      const PixelRect rest = under.empty() || restore ? PixelRect{} : damage.WithWholeLines(under);
      if (!rest.empty()) redraw(rest);
      if (!changed.empty()) redraw(changed);
      redrawn_pixels_ += changed.area() + rest.area() - rest.Intersected(changed).area();
      std::vector<PixelRect> out{changed};
      if (restore && !text_changed.empty() &&
          gl_->backdrop.RestoreWithin(text_changed, con.offFBO)) {
        // the text's fixed lines kept from the last frame, the scene put back under the others
        *text_drawn = text_changed;
        out.push_back(text_changed);
      } else if (restore) {
        gl_->backdrop.Restore(text, con.offFBO);
        out.push_back(text);
      } else if (!rest.empty()) {
        if (!text.empty()) {
          gl_->backdrop.Save(text, con.offFBO, con.offColor, options_.width, options_.height);
        }
        out.push_back(rest);
      }
      return out;
    }
  } else {
    gl_->damage.Reset();
  }
  mjr_render(viewport, scn, &con);
  redrawn_pixels_ += whole.area();
  if (!text.empty()) {
    gl_->backdrop.Save(text, con.offFBO, con.offColor, options_.width, options_.height);
  } else {
    gl_->backdrop.Forget();
  }
  return {whole};
}

void FrameRenderer::Render(const mjData* d, double circle_error,
                           const std::vector<PushArrow>& pushes, const InkTrail& ink) {
  for (size_t c = 0; c < options_.cameras.size(); ++c) {
    const std::string& name = options_.cameras[c];
    Draw(d, CameraId(name), pushes, ink, circle_error, true, options_.cameras.size() == 1);
    char file[32];
    std::snprintf(file, sizeof(file), "frame_%05d.png", frame_);
    Job job{c, (Staging(name) / file).string(), flipped_};
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait(lock, [this] { return queue_.size() < 8; });
    if (!writer_error_.empty()) throw std::runtime_error(writer_error_);
    queue_.push_back(std::move(job));
    cv_.notify_all();
  }
  ++frame_;
}

void FrameRenderer::Writer() {
  std::unique_ptr<PngSequenceWriter> png;  // (made with the first frame: a failure is its error)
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
      if (!png) png = std::make_unique<PngSequenceWriter>(kFramePngCompression);
      png->Write(job.path, options_.width, options_.height, job.rgb.data());
      // (a video whose ffmpeg stopped takes no more frames, and fails at Finish)
      if (job.camera < videos_.size()) videos_[job.camera]->Write(std::move(job.rgb));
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
  for (const std::string& c : options_.cameras) {
    // the run's directory, and the same from the frames' (found again once both have moved)
    const fs::path frames = fs::absolute(fs::path(out_dir_) / c).lexically_normal();
    std::ofstream out(Staging(c) / "run.json");  // (in the staging: in place with the frames)
    const nlohmann::ordered_json made_by = {
        {"run", run_dir_},
        {"from_frames", fs::path(run_dir_).lexically_relative(frames).string()},
        {"seed", seed_},
        {"scenario", scenario_digest_}};
    out << made_by.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    if (!out) throw std::runtime_error((Staging(c) / "run.json").string() + ": cannot write");
    out.close();
    CommitAtomicDirectory(Staging(c).string(), (fs::path(out_dir_) / c).string());
    // a video of the last frames is not one of these (a new one is made below if asked)
    if (!options_.mp4) fs::remove(fs::path(out_dir_) / (c + ".mp4"));
  }
  // the cameras an earlier run into this run's directory drew and this one did not: their frames
  // and videos are of that run, and would pass for this one's (their run.json names its folder,
  // maybe by another path: through a link)
  std::error_code ec;
  for (fs::directory_iterator entry(out_dir_, ec), end; !ec && entry != end; entry.increment(ec)) {
    const std::string name = entry->path().filename().string();
    if (name.empty() || name[0] == '.' || !fs::exists(entry->path() / "run.json") ||
        std::find(options_.cameras.begin(), options_.cameras.end(), name) != options_.cameras.end())
      continue;
    std::ifstream in(entry->path() / "run.json");
    const nlohmann::json made_by = nlohmann::json::parse(in, nullptr, false);
    if (!made_by.is_object() || !made_by.contains("run") || !made_by["run"].is_string()) continue;
    const std::string run = made_by["run"].get<std::string>();
    std::error_code same;
    if (run != run_dir_ && !fs::equivalent(run, run_dir_, same)) continue;  // (another run's)
    std::error_code removed;
    fs::remove_all(entry->path(), removed);
    fs::remove(fs::path(out_dir_) / (name + ".mp4"), removed);
  }
  finished_ = true;
  for (size_t c = 0; c < videos_.size(); ++c) {
    const std::string& name = options_.cameras[c];
    if (!videos_[c]->started()) {
      if (c == 0) std::fprintf(stderr, "ffmpeg is not installed: no MP4 assembled\n");
      continue;
    }
    const fs::path video = fs::path(out_dir_) / (name + ".mp4");
    std::error_code ec;
    if (videos_[c]->Finish()) {
      fs::rename(VideoStaging(name), video, ec);
      if (!ec) continue;
    }
    fs::remove(VideoStaging(name), ec);
    std::fprintf(stderr, "ffmpeg failed for %s: no MP4 assembled (%s left as it was)\n",
                 name.c_str(), video.string().c_str());
  }
}

Image FrameRenderer::Capture(const mjData* d, const std::string& camera,
                             const std::vector<PushArrow>& pushes, const InkTrail& ink,
                             bool segmentation) {
  const int id = CameraId(camera);
  if (id < 0) throw std::runtime_error("the scene has no camera '" + camera + "'");
  gl_->scene.flags[mjRND_SEGMENT] = segmentation;
  gl_->scene.flags[mjRND_IDCOLOR] = segmentation;
  Draw(d, id, pushes, ink, 0.0, !segmentation, false);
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
