// The simulation as the app sees it: built from a spec, stepped with tool commands, copied out as
// snapshots. Backends (cpu/, cuda/) implement it; the physics they run is the same GS_HD code.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/sim_spec.h"
#include "core/snapshot.h"
#include "core/tool_command.h"
#include "core/viscosity_solve_stats.h"

namespace gs {

struct SimulationSetup {
  BodySpec body;
  MaterialSpec material;
  PhysicsSpec physics;
  SolverSpec solver;
};

// Whole-body figures for progress lines and the run report.
struct StepStats {
  double min_temperature = 0, max_temperature = 0;        // [degC]
  double min_viscosity = 0, max_viscosity = 0;            // [Pa s] after clamping
  double max_speed = 0;                                   // [m/s]
  double kinetic_energy = 0;                              // [J]
  long long neighbor_pairs = 0;                           // pairs within h, each counted once
  int gripped = 0, frozen = 0, surface = 0, clamped = 0;  // particle counts
  ViscositySolveStats viscosity_solve;  // implicit viscosity solves so far (backend's record)
  Vec3d grip_reaction = {
      0, 0,
      0};  // [N] minus the sum of tool + attraction forces on gripped particles (force feedback)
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
  virtual StepStats stats() const = 0;
  // Accumulated wall seconds per named pass since construction, in step order.
  virtual std::vector<std::pair<std::string, double>> pass_times() const = 0;
  virtual std::string backend_name() const = 0;  // "cpu (2 threads)", "cuda (NVIDIA H100 ...)"
  // The state in device memory, for rendering without a copy to the host; empty on the CPU.
  virtual DeviceState device_state() const { return {}; }

  long long step_index() const { return step_index_; }
  double time() const { return time_; }
  int count() const { return count_; }

 protected:
  long long step_index_ = 0;
  double time_ = 0;
  int count_ = 0;
};

// Builds the backend the setup asks for. kAuto picks CUDA when a device is usable, else the CPU.
// Throws RunError when the chosen backend cannot run here (no GPU, out of device memory).
std::unique_ptr<Simulation> make_simulation(const SimulationSetup& setup);

// Whether the CUDA backend was built in, and the name of the usable device ("" when none).
bool cuda_built();
std::string cuda_device_name();

}  // namespace gs
