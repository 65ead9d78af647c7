// OSMesa context, loaded at run time with dlopen: libOSMesa pulls in libLLVM, which must not become
// a link dependency of the binary that goes to GPU hosts. The context renders into the renderer's
// own framebuffer object, so the OSMesa colour buffer it is bound to is a single pixel.
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <array>
#include <string>

#include "core/error.h"
#include "render/gl/gl_context.h"

namespace gs::render {
namespace {

constexpr const char* kLibrary = "libOSMesa.so.8";

using CreateContextAttribs = OSMesaContext (*)(const int*, OSMesaContext);
using MakeCurrent = GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei);
using DestroyContext = void (*)(OSMesaContext);
using GetProcAddress = OSMESAproc (*)(const char*);

[[noreturn]] void fail(const std::string& what) {
  throw RunError("osmesa: " + what);
}

template <typename Fn>
Fn symbol(void* library, const char* name) {
  void* p = dlsym(library, name);
  if (p == nullptr) fail(std::string(kLibrary) + " has no " + name + ": " + dlerror());
  return reinterpret_cast<Fn>(p);
}

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext() {
    // Never dlclosed: LLVM's global state inside does not survive being unloaded and reloaded.
    void* library = dlopen(kLibrary, RTLD_NOW | RTLD_LOCAL);
    if (library == nullptr)
      fail(std::string("cannot load ") + kLibrary + " (Debian package libosmesa6): " + dlerror());
    create_ = symbol<CreateContextAttribs>(library, "OSMesaCreateContextAttribs");
    make_current_ = symbol<MakeCurrent>(library, "OSMesaMakeCurrent");
    destroy_ = symbol<DestroyContext>(library, "OSMesaDestroyContext");
    get_proc_ = symbol<GetProcAddress>(library, "OSMesaGetProcAddress");
    for (const int major : {4, 3}) {  // 4.3 core for the compute march, else 3.3 core
      const int attribs[] = {OSMESA_FORMAT,
                             OSMESA_RGBA,
                             OSMESA_DEPTH_BITS,
                             0,
                             OSMESA_PROFILE,
                             OSMESA_CORE_PROFILE,
                             OSMESA_CONTEXT_MAJOR_VERSION,
                             major,
                             OSMESA_CONTEXT_MINOR_VERSION,
                             3,
                             0};
      context_ = create_(attribs, nullptr);
      if (context_ != nullptr) break;
    }
    if (context_ == nullptr)
      fail("OSMesaCreateContextAttribs (OpenGL 4.3 or 3.3 core) returned null");
    make_current();
  }

  ~OsmesaContext() override { destroy_(context_); }

  std::string provider() const override { return "osmesa"; }

  GlProc proc_address(const char* name) const override { return get_proc_(name); }

  void make_current() override {
    if (!make_current_(context_, pixel_.data(), GL_UNSIGNED_BYTE, 1, 1))
      fail("OSMesaMakeCurrent failed");
  }

 private:
  CreateContextAttribs create_ = nullptr;
  MakeCurrent make_current_ = nullptr;
  DestroyContext destroy_ = nullptr;
  GetProcAddress get_proc_ = nullptr;
  OSMesaContext context_ = nullptr;
  std::array<unsigned char, 4> pixel_{};  // [-] RGBA8 (1 x 1) default framebuffer, unused
};

}  // namespace

std::unique_ptr<GlContext> create_osmesa_context() {
  return std::make_unique<OsmesaContext>();
}

}  // namespace gs::render
