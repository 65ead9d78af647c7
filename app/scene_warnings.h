// Warnings for scenes that will do nothing, said before the run rather than discovered in its
// frames: a body too cold to grip with nothing to heat it, a flame that never reaches the glass,
// tweezers closing where no glass is within reach.
#pragma once

#include <string>
#include <vector>

#include "core/simulation.h"
#include "core/tool_command.h"
#include "io/scenario.h"

namespace gs::app {

// What the scene cannot do, judged from the body as placed: heat passes, and with
// `scripted_tools` the scenario's burners, whose flame never comes within its radius of the body;
// scripted tweezers that close while the glass is no hotter than the grip temperature and nothing
// heats it. (A Falcon drives the tools of replay and live: their tracks are unused.)
std::vector<std::string> scene_warnings(const Scenario& scenario, bool scripted_tools);

// Watches each step's commands for a grip that closes; after that step, a warning when no
// particle is gripped (from any driver: keyframes, a Falcon log, the device). Once per run:
// a hand on the device may close on air many times. The count is over all tweezers, so a grip
// closing on air while another tweezers holds glass goes unseen.
class GripWatch {
 public:
  // Whether `commands` closes a grip that was open in the previous step's commands.
  bool closes(const ToolCommands& commands);
  // After a step that closed a grip: the warning when nothing is gripped, else "".
  std::string after_closing(const StepStats& stats, double time, double grip_temperature);

 private:
  std::vector<bool> closed_;
  bool warned_ = false;
};

}  // namespace gs::app
