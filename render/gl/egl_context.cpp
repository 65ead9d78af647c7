// EGL context through libepoxy (which loads libEGL.so.1 at run time): an EGL device (NVIDIA, via
// EGL_EXT_platform_device) or Mesa surfaceless, no window system, a 3.3 core context made current
// without a surface (EGL_KHR_surfaceless_context); the renderer draws into its own framebuffer
// object.
#include <dlfcn.h>
#include <epoxy/egl.h>

#include <cstdio>
#include <string>
#include <vector>

#include "core/error.h"
#include "render/gl/gl_context.h"

namespace gs::render {
namespace {

std::string egl_error_text() {
  const EGLint code = eglGetError();
  const char* name = "unknown";
  switch (code) {
    case EGL_SUCCESS:
      name = "EGL_SUCCESS";
      break;
    case EGL_NOT_INITIALIZED:
      name = "EGL_NOT_INITIALIZED";
      break;
    case EGL_BAD_ACCESS:
      name = "EGL_BAD_ACCESS";
      break;
    case EGL_BAD_ALLOC:
      name = "EGL_BAD_ALLOC";
      break;
    case EGL_BAD_ATTRIBUTE:
      name = "EGL_BAD_ATTRIBUTE";
      break;
    case EGL_BAD_CONFIG:
      name = "EGL_BAD_CONFIG";
      break;
    case EGL_BAD_CONTEXT:
      name = "EGL_BAD_CONTEXT";
      break;
    case EGL_BAD_DISPLAY:
      name = "EGL_BAD_DISPLAY";
      break;
    case EGL_BAD_MATCH:
      name = "EGL_BAD_MATCH";
      break;
    case EGL_BAD_PARAMETER:
      name = "EGL_BAD_PARAMETER";
      break;
    case EGL_BAD_SURFACE:
      name = "EGL_BAD_SURFACE";
      break;
  }
  char hex[16];
  std::snprintf(hex, sizeof hex, "0x%04X", static_cast<unsigned>(code));
  return std::string(name) + " (" + hex + ")";
}

[[noreturn]] void fail(const std::string& what) {
  throw RunError("egl: " + what);
}

struct Display {
  EGLDisplay display = EGL_NO_DISPLAY;
  std::string name;
};

// GPU devices only: Mesa also lists its software device here, which surfaceless already covers.
Display open_device_display() {
  if (!epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_platform_device"))
    fail("EGL_EXT_platform_device is not available (no GPU EGL driver)");
  EGLint count = 0;
  if (!eglQueryDevicesEXT(0, nullptr, &count)) fail("eglQueryDevicesEXT: " + egl_error_text());
  std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
  if (count > 0 && !eglQueryDevicesEXT(count, devices.data(), &count))
    fail("eglQueryDevicesEXT: " + egl_error_text());
  std::string tried;
  for (EGLint i = 0; i < count; ++i) {
    const char* ext = eglQueryDeviceStringEXT(devices[i], EGL_EXTENSIONS);
    if (ext != nullptr && std::string(ext).find("EGL_MESA_device_software") != std::string::npos)
      continue;
    EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
    EGLint major = 0, minor = 0;
    if (d != EGL_NO_DISPLAY && eglInitialize(d, &major, &minor))
      return {d, "egl device " + std::to_string(i)};
    tried += " device " + std::to_string(i) + ": " + egl_error_text() + ";";
  }
  fail("no usable EGL GPU device among " + std::to_string(count) + " listed;" + tried);
}

Display open_surfaceless_display() {
  if (!epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_MESA_platform_surfaceless"))
    fail("EGL_MESA_platform_surfaceless is not available (libegl-mesa0 missing?)");
  EGLDisplay d =
      eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  EGLint major = 0, minor = 0;
  if (d == EGL_NO_DISPLAY || !eglInitialize(d, &major, &minor))
    fail("surfaceless display: " + egl_error_text());
  return {d, "egl surfaceless"};
}

class EglContext final : public GlContext {
 public:
  explicit EglContext(EglTarget target) {
    // epoxy aborts the process when libEGL is missing, so check for it first and fail cleanly.
    if (dlopen("libEGL.so.1", RTLD_NOW | RTLD_GLOBAL) == nullptr)
      fail(std::string("cannot load libEGL.so.1: ") + dlerror());
    Display d;
    if (target == EglTarget::kDevice) {
      d = open_device_display();
    } else if (target == EglTarget::kMesaSurfaceless) {
      d = open_surfaceless_display();
    } else {
      try {
        d = open_device_display();
      } catch (const RunError&) {
        d = open_surfaceless_display();
      }
    }
    display_ = d.display;
    name_ = d.name;
    if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI(EGL_OPENGL_API): " + egl_error_text());
    // Pbuffer configs: surfaceless and device displays offer no window configs (the default).
    const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                     EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configs = 0;
    if (!eglChooseConfig(display_, config_attribs, &config, 1, &configs) || configs < 1)
      fail(name_ + ": no config with EGL_OPENGL_BIT: " + egl_error_text());
    // 4.3 core for the compute march, else 3.3 core: NVIDIA gives the version asked for, not its
    // highest.
    for (const EGLint major : {4, 3}) {
      const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                        major,
                                        EGL_CONTEXT_MINOR_VERSION,
                                        3,
                                        EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                        EGL_NONE};
      context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attribs);
      if (context_ != EGL_NO_CONTEXT) break;
    }
    if (context_ == EGL_NO_CONTEXT)
      fail(name_ + ": eglCreateContext (OpenGL 4.3 or 3.3 core): " + egl_error_text());
    make_current();
  }

  ~EglContext() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    // No eglTerminate: the display is shared by every context of the process on that device.
    eglDestroyContext(display_, context_);
  }

  std::string provider() const override { return name_; }

  GlProc proc_address(const char* name) const override { return eglGetProcAddress(name); }

  void make_current() override {
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      fail(name_ + ": eglMakeCurrent without surface: " + egl_error_text());
  }

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  std::string name_;
};

}  // namespace

std::unique_ptr<GlContext> create_egl_context(EglTarget target) {
  return std::make_unique<EglContext>(target);
}

}  // namespace gs::render
