// One step's command for the tools, from whichever driver: scripted keyframes, a recorded Falcon
// log, or the live device. The simulation does not know which.
#pragma once

#include <vector>

#include "core/vec3.h"

namespace gs {

struct TweezersCommand {
  Vec3d position;        // [m] operating point M
  double radius = 0;     // [m] grip radius M_r
  bool grip = false;     // closed this step
};

struct BurnerCommand {
  Vec3d position;        // [m] flame centre
  double radius = 0;     // [m] heating radius r_e
  double temperature = 1500;  // [degC] flame temperature T_b
  bool heat = false;     // on this step
};

struct ToolCommands {
  std::vector<TweezersCommand> tweezers;
  std::vector<BurnerCommand> burners;
};

}  // namespace gs
