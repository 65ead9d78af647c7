// The simulation as the app sees it: built from a spec, stepped with tool commands, copied out as
// snapshots. Backends (cpu/, cuda/) implement it; the physics they run is the same GS_HD code.
// backends/backends.h builds the one a setup asks for.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/sim_spec.h"
#include "core/snapshot.h"
#include "core/time_step.h"
#include "core/tool_command.h"
#include "core/viscosity_solve_stats.h"

namespace gs {

// A body after the first, with its own material (scenario `bodies:`).
struct MoreBody {
  BodySpec body;
  MaterialSpec material;
};

struct SimulationSetup {
  BodySpec body;          // the body, or the first of several: its spacing is the lattice's
  MaterialSpec material;  // its material
  std::vector<MoreBody> more_bodies;  // the other bodies, in particle id order after the first
  PhysicsSpec physics;
  SolverSpec solver;
};

// [m] The kernel's support radius h: physics.kernel.support_ratio lattice spacings. Everything that
// needs h (the step, the stability limits, the splat) takes it from here.
inline double support_radius(const SimulationSetup& setup) {
  return setup.physics.smoothing_length_ratio * setup.body.spacing;
}

// Whole-body figures for progress lines and the run report.
struct StepStats {
  double min_temperature = 0, max_temperature = 0;        // [degC]
  double min_viscosity = 0, max_viscosity = 0;            // [Pa s] after clamping
  double max_speed = 0;                                   // [m/s]
  double kinetic_energy = 0;                              // [J]
  long long neighbor_pairs = 0;                           // pairs within h, each counted once
  int gripped = 0, frozen = 0, surface = 0, clamped = 0;  // particle counts
  int rigid_pieces = 0;                 // connected pieces of frozen glass in the last step
  long long rigid_particle_steps = 0;   // [-] rigid particles summed over the steps since built
  ViscositySolveStats viscosity_solve;  // implicit viscosity solves so far (backend's record)
  // [N] per tweezers of the last step's commands: the force of its gripped glass on it (zero
  // while open; core/grip_reaction.h), as Simulation::grip_reactions()
  std::vector<Vec3d> grip_reaction;
};

// Rejects a setup whose dt exceeds a stability limit (CFL, viscous, force) or whose body does not
// fit the domain, without allocating the state: InputError naming the limit, the value and the
// largest stable dt. make_simulation() runs it too; `glasssim validate` runs only this.
void check_setup(const SimulationSetup& setup);

// The fields a GPU renderer reads, where a backend keeps its state in device memory (all null on
// the CPU). Valid until the next step() or restore(); written in the order of `stream`.
struct DeviceState {
  int count = 0;
  bool double_precision = false;      // the arrays hold double, else float
  const void* x = nullptr;            // [m] (count) device array, in the backend's slot order
  const void* y = nullptr;            // [m] (count)
  const void* z = nullptr;            // [m] (count)
  const void* temperature = nullptr;  // [degC] (count), or null: heat off
  const std::int32_t* id = nullptr;   // [-] (count) particle id of each slot
  void* stream = nullptr;             // cudaStream_t the backend works on
  bool on_device() const { return x != nullptr; }
};

class Simulation {
 public:
  virtual ~Simulation() = default;

  virtual void step(const ToolCommands& tools) = 0;
  virtual Snapshot snapshot() const = 0;
  // Replaces the state with a snapshot of the same setup (throws InputError when it does not fit).
  virtual void restore(const Snapshot& snapshot) = 0;
  // Says that the state now is a restart point (a dump frame a run may resume from): state the
  // solver keeps across steps and a snapshot does not hold (the implicit solve's coarse level,
  // core/rigid_aggregates_vanek1996.h) is rebuilt at the next step, as after restore(), so that a
  // resumed run repeats this run bit for bit.
  virtual void mark_restart_point() = 0;
  virtual StepStats stats() const = 0;
  // The force [N] of the gripped glass on each tweezers of the last step's commands, without the
  // rest of stats() (for force feedback every step; empty before the first step).
  virtual std::vector<Vec3d> grip_reactions() const = 0;
  // Accumulated wall seconds per named pass since construction, in step order. A backend may add
  // the parts of a pass after them as "PASS > PART" (counted in PASS too).
  virtual std::vector<std::pair<std::string, double>> pass_times() const = 0;
  virtual std::string backend_name() const = 0;  // "cpu (2 threads)", "cuda (NVIDIA H100 ...)"
  // The state in device memory, for rendering without a copy to the host; empty on the CPU.
  virtual DeviceState device_state() const { return {}; }

  long long step_index() const { return step_index_; }
  double time() const { return time_; }
  int count() const { return count_; }

  // The dt the next step() takes: solver.dt, or with solver.dt: auto from the stability limits at
  // the motion the last step left (core/time_step.h). Throws RunError when a limit needs less than
  // solver.dt_min.
  double next_dt() const { return stepper_.next(step_index_ + 1, time_).dt; }
  bool dt_auto() const { return stepper_.adaptive(); }
  // With solver.dt: auto, the next step ends no later than simulated time t, exactly on it if it
  // would pass it (output times, solver.end_time); infinity: no bound.
  void set_landing(double t) { stepper_.set_landing(t); }
  // With solver.dt: auto, the sound limit holds at least at this speed [m/s] (the fastest
  // scripted tweezers, which drag their gripped glass at their own speed).
  void set_tool_speed(double v) { stepper_.set_tool_speed(v); }
  // The dts of this object's steps and what set each.
  const TimeStepRecord& time_steps() const { return stepper_.record(); }

 protected:
  long long step_index_ = 0;
  double time_ = 0;
  int count_ = 0;
  TimeStepper stepper_;
};

}  // namespace gs
