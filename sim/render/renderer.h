// Off-screen rendering of a run with OSMesa: no display and no GPU.
//
// Each frame shows the scene's camera view with, added to MuJoCo's scene, the desired path on the
// board (a thin grey line), the ink the pen has left on the whiteboard so far (a trail of lines
// where the tip touched or came within 1 mm of the board), an arrow for each push while it acts
// (ending at its point of application, 4 mm per newton), and a text overlay with the case, the
// caption's lines (the law and the task levels), the time and the current circle error. Rendering
// works on a copy of the simulation state: it never changes the simulation.
//
// PNG encoding (and with --mp4 the video's input: sim/render/video.h) runs on a writer thread, so
// a rendered run waits for it only when the queue of frames is full.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "sim/render/gl_clip.h"
#include "sim/render/image.h"
#include "sim/render/ink.h"
#include "sim/render/video.h"

namespace sim {

// the frames' deflate level (libdeflate's fastest: on a frame 3.9 ms and 102 kB, its level 6
// 5.7 ms and 87 kB; sim/render/image.h)
constexpr int kFramePngCompression = 1;
// a run's single images' zlib level (its whiteboard): a quarter of level 6's time, for files a
// few per cent larger
constexpr int kRunPngCompression = 3;

// the overlay's font (MuJoCo's mjtFontScale) for frames `height` pixels high: 150 % at 720, in
// proportion elsewhere, rounded down to MuJoCo's sizes (50 % to 300 %): the text keeps its share
// of a frame, and does not cover a small one
int OverlayFontScale(int height);

struct RenderOptions {
  bool enabled = false;
  std::string dir = "renders";  // frames: <dir>/case_<c>/<camera>/frame_NNNNN.png
  std::vector<std::string> cameras{"overview"};
  int width = 1280, height = 720;
  double fps = 30.0;
  bool mp4 = false;  // also encode <camera>.mp4 with ffmpeg
  // redraw of each frame only the part that may differ from the frame before (the same bytes as
  // the whole frame: sim/render/damage.h); false: every frame drawn whole
  bool redraw_changed_only = true;
};

struct PushArrow {
  Eigen::Vector3d point;  // W
  Eigen::Vector3d force;  // N, W (a hand's own sphere is the scene's: sim/plant/hands.h)
};

class FrameRenderer {
 public:
  FrameRenderer(const mjModel* m, const RenderOptions& options, const std::string& case_name,
                const std::string& out_dir);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  // renders every camera at the state `d`, queues the PNGs
  void Render(const mjData* d, double circle_error, const std::vector<PushArrow>& pushes,
              const InkTrail& ink);
  // waits for the writer, puts each camera's frames in place of the last run's (until then they
  // are in a directory beside them, removed if the renderer goes unfinished), then its video
  // where asked (encoded with the frames; a video that failed leaves the last one as it was)
  void Finish();

  // one camera's image in memory (for tests); segmentation: each pixel the id of its geom + 1
  Image Capture(const mjData* d, const std::string& camera, const std::vector<PushArrow>& pushes,
                const InkTrail& ink, bool segmentation = false);
  // pixel (column, row from the top) where a camera projects a world point
  Eigen::Vector2d Project(const mjData* d, const std::string& camera,
                          const Eigen::Vector3d& p) const;
  int frames() const { return frame_; }
  // the share of the frames' pixels whose scene was drawn again, the others kept from the frame
  // before (1: every frame drawn whole)
  double redrawn_share() const {
    return drawn_pixels_ > 0 ? static_cast<double>(redrawn_pixels_) / drawn_pixels_ : 1.0;
  }

  // the overlay's lines after the case: (label, value), e.g. ("law", "Maxwell: Md 2, ..."),
  // where they fit (a small frame shows the case, the time and the error alone)
  void SetCaption(const std::vector<std::pair<std::string, std::string>>& caption);
  // the desired path, drawn on the board under the ink (W)
  void SetDesiredPath(std::vector<Eigen::Vector3d> path) { desired_ = std::move(path); }
  // the run the frames are of: written beside them as <camera>/run.json ({"run": its results
  // directory, "from_frames": the same from the frames, "seed", "scenario": the digest of its
  // scenario.yaml, sim/files/digest.h}), so that what reads them (the report) can tell
  void SetRun(std::string run_dir, uint64_t seed, std::string scenario_digest) {
    run_dir_ = std::move(run_dir), seed_ = seed, scenario_digest_ = std::move(scenario_digest);
  }

 private:
  struct Job {
    size_t camera;  // in options_.cameras
    std::string path;
    std::vector<uint8_t> rgb;
  };
  // in_part: the frame follows one of the same camera, and only what changed need be redrawn
  void Draw(const mjData* d, int camera, const std::vector<PushArrow>& pushes, const InkTrail& ink,
            double circle_error, bool overlay, bool in_part);
  // renders the scene (whole, or where it changed and under the text `text`, or only under
  // `text_changed` where the rest of the text is the last frame's: then `text_drawn` is where
  // the text must be drawn); the rectangles of the frame that changed
  std::vector<PixelRect> RenderScene(mjvScene* scn, const PixelRect& text,
                                     const PixelRect& text_changed, bool in_part,
                                     PixelRect* text_drawn);
  void Writer();
  int CameraId(const std::string& name) const;
  FrameBuffers Buffers() const;  // the buffers MuJoCo draws the frames into
  std::filesystem::path Staging(const std::string& camera) const;       // its frames until Finish
  std::filesystem::path VideoStaging(const std::string& camera) const;  // its video until Finish

  const mjModel* model_;
  RenderOptions options_;
  std::string case_name_, out_dir_;
  std::string caption_labels_, caption_values_;  // the overlay's lines above the time
  std::vector<Eigen::Vector3d> desired_;
  struct Gl;
  std::unique_ptr<Gl> gl_;
  mjData* copy_ = nullptr;
  std::vector<uint8_t> rgb_, flipped_, part_;
  std::vector<mjvGeom> kept_;  // the geoms a redraw draws
  int frame_ = 0;
  long redrawn_pixels_ = 0, drawn_pixels_ = 0;
  PixelRect last_text_;          // the last frame's text
  std::string last_fixed_text_;  // its labels and its values but the last two lines
  bool finished_ = false;
  std::string run_dir_;
  uint64_t seed_ = 0;
  std::string scenario_digest_;

  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Job> queue_;
  bool done_ = false;
  std::string writer_error_;
  std::vector<std::unique_ptr<VideoEncoder>> videos_;  // a camera's, with --mp4
  std::thread writer_;
};

}  // namespace sim
