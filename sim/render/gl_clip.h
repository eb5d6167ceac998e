// MuJoCo's renderer confined to a rectangle of the frame: the part of a frame that changed is
// redrawn, the rest of the off-screen buffer keeps the last frame's pixels.
//
// mjr_render clears and draws its whole viewport, and turns the scissor test off before it draws.
// MuJoCo takes every GL function from OSMesa by name (OSMesaGetProcAddress, looked up in the
// process); this unit defines that function in the executable, so MuJoCo's lookup finds it first.
// It hands out OSMesa's own functions, except three that it wraps while a RedrawOnly scope is open:
// glDisable keeps the scissor test on, glScissor narrows MuJoCo's rectangle (its clear) to the
// scope's, and glBindFramebuffer sets the scissor of the buffer it binds: the frame's rectangle
// for the frame's buffer, and for the shadow map the texels where the geoms that moved were or
// are, seen from the light (the projection and view MuJoCo sets before it binds the map). Outside a
// scope the three pass every call through unchanged.
//
// A pixel inside the rectangle is computed as in a whole frame (the scissor discards fragments
// outside it; what lies inside is rasterized, shaded and resolved the same), so a frame redrawn
// in part is the same bytes as the frame drawn whole wherever the pixels outside did not change
// (sim/render/damage.h finds where they may have). Where MuJoCo does not find this unit's function
// (another loader), nothing is wrapped: MuJoCo draws every frame whole, the same bytes, slower;
// Intercepting() tells which. The Backdrop below keeps the scene under the frame's text, so that
// the text, blended anew over each frame, is blended over the scene and not over the last text.
#pragma once

#include <vector>

namespace sim {

// OSMesa's library, by the names it may have (the renderer loads it when its first context is made)
inline constexpr const char* kOsMesaLibraries[] = {"libOSMesa.so.8", "libOSMesa.so"};

// a rectangle of window pixels, from the bottom left (GL's): columns [x0, x1), rows [y0, y1)
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  long area() const { return empty() ? 0 : static_cast<long>(x1 - x0) * (y1 - y0); }
  // the smallest rectangle holding both (an empty one holds nothing)
  PixelRect United(const PixelRect& o) const;
  PixelRect Intersected(const PixelRect& o) const;
  bool operator==(const PixelRect& o) const {
    return x0 == o.x0 && y0 == o.y0 && x1 == o.x1 && y1 == o.y1;
  }
};

// the points within `radius` of the segment [a, b] (world coordinates)
struct Capsule {
  float a[3], b[3], radius;
};

// While it lives, GL draws into the framebuffer `frame_buffer` only inside `rect`, and into the
// shadow map's `shadow_buffer` (`shadow_size` texels square) only where `casters` project under
// the matrices set when it is bound; into any other buffer whole (the calling thread's GL
// context; one scope at a time per thread).
class RedrawOnly {
 public:
  RedrawOnly(const PixelRect& rect, unsigned frame_buffer, unsigned shadow_buffer,
             const std::vector<Capsule>& casters, int shadow_size);
  ~RedrawOnly();
  RedrawOnly(const RedrawOnly&) = delete;
  RedrawOnly& operator=(const RedrawOnly&) = delete;
};

// A copy of part of a multisampled framebuffer's colour, its samples as they are, to put back
// later: the scene under the frame's text, which the text is blended over in every frame. Made and
// used in the calling thread's GL context.
class Backdrop {
 public:
  Backdrop() = default;
  ~Backdrop();
  Backdrop(const Backdrop&) = delete;
  Backdrop& operator=(const Backdrop&) = delete;
  // copies `rect` of the colour of `frame_buffer`, whose colour buffer is `color_renderbuffer`
  // (a frame of `width` x `height`); false where GL cannot
  bool Save(const PixelRect& rect, unsigned frame_buffer, unsigned color_renderbuffer, int width,
            int height);
  // puts what Save copied back into `frame_buffer`; false where nothing is saved for `rect`
  bool Restore(const PixelRect& rect, unsigned frame_buffer) const;
  // whether Restore would put `rect` back
  bool Holds(const PixelRect& rect) const { return valid_ && rect == saved_; }
  void Forget() { valid_ = false; }
  // frees its GL objects (before the context goes; the destructor does it otherwise)
  void Release();

 private:
  unsigned frame_buffer_ = 0, color_ = 0;
  int width_ = 0, height_ = 0;
  PixelRect saved_;
  bool valid_ = false;
};

// whether MuJoCo has taken its GL functions from this unit (after its first rendering context)
bool Intercepting();

}  // namespace sim
