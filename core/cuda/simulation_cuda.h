// The CUDA backend's Simulation: the step recipe of core/step.h on a CudaExecutor, the state in
// device memory. Nothing is allocated and nothing waits for the GPU inside step(); only outputs
// (snapshot, stats, pass_times) and the periodic finiteness check copy back.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/cuda/cell_sort.h"
#include "core/cuda/persistent_executor.h"
#include "core/cuda/cuda_backend.h"
#include "core/cuda/cuda_executor.h"
#include "core/cuda/cuda_graph.h"
#include "core/cuda/cuda_handles.h"
#include "core/cuda/device.h"
#include "core/cuda/device_buffer.h"
#include "core/cuda/device_particles.h"
#include "core/cuda/pair_sort.h"
#include "core/cuda/pass_timer.h"
#include "core/particle_state.h"
#include "core/simulation.h"
#include "core/step.h"
#include "core/step_params.h"

namespace gs::cuda {

// Neighbour list entries per particle: room for the 27 lattice neighbours within h = 2 spacings
// and compression; past it a particle falls back to the grid scan (same neighbours, same order).
inline constexpr int kNeighborCapacity = 64;

template <typename Real>
class CudaSimulation final : public Simulation {
 public:
  // Throws InputError for an invalid setup, RunError when it does not fit the device.
  CudaSimulation(const SimulationSetup& setup, const Options& options, const DeviceInfo& device);

  void step(const ToolCommands& tools) override;
  Snapshot snapshot() const override;
  void restore(const Snapshot& snapshot) override;
  void mark_restart_point() override { coarse_.rebuild = true; }
  StepStats stats() const override;
  std::vector<Vec3d> grip_reactions() const override;
  std::vector<std::pair<std::string, double>> pass_times() const override;
  std::string backend_name() const override;
  DeviceState device_state() const override;

  // Device memory the setup needs, state, grid and sort scratch together.
  static std::size_t device_bytes(const SimulationSetup& setup);
  // Kernels in one captured step (0 before the first step or without graphs).

 private:
  // The state, in id order, into host_ (waits for the GPU); throws RunError on NaN/Inf.
  void download() const;
  // Starts a device-side NaN/Inf check and reads the previous one's answer.
  void check_finite_on_device();
  void read_finite_check();
  void allocate_viscosity_solver();

  SimulationSetup setup_;
  Options options_;
  std::string device_name_;
  double rho0_;
  int n_;                // [-] particles; checked against setup and device memory first
  GridView<Real> grid_;  // geometry (cell_start unset)
  Stream stream_;
  DeviceParticles<Real> state_[2];    // the buffer sets StepBuffers::particles / spare point into
  DeviceBuffer<int> cell_;            // [-] (n) cell of each particle
  DeviceBuffer<int> order_;           // [-] (n) sorted slot -> current slot
  DeviceBuffer<int> cell_start_;      // [-] (cells + 1)
  DeviceBuffer<int> neighbor_list_;   // [-] (kNeighborCapacity * n) column k of slot i at k n + i
  DeviceBuffer<int> neighbor_count_;  // [-] (n)
  DeviceBuffer<int> first_bad_;       // [-] (1) smallest slot holding a non-finite value, or n
  DeviceBuffer<int> rigid_scratch_;   // [-] (rigid_scratch_size(n)) RigidBuffers
  DeviceBuffer<int> rigid_sort_;      // [-] (3 n) RigidBuffers key, key_sorted, slot
  PinnedValue<int> first_bad_host_;   // its copy, valid once check_done_ has passed
  Event check_done_;
  bool check_pending_ = false;
  CellSort sort_;
  PairSort rigid_pair_sort_;  // the rigid pieces' grouping (RigidPiecesCarlson2004::label)
  mutable PassTimer timer_;
  mutable CudaExecutor exec_;  // const outputs run reductions too
  GraphStep graph_;
  StepBuffers<Real> buffers_;
  StepParams<Real> params_;
  ToolState tools_;
  mutable HostParticles<Real> host_;  // download target of outputs
  // The implicit viscosity (setup_.physics.viscosity_solver): CG vectors (18 n), inverse diagonal
  // blocks (n), prescribed marks (n), warm start by id (3 n, x y z blocks), the run's solve record.
  // Its steps launch directly: the solve's dot products hand values to the host, which a graph
  // cannot.
  DeviceBuffer<double> solver_vectors_;
  DeviceBuffer<Sym3> solver_blocks_;
  DeviceBuffer<WeilerScalars> solver_scalars_;
  DeviceBuffer<std::uint8_t> solver_fixed_;
  DeviceBuffer<double> solver_pairs_;  // s_ij per neighbour list entry, the list's layout
  DeviceBuffer<Real> warm_start_;
  // The two-level preconditioner's coarse level; restore() and mark_restart_point() ask for its
  // rebuild at the next solve (a resumed run repeats the run's preconditioners).
  DeviceBuffer<int> coarse_ints_;
  DeviceBuffer<double> coarse_doubles_;
  RigidAggregates coarse_;
  ViscositySolveStats solve_stats_;
};

}  // namespace gs::cuda
