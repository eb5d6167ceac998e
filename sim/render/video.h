// A video encoded while its frames are made: ffmpeg (x264, its veryfast preset) reading the frames
// on a pipe, converted to YUV 4:2:0 here, each frame only where it differs from the one before.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <string>
#include <vector>

namespace sim {

// RGB frames as YUV 4:2:0 (ITU-R BT.601, limited range: Y 16-235, Cb and Cr 16-240; the matrix
// ffmpeg takes for untagged RGB), each chroma sample from the mean of its 2 x 2 pixels. A frame is
// converted where it differs from the last one given, row pair by row pair (the span between a
// pair's first and last differing pixels): a rendered frame changes in the rectangle that was
// redrawn and the text's lines, a fifth to a half of it. Even widths and heights only.
class Yuv420Frames {
 public:
  Yuv420Frames(int width, int height);
  // `rgb` (width x height x 3 bytes, rows top-down) converted; the planes Y, Cb, Cr one after
  // another (width x height, then a quarter of that each), valid until the next call
  const std::vector<uint8_t>& Convert(std::vector<uint8_t> rgb);

 private:
  // the pixels [x0, x1) (even) of the row pair from `y` (even) of `rgb`, into the planes
  void ConvertSpan(const uint8_t* rgb, int y, int x0, int x1);
  int width_, height_;
  std::vector<uint8_t> last_;  // the last frame's RGB (empty before the first)
  std::vector<uint8_t> yuv_;
};

class VideoEncoder {
 public:
  // starts ffmpeg writing the MP4 `path` (started() false where ffmpeg cannot be run)
  VideoEncoder(const std::string& path, int width, int height, double fps);
  // a video not finished: ffmpeg stopped and waited for (what it wrote is the caller's to remove)
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  bool started() const { return pid_ > 0; }
  // one frame, width x height x 3 bytes, rows top-down (kept until the next, which is converted
  // where it differs from it); false once ffmpeg has stopped reading
  bool Write(std::vector<uint8_t> rgb);
  // ends the input and waits for ffmpeg: true where every frame went in and ffmpeg succeeded
  bool Finish();

 private:
  pid_t pid_ = -1;
  int fd_ = -1;  // the pipe's end ffmpeg reads from the other
  Yuv420Frames frames_;
  bool ok_ = true;
};

}  // namespace sim
