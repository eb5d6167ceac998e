// MuJoCo's renderer confined to a rectangle of the frame: the part of a frame that changed is
// redrawn, the rest of the off-screen buffer keeps the last frame's pixels.
//
// mjr_render clears and draws its whole viewport, and turns the scissor test off before it draws.
// MuJoCo takes every GL function from OSMesa by name (OSMesaGetProcAddress, looked up in the
// process); this unit defines that function in the executable, so MuJoCo's lookup finds it first.
// It hands out OSMesa's own functions, except some that it wraps while a RedrawOnly scope is open:
// glDisable keeps the scissor test on, glScissor narrows MuJoCo's rectangle (its clear) to the
// scope's, and glBindFramebuffer sets the scissor of the buffer it binds: the frame's rectangle
// for the frame's buffer, and for the shadow map the texels where the geoms that moved were or
// are, seen from the light (the projection and view MuJoCo sets before it binds the map).
// In a scope the line width and the lighting switch also wait: MuJoCo sets both for each line
// geom and back after it, and llvmpipe takes each change as a new state (12 to 22 us, against
// 3.4 us for a line drawn without them). glLineWidth, glEnable and glDisable record what MuJoCo
// sets and glIsEnabled answers from it; the calls of MuJoCo 2.2's renderer that draw or read GL's
// state (gl_clip.cpp's list) first bring GL's state to it where it differs, as does the scope's
// end, so that a run of lines draws with no change between its segments. Outside a scope every
// call passes through unchanged.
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

// A copy of parts of a multisampled framebuffer's colour, their samples as they are, to put back
// later (the scene under the frame's text, which the text is blended over in every frame; the
// edges of a redraw). Made and used in the calling thread's GL context.
class Backdrop {
 public:
  Backdrop() = default;
  ~Backdrop();
  Backdrop(const Backdrop&) = delete;
  Backdrop& operator=(const Backdrop&) = delete;
  // copies `rects` (each clipped to the frame) of the colour of `frame_buffer`, whose colour buffer
  // is `color_renderbuffer` (a frame of `width` x `height`); false where GL cannot
  bool Save(const std::vector<PixelRect>& rects, unsigned frame_buffer, unsigned color_renderbuffer,
            int width, int height);
  bool Save(const PixelRect& rect, unsigned frame_buffer, unsigned color_renderbuffer, int width,
            int height) {
    return Save(std::vector<PixelRect>{rect}, frame_buffer, color_renderbuffer, width, height);
  }
  // puts what Save copied back into `frame_buffer`: all of it, or `rect` where it is what was
  // saved; false where nothing is saved (for `rect`)
  bool Restore(unsigned frame_buffer) const;
  bool Restore(const PixelRect& rect, unsigned frame_buffer) const {
    return Holds(rect) && Restore(frame_buffer);
  }
  // puts back `part` of what Save copied, where it lies within it; false otherwise
  bool RestoreWithin(const PixelRect& part, unsigned frame_buffer) const;
  // whether Restore would put `rect` back
  bool Holds(const PixelRect& rect) const {
    return valid_ && saved_.size() == 1 && rect == saved_.front();
  }
  void Forget() { valid_ = false; }
  // frees its GL objects (before the context goes; the destructor does it otherwise)
  void Release();

 private:
  unsigned frame_buffer_ = 0, color_ = 0;
  int width_ = 0, height_ = 0;
  std::vector<PixelRect> saved_;
  bool valid_ = false;
};

// the buffers MuJoCo draws a frame into (mjrContext's offFBO, offColor, shadowFBO, shadowSize)
struct FrameBuffers {
  unsigned frame = 0, color = 0;  // the multisampled framebuffer, its colour renderbuffer
  int width = 0, height = 0;
  unsigned shadow = 0;  // the shadow map's framebuffer, `shadow_size` texels square
  int shadow_size = 0;
};

// While it lives, GL draws into the frame's buffer only inside `rect`, and into the shadow map
// only where `casters` project under the matrices set when it is bound; into any other buffer
// whole (the calling thread's GL context; one scope at a time per thread). Mesa 22.3's llvmpipe,
// with 4x multisampling, also writes half the samples of the column left of and the row below a
// scissor rectangle wherever a triangle or a line crosses them: the scope copies that row and
// column into `edges` when it opens and puts them back when it closes, so that no pixel outside
// `rect` changes (render_test checks every pixel outside it).
class RedrawOnly {
 public:
  RedrawOnly(const PixelRect& rect, const FrameBuffers& buffers,
             const std::vector<Capsule>& casters, Backdrop* edges);
  ~RedrawOnly();
  RedrawOnly(const RedrawOnly&) = delete;
  RedrawOnly& operator=(const RedrawOnly&) = delete;

 private:
  Backdrop* edges_;
  bool saved_ = false;
};

// whether MuJoCo has taken its GL functions from this unit (after its first rendering context)
bool Intercepting();

}  // namespace sim
