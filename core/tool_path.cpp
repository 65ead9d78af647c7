#include "core/tool_path.h"

#include <algorithm>

namespace gs {
namespace {

// Index of the last keyframe at or before t (0 when t precedes the first).
std::size_t segment_start(const std::vector<ToolKeyframe>& keys, double t) {
  auto after = std::upper_bound(keys.begin(), keys.end(), t,
                                [](double value, const ToolKeyframe& k) { return value < k.time; });
  return after == keys.begin() ? 0 : static_cast<std::size_t>(after - keys.begin() - 1);
}

Vec3d position_at(const std::vector<ToolKeyframe>& keys, double t) {
  const std::size_t i = segment_start(keys, t);
  if (t <= keys.front().time || i + 1 >= keys.size()) return keys[i].position;
  const ToolKeyframe& a = keys[i];
  const ToolKeyframe& b = keys[i + 1];
  const double s = (t - a.time) / (b.time - a.time);
  return a.position + (b.position - a.position) * s;
}

}  // namespace

ToolMotion fastest_tweezers_motion(const std::vector<ToolTrack>& tracks) {
  ToolMotion fastest;
  for (const ToolTrack& track : tracks) {
    if (track.kind != ToolKind::kTweezers) continue;
    for (std::size_t i = 0; i + 1 < track.keyframes.size(); ++i) {
      const ToolKeyframe& a = track.keyframes[i];
      const ToolKeyframe& b = track.keyframes[i + 1];
      const double speed = length(b.position - a.position) / (b.time - a.time);
      if (speed > fastest.speed) fastest = {speed, track.name, a.time, b.time};
    }
  }
  return fastest;
}

ToolCommands evaluate_tool_paths(const std::vector<ToolTrack>& tracks,
                                 const std::vector<HeatPass>& passes, double t) {
  ToolCommands out;
  for (const ToolTrack& track : tracks) {
    if (track.keyframes.empty()) continue;
    const Vec3d p = position_at(track.keyframes, t);
    const bool active = t >= track.keyframes.front().time &&
                        track.keyframes[segment_start(track.keyframes, t)].active;
    if (track.kind == ToolKind::kTweezers) {
      out.tweezers.push_back({p, track.radius, active});
    } else {
      out.burners.push_back({p, track.radius, track.temperature, active});
    }
  }
  for (const HeatPass& pass : passes) {
    const double s = std::clamp((t - pass.start) / pass.duration, 0.0, 1.0);
    const bool on = t >= pass.start && t <= pass.start + pass.duration;
    out.burners.push_back({pass.from + (pass.to - pass.from) * s, pass.radius, pass.temperature, on});
  }
  return out;
}

}  // namespace gs
