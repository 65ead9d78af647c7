// The CPU backend: the step recipe of core/step.h on an OpenMP executor. It is the reference the
// CUDA backend is compared against; the same input gives bit-identical state for any thread count.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/cpu/openmp_executor.h"
#include "core/particle_state.h"
#include "core/simulation.h"
#include "core/step.h"
#include "core/step_params.h"

namespace gs::cpu {

template <typename Real>
class CpuSimulation final : public Simulation {
 public:
  // Throws InputError when the setup is invalid or exceeds a stability limit.
  explicit CpuSimulation(const SimulationSetup& setup);

  void step(const ToolCommands& tools) override;
  Snapshot snapshot() const override;
  void restore(const Snapshot& snapshot) override;
  void mark_restart_point() override { coarse_.rebuild = true; }
  StepStats stats() const override;
  std::vector<Vec3d> grip_reactions() const override;
  std::vector<std::pair<std::string, double>> pass_times() const override;
  std::string backend_name() const override;

  // Names of the per-particle arrays this setup allocated (one buffer set of two).
  std::vector<std::string> allocated_fields() const { return state_[0].allocated(); }

 private:
  void check_finite() const;
  void allocate_viscosity_solver();

  SimulationSetup setup_;
  double rho0_;
  HostParticles<Real> state_[2];  // the two buffer sets StepBuffers::particles / spare point into
  std::vector<int> cell_, order_, cell_start_, neighbor_list_, neighbor_count_;
  std::vector<int> rigid_scratch_;  // RigidBuffers: 5 n + 2
  StepBuffers<Real> buffers_;
  StepParams<Real> params_;
  ToolState tools_;
  mutable OpenMpExecutor exec_;  // const outputs run reductions (and time them) too
  // The implicit viscosity (setup_.physics.viscosity_solver): CG vectors (18 n), inverse diagonal
  // blocks (n), prescribed marks (n), warm start by id (3 n, x y z blocks) and the run's solve
  // record.
  std::vector<double> solver_vectors_;
  std::vector<Sym3> solver_blocks_;
  std::vector<std::uint8_t> solver_fixed_;
  std::vector<double> solver_pairs_;  // s_ij per neighbour list entry, the list's layout
  WeilerRowsStorage solver_rows_;     // the product's records, capacity per particle
  WeilerScalars solver_scalars_;
  std::vector<Real> warm_start_;
  // The two-level preconditioner's coarse level; restore() and mark_restart_point() ask for its
  // rebuild at the next solve, so that a resumed run repeats the run's preconditioners bit for bit.
  std::vector<int> coarse_ints_;
  std::vector<double> coarse_doubles_;
  RigidAggregates coarse_;
  ViscositySolveStats solve_stats_;
};

std::unique_ptr<Simulation> make_simulation(const SimulationSetup& setup);

}  // namespace gs::cpu
