#include "sim/render/gl_clip.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <type_traits>

namespace sim {

PixelRect PixelRect::United(const PixelRect& o) const {
  if (empty()) return o;
  if (o.empty()) return *this;
  return {std::min(x0, o.x0), std::min(y0, o.y0), std::max(x1, o.x1), std::max(y1, o.y1)};
}

PixelRect PixelRect::Intersected(const PixelRect& o) const {
  return {std::max(x0, o.x0), std::max(y0, o.y0), std::min(x1, o.x1), std::min(y1, o.y1)};
}

namespace {

using GetProc = OSMESAproc (*)(const char*);

// OSMesa's own function (the renderer has loaded the library before MuJoCo asks for any)
GetProc RealGetProc() {
  static const GetProc real = [] {
    for (const char* name : kOsMesaLibraries) {
      if (void* lib = dlopen(name, RTLD_NOW | RTLD_NOLOAD)) {
        return reinterpret_cast<GetProc>(dlsym(lib, "OSMesaGetProcAddress"));
      }
    }
    return static_cast<GetProc>(nullptr);
  }();
  return real;
}

// OSMesa's own GL functions that this unit calls
struct Real {
  void (*enable)(GLenum) = nullptr;
  void (*disable)(GLenum) = nullptr;
  GLboolean (*is_enabled)(GLenum) = nullptr;
  void (*line_width)(GLfloat) = nullptr;
  void (*scissor)(GLint, GLint, GLsizei, GLsizei) = nullptr;
  void (*get_floats)(GLenum, GLfloat*) = nullptr;
  PFNGLBINDFRAMEBUFFERPROC bind_framebuffer = nullptr;
  PFNGLGENFRAMEBUFFERSPROC gen_framebuffers = nullptr;
  PFNGLDELETEFRAMEBUFFERSPROC delete_framebuffers = nullptr;
  PFNGLGENRENDERBUFFERSPROC gen_renderbuffers = nullptr;
  PFNGLDELETERENDERBUFFERSPROC delete_renderbuffers = nullptr;
  PFNGLBINDRENDERBUFFERPROC bind_renderbuffer = nullptr;
  PFNGLGETRENDERBUFFERPARAMETERIVPROC renderbuffer_parameter = nullptr;
  PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC storage = nullptr;
  PFNGLFRAMEBUFFERRENDERBUFFERPROC attach = nullptr;
  PFNGLCHECKFRAMEBUFFERSTATUSPROC status = nullptr;
  PFNGLBLITFRAMEBUFFERPROC blit = nullptr;
  bool complete = false;  // every one found (OSMesa gives a name it does not know a stub that
                          // does nothing: render_test checks that the backdrop is put back)
};

const Real& RealGl() {
  static const Real real = [] {
    Real r;
    const GetProc get = RealGetProc();
    if (get == nullptr) return r;
    auto load = [get](const char* name, auto* f) {
      *f = reinterpret_cast<std::remove_pointer_t<decltype(f)>>(get(name));
    };
    load("glEnable", &r.enable);
    load("glDisable", &r.disable);
    load("glIsEnabled", &r.is_enabled);
    load("glLineWidth", &r.line_width);
    load("glScissor", &r.scissor);
    load("glGetFloatv", &r.get_floats);
    load("glBindFramebuffer", &r.bind_framebuffer);
    load("glGenFramebuffers", &r.gen_framebuffers);
    load("glDeleteFramebuffers", &r.delete_framebuffers);
    load("glGenRenderbuffers", &r.gen_renderbuffers);
    load("glDeleteRenderbuffers", &r.delete_renderbuffers);
    load("glBindRenderbuffer", &r.bind_renderbuffer);
    load("glGetRenderbufferParameteriv", &r.renderbuffer_parameter);
    load("glRenderbufferStorageMultisample", &r.storage);
    load("glFramebufferRenderbuffer", &r.attach);
    load("glCheckFramebufferStatus", &r.status);
    load("glBlitFramebuffer", &r.blit);
    r.complete = r.enable && r.disable && r.is_enabled && r.line_width && r.scissor &&
                 r.get_floats && r.bind_framebuffer && r.gen_framebuffers &&
                 r.delete_framebuffers && r.gen_renderbuffers && r.delete_renderbuffers &&
                 r.bind_renderbuffer && r.renderbuffer_parameter && r.storage && r.attach &&
                 r.status && r.blit;
    return r;
  }();
  return real;
}

// the open scope of this thread: its rectangle, the frame's buffer, whether that buffer is bound
struct Clip {
  bool open = false;
  PixelRect rect;     // the frame's
  PixelRect current;  // the bound buffer's: the frame's or the shadow map's
  GLuint frame_buffer = 0, shadow_buffer = 0;
  const std::vector<Capsule>* casters = nullptr;
  int shadow_size = 0;
};
thread_local Clip clip;
std::atomic<bool> intercepting{false};

// the line width and the lighting switch while a scope is open, as MuJoCo set them and as GL has
// them (the header: they wait for a call that draws or reads them)
struct Deferred {
  GLfloat width = 1.0f, gl_width = 1.0f;  // as MuJoCo set it, as GL has it
  GLboolean lighting = GL_FALSE, gl_lighting = GL_FALSE;
};
thread_local Deferred deferred;

// both as GL has them (when a scope opens)
void ReadDeferred() {
  RealGl().get_floats(GL_LINE_WIDTH, &deferred.gl_width);
  deferred.gl_lighting = RealGl().is_enabled(GL_LIGHTING);
  deferred.width = deferred.gl_width, deferred.lighting = deferred.gl_lighting;
}

// GL's state made what MuJoCo set
void Settle() {
  if (!clip.open) return;
  if (deferred.width != deferred.gl_width) {
    RealGl().line_width(deferred.width);
    deferred.gl_width = deferred.width;
  }
  if (deferred.lighting != deferred.gl_lighting) {
    (deferred.lighting ? RealGl().enable : RealGl().disable)(GL_LIGHTING);
    deferred.gl_lighting = deferred.lighting;
  }
}

void ScissorOn(const PixelRect& r) {
  RealGl().enable(GL_SCISSOR_TEST);
  RealGl().scissor(r.x0, r.y0, std::max(0, r.x1 - r.x0), std::max(0, r.y1 - r.y0));
}

// texels of the shadow map (MuJoCo draws it in the viewport (1, 1, size - 2, size - 2)) to draw
// again: around the casters' projections under the current projection and view; the whole map
// where one is not in front
constexpr int kShadowMarginTexels = 2;
PixelRect ShadowTexels() {
  const int size = clip.shadow_size;
  const PixelRect whole{0, 0, size, size};
  float projection[16], view[16];
  RealGl().get_floats(GL_PROJECTION_MATRIX, projection);
  RealGl().get_floats(GL_MODELVIEW_MATRIX, view);
  // a directional light's projection is orthographic (its last row 0 0 0 1): a sphere's texels
  // are then its centre's, the radius times the length of the map's row around it
  float m[16];  // projection x view
  for (int col = 0; col < 4; ++col) {
    for (int row = 0; row < 4; ++row) {
      m[4 * col + row] = 0.0f;
      for (int k = 0; k < 4; ++k) m[4 * col + row] += projection[4 * k + row] * view[4 * col + k];
    }
  }
  const bool orthographic = m[3] == 0.0f && m[7] == 0.0f && m[11] == 0.0f && m[15] == 1.0f;
  const float row_x = std::sqrt(m[0] * m[0] + m[4] * m[4] + m[8] * m[8]);
  const float row_y = std::sqrt(m[1] * m[1] + m[5] * m[5] + m[9] * m[9]);
  PixelRect texels;
  for (const Capsule& c : *clip.casters) {
    float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
    for (const float* end : {c.a, c.b}) {
      if (orthographic) {
        const float qx = m[0] * end[0] + m[4] * end[1] + m[8] * end[2] + m[12];
        const float qy = m[1] * end[0] + m[5] * end[1] + m[9] * end[2] + m[13];
        for (const float sign : {-1.0f, 1.0f}) {
          const float x = 1.0f + (qx + sign * c.radius * row_x + 1.0f) * 0.5f * (size - 2);
          const float y = 1.0f + (qy + sign * c.radius * row_y + 1.0f) * 0.5f * (size - 2);
          if (!std::isfinite(x) || !std::isfinite(y)) return whole;
          x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
        }
        continue;
      }
      for (int corner = 0; corner < 8; ++corner) {
        const float p[4] = {end[0] + (corner & 1 ? c.radius : -c.radius),
                            end[1] + (corner & 2 ? c.radius : -c.radius),
                            end[2] + (corner & 4 ? c.radius : -c.radius), 1.0f};
        float e[4], q[4];  // eye and clip coordinates (column-major matrices)
        for (int i = 0; i < 4; ++i)
          e[i] = view[i] * p[0] + view[4 + i] * p[1] + view[8 + i] * p[2] + view[12 + i] * p[3];
        for (int i = 0; i < 4; ++i) {
          q[i] = projection[i] * e[0] + projection[4 + i] * e[1] + projection[8 + i] * e[2] +
                 projection[12 + i] * e[3];
        }
        if (!(q[3] > 1e-6f)) return whole;
        const float x = 1.0f + (q[0] / q[3] + 1.0f) * 0.5f * (size - 2);
        const float y = 1.0f + (q[1] / q[3] + 1.0f) * 0.5f * (size - 2);
        if (!std::isfinite(x) || !std::isfinite(y)) return whole;
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
    }
    // (clamped to just beyond the map before the casts)
    auto texel = [size](float v) { return std::clamp(v, -1.0f, size + 1.0f); };
    const PixelRect r{static_cast<int>(std::floor(texel(x0))) - kShadowMarginTexels,
                      static_cast<int>(std::floor(texel(y0))) - kShadowMarginTexels,
                      static_cast<int>(std::ceil(texel(x1))) + kShadowMarginTexels,
                      static_cast<int>(std::ceil(texel(y1))) + kShadowMarginTexels};
    texels = texels.United(r.Intersected(whole));
  }
  return texels;
}

void WrappedDisable(GLenum cap) {
  if (cap == GL_SCISSOR_TEST && clip.open) return;
  if (cap == GL_LIGHTING && clip.open) {
    deferred.lighting = GL_FALSE;
    return;
  }
  RealGl().disable(cap);
}

void WrappedEnable(GLenum cap) {
  if (cap == GL_LIGHTING && clip.open) {
    deferred.lighting = GL_TRUE;
    return;
  }
  RealGl().enable(cap);
}

GLboolean WrappedIsEnabled(GLenum cap) {
  if (cap == GL_LIGHTING && clip.open) return deferred.lighting;
  return RealGl().is_enabled(cap);
}

void WrappedLineWidth(GLfloat width) {
  if (!clip.open) return RealGl().line_width(width);
  deferred.width = width;
}

// a GL function's name, as a template argument
template <size_t N>
struct GlName {
  char text[N];
  constexpr GlName(const char (&name)[N]) { std::copy_n(name, N, text); }
};

// the GL function `kName` of type F, called with the deferred state settled first
template <GlName kName, typename F>
struct SettledFirst;
template <GlName kName, typename R, typename... A>
struct SettledFirst<kName, R (*)(A...)> {
  static inline R (*real)(A...) = nullptr;
  static R Call(A... a) {
    Settle();
    return real(a...);
  }
};

struct Wrapper {
  const char* name;
  OSMESAproc call;
  void (*set_real)(OSMESAproc);
};
template <GlName kName, typename F>
Wrapper Settling() {
  using W = SettledFirst<kName, F>;
  return {kName.text, reinterpret_cast<OSMESAproc>(&W::Call),
          [](OSMESAproc f) { W::real = reinterpret_cast<decltype(W::real)>(f); }};
}

// the functions that MuJoCo 2.2's renderer calls (its code, read) that draw, or read the state
// that waits (a raster position's colour is lit); MuJoCo's display lists hold no state of it
const Wrapper kSettledFirst[] = {
    Settling<"glBegin", decltype(&glBegin)>(),
    Settling<"glCallList", decltype(&glCallList)>(),
    Settling<"glCallLists", decltype(&glCallLists)>(),
    Settling<"glDrawArrays", decltype(&glDrawArrays)>(),
    Settling<"glDrawArraysEXT", decltype(&glDrawArrays)>(),
    Settling<"glDrawElements", decltype(&glDrawElements)>(),
    Settling<"glBitmap", decltype(&glBitmap)>(),
    Settling<"glDrawPixels", decltype(&glDrawPixels)>(),
    Settling<"glRasterPos2i", decltype(&glRasterPos2i)>(),
    Settling<"glRasterPos3f", decltype(&glRasterPos3f)>(),
    Settling<"glRasterPos3i", decltype(&glRasterPos3i)>(),
    Settling<"glWindowPos2i", decltype(&glRasterPos2i)>(),
    Settling<"glWindowPos2iARB", decltype(&glRasterPos2i)>(),
    Settling<"glGetBooleanv", decltype(&glGetBooleanv)>(),
    Settling<"glGetFloatv", decltype(&glGetFloatv)>(),
    Settling<"glGetIntegerv", decltype(&glGetIntegerv)>(),
};

void WrappedScissor(GLint x, GLint y, GLsizei w, GLsizei h) {
  if (!clip.open) return RealGl().scissor(x, y, w, h);
  const PixelRect r = PixelRect{x, y, x + w, y + h}.Intersected(clip.current);
  RealGl().scissor(r.x0, r.y0, std::max(0, r.x1 - r.x0), std::max(0, r.y1 - r.y0));
}

void WrappedBindFramebuffer(GLenum target, GLuint buffer) {
  RealGl().bind_framebuffer(target, buffer);
  if (!clip.open || target == GL_READ_FRAMEBUFFER) return;
  if (buffer == clip.frame_buffer) {
    clip.current = clip.rect;
  } else if (buffer == clip.shadow_buffer) {
    clip.current = ShadowTexels();
  } else {  // another buffer: drawn whole
    clip.current = {0, 0, 1 << 16, 1 << 16};
  }
  ScissorOn(clip.current);
}

}  // namespace

namespace {

void Blit(GLuint from, GLuint to, const PixelRect& r) {
  RealGl().bind_framebuffer(GL_READ_FRAMEBUFFER, from);
  RealGl().bind_framebuffer(GL_DRAW_FRAMEBUFFER, to);
  RealGl().blit(r.x0, r.y0, r.x1, r.y1, r.x0, r.y0, r.x1, r.y1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

// the pixels next to `r` that llvmpipe's scissor lets through (see the header): the row below it
// and the column left of it, with their common corner
std::vector<PixelRect> Leaks(const PixelRect& r) {
  return {{r.x0 - 1, r.y0 - 1, r.x1, r.y0}, {r.x0 - 1, r.y0, r.x0, r.y1}};
}

}  // namespace

RedrawOnly::RedrawOnly(const PixelRect& rect, const FrameBuffers& buffers,
                       const std::vector<Capsule>& casters, Backdrop* edges)
    : edges_(edges) {
  // (blits pass the scissor test: it is off for the copy)
  RealGl().disable(GL_SCISSOR_TEST);
  saved_ = edges_ != nullptr &&
           edges_->Save(Leaks(rect), buffers.frame, buffers.color, buffers.width, buffers.height);
  ReadDeferred();
  clip.open = true;
  clip.rect = clip.current = rect;
  clip.frame_buffer = buffers.frame;
  clip.shadow_buffer = buffers.shadow;
  clip.casters = &casters;
  clip.shadow_size = buffers.shadow_size;
  RealGl().bind_framebuffer(GL_FRAMEBUFFER, buffers.frame);
  ScissorOn(clip.rect);
}

RedrawOnly::~RedrawOnly() {
  Settle();
  clip.open = false;
  clip.casters = nullptr;
  RealGl().bind_framebuffer(GL_FRAMEBUFFER, clip.frame_buffer);
  RealGl().disable(GL_SCISSOR_TEST);
  if (saved_) edges_->Restore(clip.frame_buffer);
}

Backdrop::~Backdrop() { Release(); }

void Backdrop::Release() {
  if (frame_buffer_ != 0) RealGl().delete_framebuffers(1, &frame_buffer_);
  if (color_ != 0) RealGl().delete_renderbuffers(1, &color_);
  frame_buffer_ = color_ = 0;
  valid_ = false;
}

bool Backdrop::Save(const std::vector<PixelRect>& rects, unsigned frame_buffer,
                    unsigned color_renderbuffer, int width, int height) {
  const Real& gl = RealGl();
  valid_ = false;
  saved_.clear();
  const PixelRect frame{0, 0, width, height};
  for (const PixelRect& r : rects) {
    if (!r.Intersected(frame).empty()) saved_.push_back(r.Intersected(frame));
  }
  if (!gl.complete || saved_.empty()) return false;
  if (frame_buffer_ == 0 || width != width_ || height != height_) {
    // a colour buffer of the frame's format, size and samples
    GLint format = 0, samples = 0;
    gl.bind_renderbuffer(GL_RENDERBUFFER, color_renderbuffer);
    gl.renderbuffer_parameter(GL_RENDERBUFFER, GL_RENDERBUFFER_INTERNAL_FORMAT, &format);
    gl.renderbuffer_parameter(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &samples);
    if (color_ == 0) gl.gen_renderbuffers(1, &color_);
    gl.bind_renderbuffer(GL_RENDERBUFFER, color_);
    gl.storage(GL_RENDERBUFFER, samples, format, width, height);
    if (frame_buffer_ == 0) gl.gen_framebuffers(1, &frame_buffer_);
    gl.bind_framebuffer(GL_FRAMEBUFFER, frame_buffer_);
    gl.attach(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
    const bool complete = gl.status(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    gl.bind_framebuffer(GL_FRAMEBUFFER, frame_buffer);
    if (!complete) return false;
    width_ = width, height_ = height;
  }
  for (const PixelRect& r : saved_) Blit(frame_buffer, frame_buffer_, r);
  gl.bind_framebuffer(GL_FRAMEBUFFER, frame_buffer);
  valid_ = true;
  return true;
}

bool Backdrop::Restore(unsigned frame_buffer) const {
  if (!valid_) return false;
  for (const PixelRect& r : saved_) Blit(frame_buffer_, frame_buffer, r);
  RealGl().bind_framebuffer(GL_FRAMEBUFFER, frame_buffer);
  return true;
}

bool Backdrop::RestoreWithin(const PixelRect& part, unsigned frame_buffer) const {
  if (!valid_ || saved_.size() != 1 || part.empty() || !(part.Intersected(saved_[0]) == part))
    return false;
  Blit(frame_buffer_, frame_buffer, part);
  RealGl().bind_framebuffer(GL_FRAMEBUFFER, frame_buffer);
  return true;
}

bool Intercepting() { return intercepting.load(); }

}  // namespace sim

// MuJoCo's lookup of the GL functions (see the header); exported from the executable by the link
// option that CMakeLists.txt gives the render layer
extern "C" __attribute__((visibility("default"))) OSMESAproc OSMesaGetProcAddress(
    const char* name) {
  using sim::intercepting;
  const sim::GetProc real = sim::RealGetProc();
  if (real == nullptr) return nullptr;
  if (std::strcmp(name, "glDisable") == 0) {
    intercepting = true;
    return reinterpret_cast<OSMESAproc>(&sim::WrappedDisable);
  }
  if (std::strcmp(name, "glScissor") == 0)
    return reinterpret_cast<OSMESAproc>(&sim::WrappedScissor);
  if (std::strcmp(name, "glBindFramebuffer") == 0)
    return reinterpret_cast<OSMESAproc>(&sim::WrappedBindFramebuffer);
  if (std::strcmp(name, "glEnable") == 0) return reinterpret_cast<OSMESAproc>(&sim::WrappedEnable);
  if (std::strcmp(name, "glIsEnabled") == 0)
    return reinterpret_cast<OSMESAproc>(&sim::WrappedIsEnabled);
  if (std::strcmp(name, "glLineWidth") == 0)
    return reinterpret_cast<OSMESAproc>(&sim::WrappedLineWidth);
  for (const sim::Wrapper& w : sim::kSettledFirst) {
    if (std::strcmp(name, w.name) == 0) {
      const OSMESAproc f = real(name);
      if (f == nullptr) return nullptr;
      w.set_real(f);
      return w.call;
    }
  }
  return real(name);
}
