// Scripted tool paths: keyframes time -> position with switches held from one keyframe to the next.
// Positions interpolate linearly; grip/heat take the value of the last keyframe at or before t.
#pragma once

#include <string>
#include <vector>

#include "core/tool_command.h"

namespace gs {

struct ToolKeyframe {
  double time = 0;        // [s]
  Vec3d position;         // [m]
  bool active = false;    // grip (tweezers) or heat (burner) on from this keyframe on
};

enum class ToolKind { kTweezers, kBurner };

struct ToolTrack {
  ToolKind kind = ToolKind::kTweezers;
  std::string name;
  double radius = 1.5e-3;      // [m] grip radius M_r or heating radius r_e
  double temperature = 1500;   // [degC] flame temperature (burner only)
  std::vector<ToolKeyframe> keyframes;  // sorted by strictly increasing time, at least one
};

// A burner pass: the flame moves in a straight line from `from` to `to` between start and
// start + duration, heating all the while.
struct HeatPass {
  Vec3d from, to;              // [m]
  double start = 0;            // [s]
  double duration = 1;         // [s]
  double radius = 5.0e-3;      // [m]
  double temperature = 1500;   // [degC]
};

// The fastest straight segment of the tweezers' paths: gripped glass moves at the tool's speed, so
// the sound (CFL) limit must hold at it (validate for a fixed dt, the adaptive dt from the start).
struct ToolMotion {
  double speed = 0;         // [m/s] 0: no tweezers move
  std::string name;         // the track's name
  double from = 0, to = 0;  // [s] the segment's keyframe times
};
ToolMotion fastest_tweezers_motion(const std::vector<ToolTrack>& tracks);

// The commands of every track and pass at time t.
ToolCommands evaluate_tool_paths(const std::vector<ToolTrack>& tracks,
                                 const std::vector<HeatPass>& passes, double t);

}  // namespace gs
