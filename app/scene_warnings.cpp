#include "app/scene_warnings.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/body_shapes.h"

namespace gs::app {
namespace {

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3g", v);
  return text;
}

struct Box {
  Vec3d lo, hi;  // [m] the bodies' particles as placed
};

Box bodies_box(const SimulationSetup& s) {
  BodyExtent box = body_extent(s.body);
  for (const MoreBody& b : s.more_bodies) box.add(body_extent(b.body));
  return {box.lo, box.hi};
}

double distance_to(const Box& b, const Vec3d& p) {
  const double dx = std::max({b.lo.x - p.x, 0.0, p.x - b.hi.x});
  const double dy = std::max({b.lo.y - p.y, 0.0, p.y - b.hi.y});
  const double dz = std::max({b.lo.z - p.z, 0.0, p.z - b.hi.z});
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// Nearest approach of the straight path a -> b to the box, sampled finely enough for a warning.
double path_distance(const Box& box, const Vec3d& a, const Vec3d& b) {
  constexpr int kSamples = 256;
  double nearest = distance_to(box, a);
  for (int k = 1; k <= kSamples; ++k)
    nearest = std::min(nearest, distance_to(box, a + (b - a) * (double(k) / kSamples)));
  return nearest;
}

// Nearest approach of a burner track while its heat is on; a negative value when it never heats.
double heating_distance(const Box& box, const ToolTrack& track) {
  double nearest = -1;
  const std::vector<ToolKeyframe>& keys = track.keyframes;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    if (!keys[k].active) continue;
    const Vec3d to = k + 1 < keys.size() ? keys[k + 1].position : keys[k].position;
    const double d = path_distance(box, keys[k].position, to);
    nearest = nearest < 0 ? d : std::min(nearest, d);
  }
  return nearest;
}

std::string flame_warning(const std::string& what, double radius, double nearest) {
  return what + " never comes within its radius " + number(radius * 1e3) +
         " mm of the glass (nearest " + number(nearest * 1e3) +
         " mm from the body as placed): it heats nothing";
}

}  // namespace

std::vector<std::string> scene_warnings(const Scenario& s, bool scripted_tools) {
  std::vector<std::string> warnings;
  const Box box = bodies_box(s);
  bool heated = false, grips = false;
  for (const ToolTrack& track : scripted_tools ? s.tools : std::vector<ToolTrack>{}) {
    const bool active = std::any_of(track.keyframes.begin(), track.keyframes.end(),
                                    [](const ToolKeyframe& k) { return k.active; });
    if (track.kind == ToolKind::kTweezers) {
      grips = grips || active;
      continue;
    }
    const double nearest = heating_distance(box, track);
    if (nearest < 0) continue;
    heated = true;
    if (nearest >= track.radius)
      warnings.push_back(flame_warning("burner '" + track.name + "'", track.radius, nearest));
  }
  for (std::size_t i = 0; i < s.heat_passes.size(); ++i) {
    const HeatPass& pass = s.heat_passes[i];
    heated = true;
    const double nearest = path_distance(box, pass.from, pass.to);
    if (nearest >= pass.radius)
      warnings.push_back(flame_warning("heat_passes." + std::to_string(i), pass.radius, nearest));
  }
  const bool warm =
      !s.physics.heat && !s.physics.viscosity;  // no temperature: every particle grips
  double hottest = s.body.temperature;
  for (const MoreBody& b : s.more_bodies) hottest = std::max(hottest, b.body.temperature);
  if (grips && !warm && hottest <= s.physics.grip_temperature && !(s.physics.heat && heated))
    warnings.push_back(std::string(s.more_bodies.empty() ? "body" : "the hottest body") +
                       ".temperature = " + number(hottest) +
                       " degC is not above physics.tweezers.grip_temperature = " +
                       number(s.physics.grip_temperature) +
                       " degC and nothing heats the glass: the tweezers grip nothing");
  return warnings;
}

bool GripWatch::closes(const ToolCommands& commands) {
  bool closing = false;
  closed_.resize(commands.tweezers.size(), false);
  for (std::size_t t = 0; t < commands.tweezers.size(); ++t) {
    closing = closing || (commands.tweezers[t].grip && !closed_[t]);
    closed_[t] = commands.tweezers[t].grip;
  }
  return closing && !warned_;
}

std::string GripWatch::after_closing(const StepStats& stats, double time, double grip_temperature) {
  if (stats.gripped > 0) return "";
  warned_ = true;
  return "tweezers closed at t = " + number(time) +
         " s and gripped no glass: no particle hotter than physics.tweezers.grip_temperature = " +
         number(grip_temperature) + " degC was within the grip radius";
}

}  // namespace gs::app
