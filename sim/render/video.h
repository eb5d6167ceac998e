// A video encoded while its frames are made: ffmpeg (x264, its veryfast preset, yuv420p) reading
// raw RGB frames on a pipe. The same bytes as ffmpeg encoding the frames' PNG files afterwards
// (the pixels are the same), without reading and decoding them again.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <string>

namespace sim {

class VideoEncoder {
 public:
  // starts ffmpeg writing the MP4 `path` (started() false where ffmpeg cannot be run)
  VideoEncoder(const std::string& path, int width, int height, double fps);
  // a video not finished: ffmpeg stopped and waited for (what it wrote is the caller's to remove)
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  bool started() const { return pid_ > 0; }
  // one frame, width x height x 3 bytes, rows top-down; false once ffmpeg has stopped reading
  bool Write(const uint8_t* rgb);
  // ends the input and waits for ffmpeg: true where every frame went in and ffmpeg succeeded
  bool Finish();

 private:
  pid_t pid_ = -1;
  int fd_ = -1;  // the pipe's end ffmpeg reads from the other
  size_t frame_bytes_;
  bool ok_ = true;
};

}  // namespace sim
