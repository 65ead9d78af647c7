#include "render/gl/gl_context.h"

#include <cstdlib>
#include <string>

#include "core/error.h"

namespace gs::render {

GlChoice parse_gl_choice(std::string_view value, std::string_view source) {
  if (value == "auto") return GlChoice::kAuto;
  if (value == "egl") return GlChoice::kEgl;
  if (value == "osmesa") return GlChoice::kOsmesa;
  throw InputError(std::string(source) + ": '" + std::string(value) +
                   "' is not a GL context provider; allowed: auto, egl, osmesa");
}

GlChoice effective_gl_choice(GlChoice spec_choice) {
  if (spec_choice != GlChoice::kAuto) return spec_choice;
  const char* env = std::getenv("GLASSSIM_GL");
  if (env == nullptr || *env == '\0') return GlChoice::kAuto;
  return parse_gl_choice(env, "GLASSSIM_GL");
}

std::unique_ptr<GlContext> create_gl_context(GlChoice choice) {
  if (choice == GlChoice::kEgl) return create_egl_context();
  if (choice == GlChoice::kOsmesa) return create_osmesa_context();
  std::string egl_reason;
  try {
    return create_egl_context();
  } catch (const RunError& e) {
    egl_reason = e.what();
  }
  try {
    return create_osmesa_context();
  } catch (const RunError& e) {
    throw RunError("no GL context (--gl auto): " + egl_reason + "; then " + e.what());
  }
}

}  // namespace gs::render
