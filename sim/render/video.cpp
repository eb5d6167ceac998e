#include "sim/render/video.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <utility>
#include <vector>

extern char** environ;

namespace sim {

namespace {

// BT.601's limited-range matrix in 16-bit fixed point, rounded, each chroma row summing to 0:
// Y = 16 + 219 (0.299 R + 0.587 G + 0.114 B) / 255, Cb = 128 + 224 (B - Y') / (1.772 * 255),
// Cr = 128 + 224 (R - Y') / (1.402 * 255), with Y' = 0.299 R + 0.587 G + 0.114 B
constexpr int kYr = 16829, kYg = 33039, kYb = 6416;
constexpr int kCbR = -9714, kCbG = -19070, kCbB = 28784;
constexpr int kCrR = 28784, kCrG = -24103, kCrB = -4681;

// a span of pixels in which `a` and `b` (`pixels` x 3 bytes, `pixels` even) differ, from the
// start of the first chunk of 32 that differs to the end of the last ((pixels, 0), empty, where
// none does: the span of two rows is then their spans' min and max): its ends are even, as a
// chroma sample's pixel pairs are
std::pair<int, int> Differing(const uint8_t* a, const uint8_t* b, int pixels) {
  constexpr int kChunk = 32;  // pixels compared at once
  static_assert(kChunk % 2 == 0);
  int first = 0;
  while (first < pixels) {
    const int n = std::min(kChunk, pixels - first);
    if (std::memcmp(a + 3 * first, b + 3 * first, 3 * n) != 0) break;
    first += n;
  }
  if (first == pixels) return {pixels, 0};
  int last = pixels;
  while (last > first) {
    const int n = std::min(kChunk, last - first);
    if (std::memcmp(a + 3 * (last - n), b + 3 * (last - n), 3 * n) != 0) break;
    last -= n;
  }
  return {first, last};
}

}  // namespace

Yuv420Frames::Yuv420Frames(int width, int height)
    : width_(width), height_(height), yuv_(static_cast<size_t>(width) * height * 3 / 2) {
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0) {
    throw std::invalid_argument("YUV 4:2:0 frames need an even width and height, not " +
                                std::to_string(width) + "x" + std::to_string(height));
  }
}

void Yuv420Frames::ConvertSpan(const uint8_t* rgb, int y, int x0, int x1) {
  const size_t row = static_cast<size_t>(width_) * 3;
  uint8_t* luma = yuv_.data();
  uint8_t* cb = luma + static_cast<size_t>(width_) * height_;
  uint8_t* cr = cb + static_cast<size_t>(width_ / 2) * (height_ / 2);
  const size_t chroma = static_cast<size_t>(y / 2) * (width_ / 2);
  const uint8_t* top = rgb + y * row;
  const uint8_t* bottom = top + row;
  for (int x = x0; x < x1; x += 2) {
    const uint8_t* p[4] = {top + 3 * x, top + 3 * x + 3, bottom + 3 * x, bottom + 3 * x + 3};
    const int at[4] = {y * width_ + x, y * width_ + x + 1, (y + 1) * width_ + x,
                       (y + 1) * width_ + x + 1};
    int r = 0, g = 0, b = 0;
    for (int k = 0; k < 4; ++k) {
      luma[at[k]] = static_cast<uint8_t>(
          (kYr * p[k][0] + kYg * p[k][1] + kYb * p[k][2] + (16 << 16) + (1 << 15)) >> 16);
      r += p[k][0], g += p[k][1], b += p[k][2];
    }
    // (the sums are four pixels': two more bits to shift off)
    cb[chroma + x / 2] =
        static_cast<uint8_t>((kCbR * r + kCbG * g + kCbB * b + (128 << 18) + (1 << 17)) >> 18);
    cr[chroma + x / 2] =
        static_cast<uint8_t>((kCrR * r + kCrG * g + kCrB * b + (128 << 18) + (1 << 17)) >> 18);
  }
}

