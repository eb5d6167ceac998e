// An off-screen GL context of OSMesa (no display, no GPU), current in the thread that made it.
//
// OSMesa is loaded when the first context is made: it brings LLVM (about 50 MB resident and 80 ms
// of relocations), which a run without frames should not pay. MuJoCo finds the GL functions in it
// by itself (OSMesaGetProcAddress: sim/render/gl_clip.h).
#pragma once

#include <cstdint>
#include <vector>

namespace sim {

class OffscreenContext {
 public:
  // an RGBA context with a 24-bit depth and an 8-bit stencil buffer, `width` x `height` pixels;
  // throws std::runtime_error where OSMesa cannot be loaded or cannot make one
  OffscreenContext(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

 private:
  void* context_ = nullptr;  // (an OSMesaContext)
  std::vector<uint8_t> buffer_;
};

}  // namespace sim
