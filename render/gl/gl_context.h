// A headless OpenGL >= 3.3 core context, made current on the calling thread. The renderer never
// picks the provider itself: the caller names one (RenderSpec.gl, `--gl`, env GLASSSIM_GL), checked
// against an allow-list. GL entry points are resolved through proc_address() into a per-context
// glad table.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "core/render_spec.h"

namespace gs::render {

using GlProc = void (*)();

// Which EGL display to open: a GPU through EGL_EXT_platform_device (NVIDIA), or Mesa's software
// renderer without a window system (EGL_MESA_platform_surfaceless, llvmpipe), which golden frames
// use.
enum class EglTarget { kAny, kDevice, kMesaSurfaceless };

class GlContext {
 public:
  virtual ~GlContext() = default;
  // "egl device 0", "egl surfaceless", "osmesa": which provider made the context.
  virtual std::string provider() const = 0;
  // Resolves a core or extension GL entry point of this context.
  virtual GlProc proc_address(const char* name) const = 0;
  // Makes the context current on the calling thread (another renderer may have switched it).
  virtual void make_current() = 0;
};

// Throws RunError naming the provider and why it failed (EGL error code, missing library). kAny
// prefers a GPU device and falls back to Mesa surfaceless.
std::unique_ptr<GlContext> create_egl_context(EglTarget target = EglTarget::kAny);
std::unique_ptr<GlContext> create_osmesa_context();

// kAuto tries EGL, then OSMesa; the error lists every reason when both fail.
std::unique_ptr<GlContext> create_gl_context(GlChoice choice);

// Parses "auto" | "egl" | "osmesa"; `source` names where the value came from ("--gl",
// "GLASSSIM_GL") and appears in the InputError together with the allowed values.
GlChoice parse_gl_choice(std::string_view value, std::string_view source);

// The choice a renderer uses: an explicit `spec_choice` (scenario or --gl) wins; kAuto is refined
// by env GLASSSIM_GL when that is set (validated like --gl).
GlChoice effective_gl_choice(GlChoice spec_choice);

}  // namespace gs::render