const std::vector<uint8_t>& Yuv420Frames::Convert(std::vector<uint8_t> rgb) {
  const size_t row = static_cast<size_t>(width_) * 3;
  if (rgb.size() != row * height_) {
    throw std::invalid_argument("a frame of " + std::to_string(rgb.size()) + " bytes, not " +
                                std::to_string(row * height_));
  }
  for (int y = 0; y < height_; y += 2) {
    int x0 = 0, x1 = width_;
    if (!last_.empty()) {
      // the span of the pair that differs from the last frame's (two rows, one after the other)
      const auto [top0, top1] = Differing(rgb.data() + y * row, last_.data() + y * row, width_);
      const auto [bottom0, bottom1] =
          Differing(rgb.data() + (y + 1) * row, last_.data() + (y + 1) * row, width_);
      x0 = std::min(top0, bottom0), x1 = std::max(top1, bottom1);
      if (x0 >= x1) continue;
    }
    ConvertSpan(rgb.data(), y, x0, x1);
  }
  last_ = std::move(rgb);
  return yuv_;
}

VideoEncoder::VideoEncoder(const std::string& path, int width, int height, double fps)
    : frames_(width, height) {
  int ends[2];
  if (::pipe2(ends, O_CLOEXEC) != 0) return;  // (no other child inherits either end)
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const std::string rate = std::to_string(fps);
  // x264's veryfast preset: 60 % of the medium preset's CPU time for a case, at 48 dB PSNR
  // against the frames (50 dB); in one thread: 12 % less CPU time than x264's own threads take
  // (the rendered run keeps the other core busy), for pictures as good: the six cases' videos at
  // least 57 dB PSNR against the threaded encoder's in their worst frame (84 to 104 dB on average,
  // two of them the same pictures), where either is 48 dB from the frames, and within 20 bytes of
  // their size. The frames come converted (Yuv420Frames: ffmpeg's own conversion of a whole RGB
  // frame took a third of its time), the matrix written into the stream
  std::vector<std::string> args{
      "ffmpeg",    "-loglevel",    "error",   "-y",         "-f",       "rawvideo", "-pix_fmt",
      "yuv420p",   "-s",           size,      "-framerate", rate,       "-i",       "pipe:0",
      "-c:v",      "libx264",      "-preset", "veryfast",   "-threads", "1",        "-colorspace",
      "smpte170m", "-color_range", "tv",      "-f",         "mp4",      path};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, ends[0], STDIN_FILENO);
  pid_t pid = -1;
  const int spawned = posix_spawnp(&pid, "ffmpeg", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(ends[0]);
  if (spawned != 0) {
    ::close(ends[1]);
    return;
  }
  pid_ = pid;
  fd_ = ends[1];
}

VideoEncoder::~VideoEncoder() {
  if (!started()) return;
  ::kill(pid_, SIGTERM);
  Finish();
}

bool VideoEncoder::Write(std::vector<uint8_t> rgb) {
  if (!ok_ || fd_ < 0) return false;
  const std::vector<uint8_t>& yuv = frames_.Convert(std::move(rgb));
  const uint8_t* bytes = yuv.data();
  const size_t frame_bytes = yuv.size();
  // a write to a pipe whose reader is gone raises SIGPIPE, which would end the process: blocked
  // here, and taken back if it came, so the write fails with EPIPE instead
  sigset_t pipe, old;
  sigemptyset(&pipe);
  sigaddset(&pipe, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe, &old);
  size_t done = 0;
  while (done < frame_bytes) {
    const ssize_t n = ::write(fd_, bytes + done, frame_bytes - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ok_ = false;
      break;
    }
    done += static_cast<size_t>(n);
  }
  if (!ok_) {
    const timespec now{0, 0};
    while (sigtimedwait(&pipe, nullptr, &now) == SIGPIPE) {
    }
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  return ok_;
}

bool VideoEncoder::Finish() {
  if (!started()) return false;
  ::close(fd_);
  fd_ = -1;
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  return ok_ && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace sim
