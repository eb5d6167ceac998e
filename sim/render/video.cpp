#include "sim/render/video.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <vector>

extern char** environ;

namespace sim {

VideoEncoder::VideoEncoder(const std::string& path, int width, int height, double fps)
    : frame_bytes_(static_cast<size_t>(width) * height * 3) {
  int ends[2];
  if (::pipe2(ends, O_CLOEXEC) != 0) return;  // (no other child inherits either end)
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const std::string rate = std::to_string(fps);
  // x264's veryfast preset: 60 % of the medium preset's CPU time for a case, at 48 dB PSNR
  // against the frames (50 dB); in one thread: 12 % less CPU time than x264's own threads take
  // (the rendered run keeps the other core busy), for pictures as good: the six cases' videos at
  // least 57 dB PSNR against the threaded encoder's in their worst frame (84 to 104 dB on average,
  // two of them the same pictures), where either is 48 dB from the frames, and within 20 bytes of
  // their size
  std::vector<std::string> args{"ffmpeg",     "-loglevel", "error",    "-y",       "-f",
                                "rawvideo",   "-pix_fmt",  "rgb24",    "-s",       size,
                                "-framerate", rate,        "-i",       "pipe:0",   "-c:v",
                                "libx264",    "-preset",   "veryfast", "-threads", "1",
                                "-pix_fmt",   "yuv420p",   "-f",       "mp4",      path};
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

bool VideoEncoder::Write(const uint8_t* rgb) {
  if (!ok_ || fd_ < 0) return false;
  // a write to a pipe whose reader is gone raises SIGPIPE, which would end the process: blocked
  // here, and taken back if it came, so the write fails with EPIPE instead
  sigset_t pipe, old;
  sigemptyset(&pipe);
  sigaddset(&pipe, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe, &old);
  size_t done = 0;
  while (done < frame_bytes_) {
    const ssize_t n = ::write(fd_, rgb + done, frame_bytes_ - done);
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
