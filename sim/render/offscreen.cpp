#include "sim/render/offscreen.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <stdexcept>
#include <string>

#include "sim/render/gl_clip.h"

namespace sim {

namespace {

struct OsMesa {
  decltype(&OSMesaCreateContextExt) create_context = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaDestroyContext) destroy_context = nullptr;
};

const OsMesa& LoadOsMesa() {
  static const OsMesa api = [] {
    void* lib = nullptr;
    for (const char* name : kOsMesaLibraries) {
      if ((lib = dlopen(name, RTLD_NOW | RTLD_GLOBAL)) != nullptr) break;
    }
    if (lib == nullptr)
      throw std::runtime_error(std::string("OSMesa: cannot load libOSMesa: ") + dlerror());
    OsMesa a;
    a.create_context =
        reinterpret_cast<decltype(a.create_context)>(dlsym(lib, "OSMesaCreateContextExt"));
    a.make_current = reinterpret_cast<decltype(a.make_current)>(dlsym(lib, "OSMesaMakeCurrent"));
    a.destroy_context =
        reinterpret_cast<decltype(a.destroy_context)>(dlsym(lib, "OSMesaDestroyContext"));
    if (!a.create_context || !a.make_current || !a.destroy_context) {
      dlclose(lib);
      throw std::runtime_error("OSMesa: libOSMesa lacks the context functions");
    }
    return a;
  }();
  return api;
}

}  // namespace

OffscreenContext::OffscreenContext(int width, int height) {
  const OsMesa& osmesa = LoadOsMesa();
  OSMesaContext context = osmesa.create_context(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (context == nullptr) throw std::runtime_error("OSMesa: cannot create a context");
  buffer_.resize(static_cast<size_t>(width) * height * 4);
  if (!osmesa.make_current(context, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
    osmesa.destroy_context(context);
    throw std::runtime_error("OSMesa: cannot make the context current");
  }
  context_ = context;
}

OffscreenContext::~OffscreenContext() {
  LoadOsMesa().destroy_context(static_cast<OSMesaContext>(context_));
}

}  // namespace sim
