// The scenario -> simulation -> outputs loop shared by `run`, `replay` and `live`: steps the
// simulation with commands from a driver, writes dumps, frames and the run report on their cadence.
#pragma once

#include <functional>
#include <string>

#include "core/simulation.h"
#include "io/scenario.h"

namespace gs::app {

struct RunOptions {
  std::string out_dir;       // overrides outputs.directory when not empty
  std::string resume_dump;   // continue from the last frame of this dump
  bool quiet = false;        // no progress lines
  std::string command_line;  // recorded in the report
};

// Where a step's tool commands come from: scripted keyframes, a Falcon log, the live device.
struct ToolDriver {
  std::function<ToolCommands(double t)> commands;
  // Called once, just before the first step, with its start time (the pace's origin); may be
  // empty.
  std::function<void(double t)> start;
  // Called after each step with the simulation (force feedback reads grip_reactions()); may be
  // empty.
  std::function<void(const Simulation&)> after_step;
  // Asked before each step; returning false ends the run early (live: device unplugged, Ctrl-C).
  std::function<bool()> keep_going;
  // Simulated seconds per wall second the commands pace the run to (falcon::GlassClock); 0: as fast
  // as it goes (run).
  double time_scale = 0;
  bool scripted = false;  // the tools follow the scenario's keyframes
};

ToolDriver scripted_driver(const Scenario& scenario);

// Returns the process exit code (0, or 1 on a run-time failure after outputs were finalised).
// Throws InputError / RunError for problems found before the first step.
int run_scenario(const Scenario& scenario, const ToolDriver& driver, const RunOptions& options);

}  // namespace gs::app
