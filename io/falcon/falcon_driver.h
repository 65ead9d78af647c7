// From the Falcon to the tools: the device -> scene mapping of FalconSpec and the replay driver
// that turns a recorded log into ToolCommands at any simulation time.
#pragma once

#include <algorithm>

#include "core/tool_command.h"
#include "core/tool_path.h"
#include "io/falcon/falcon_kinematics_stamper1997.h"
#include "io/falcon/falcon_log.h"
#include "io/scenario.h"

namespace gs::falcon {

// scene = R * (scale * device) + offset, R = Rz * Ry * Rx (turned about x, then y, then z).
struct SceneMapping {
  explicit SceneMapping(const FalconSpec& spec);
  Vec3d to_scene(const Vec3d& device) const;         // [m] -> [m]
  Vec3d vector_to_device(const Vec3d& scene) const;  // R^T v: directions and forces
  Mat3 rotation;
  FalconSpec spec;
};

// One tweezers and one burner, both at the device point: the tweezers grip while the grip button
// is held in pull mode, the burner heats in heat mode.
ToolCommands commands_for(const SceneMapping& mapping, const Vec3d& device_position,
                          std::uint8_t buttons, FalconMode mode);

// The Falcon's commands with the scene's own heat passes added: lampworkers hold the glass in a
// torch fixed on the bench, so a scenario's heat passes burn while the device drives its tools
// (the scenario's scripted tweezers are not used).
ToolCommands with_bench_torches(ToolCommands commands, const std::vector<HeatPass>& heat_passes,
                                double t);

// Pull/heat mode from the mode button: each press (not release) flips it; sessions start in pull.
class ModeToggle {
 public:
  explicit ModeToggle(int mode_button) : bit_(mode_button) {}
  FalconMode update(std::uint8_t buttons);

 private:
  int bit_;
  bool was_down_ = false;
  FalconMode mode_ = FalconMode::kPull;
};

// The tools at time t from time-ordered samples (a log's, or a live session's latest): positions
// interpolate linearly between samples; buttons and mode are those of the last sample at or before
// t. Before the first sample the first holds, after the last the last. `s` must not be empty.
template <typename Samples>
ToolCommands commands_between(const SceneMapping& mapping, const Samples& s, double t) {
  const auto after = std::upper_bound(s.begin(), s.end(), t,
                                      [](double v, const FalconSample& x) { return v < x.time; });
  if (after == s.begin())
    return commands_for(mapping, s.front().position, s.front().buttons, s.front().mode);
  const FalconSample& a = *(after - 1);
  if (after == s.end()) return commands_for(mapping, a.position, a.buttons, a.mode);
  const FalconSample& b = *after;
  const double w = (t - a.time) / (b.time - a.time);
  return commands_for(mapping, a.position + (b.position - a.position) * w, a.buttons, a.mode);
}

class FalconDriver {
 public:
  FalconDriver(FalconLog log, const FalconSpec& spec);

  // commands_between the log's samples.
  ToolCommands at(double t) const { return commands_between(mapping_, log_.samples, t); }
  double duration() const { return log_.samples.back().time; }
  const FalconLog& log() const { return log_; }

 private:
  FalconLog log_;
  SceneMapping mapping_;
};

}  // namespace gs::falcon
