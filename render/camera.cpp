// Keyframe interpolation of camera and light (scenario `camera:` / `light:` keyframes; a light-move
// tool track writes light keyframes).
#include <cstddef>
#include <vector>

#include "render/renderer.h"

namespace gs::render {
namespace {

// Linear blend of `field` (and `second_field`, when given) between the keyframes around t.
template <typename Keyframe>
Keyframe interpolate(const std::vector<Keyframe>& keys, double t, Vec3d Keyframe::*field,
                     Vec3d Keyframe::*second_field) {
  if (keys.empty()) return Keyframe{};
  // !(t > ...): a NaN time takes the first keyframe instead of running the search below off the
  // end.
  if (!(t > keys.front().time)) return keys.front();
  if (t >= keys.back().time) return keys.back();
  std::size_t i = 0;
  while (keys[i + 1].time < t) ++i;
  const Keyframe& a = keys[i];
  const Keyframe& b = keys[i + 1];
  const double span = b.time - a.time;
  const double w = span > 0 ? (t - a.time) / span : 1.0;
  Keyframe out = a;
  out.time = t;
  out.*field = (1.0 - w) * (a.*field) + w * (b.*field);
  if (second_field != nullptr)
    out.*second_field = (1.0 - w) * (a.*second_field) + w * (b.*second_field);
  return out;
}

}  // namespace

CameraKeyframe camera_at(const CameraSpec& spec, double t) {
  return interpolate(spec.keyframes, t, &CameraKeyframe::position, &CameraKeyframe::target);
}

LightKeyframe light_at(const LightSpec& spec, double t) {
  return interpolate<LightKeyframe>(spec.keyframes, t, &LightKeyframe::position, nullptr);
}

}  // namespace gs::render
