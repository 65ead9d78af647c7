#include "core/cpu/simulation_cpu.h"

#include <omp.h>

#include <type_traits>

#include "core/derived_fields.h"
#include "core/grip_reaction.h"
#include "core/initial_state.h"
#include "core/stability_limits.h"
#include "core/state_io.h"
#include "core/time_step_motion.h"

namespace gs::cpu {
template <typename Real>
CpuSimulation<Real>::CpuSimulation(const SimulationSetup& setup)
    : setup_(setup),
      rho0_(gs::rest_density(setup)),
      exec_(setup.solver.threads > 0 ? setup.solver.threads : omp_get_max_threads()) {
  check_setup(setup, rho0_);
  count_ = static_cast<int>(particle_count(setup));
  const ParticleFields fields = particle_fields(setup.physics);
  for (HostParticles<Real>& s : state_) s = HostParticles<Real>(count_, fields, setup.physics.heat);
  buffers_.particles = state_[0].view();
  buffers_.spare = state_[1].view();
  fill_initial_state(setup, buffers_.particles);
  const double h = support_radius(setup);
  NeighborView<Real>& nb = buffers_.neighbors;
  nb.grid = make_grid<Real>(setup.physics.domain_min, setup.physics.domain_max, h);
  nb.capacity = kNeighborCapacity;
  nb.row_stride = kNeighborCapacity;
  nb.col_stride = 1;
  neighbor_list_.resize(static_cast<std::size_t>(count_) * kNeighborCapacity);
  neighbor_count_.resize(static_cast<std::size_t>(count_));
  nb.list = neighbor_list_.data();
  nb.count = neighbor_count_.data();
  cell_.resize(static_cast<std::size_t>(count_));
  order_.resize(static_cast<std::size_t>(count_));
  cell_start_.resize(static_cast<std::size_t>(nb.grid.cells()) + 1);
  buffers_.cell = cell_.data();
  buffers_.order = order_.data();
  buffers_.cell_start = cell_start_.data();
  rigid_scratch_.resize(rigid_scratch_size(count_));
  buffers_.rigid = rigid_buffers(rigid_scratch_.data(), count_);
  params_ = make_step_params<Real>(setup, rho0_);
  stepper_ = TimeStepper(setup_, rho0_);
  if (params_.viscosity_implicit) allocate_viscosity_solver();
  derive_fields(exec_, buffers_, params_);
}

template <typename Real>
void CpuSimulation<Real>::allocate_viscosity_solver() {
  const std::size_t n = static_cast<std::size_t>(count_);
  solver_vectors_.assign(18 * n, 0.0);
  solver_blocks_.assign(n, Sym3{});
  WeilerBuffers& w = buffers_.viscosity_solver;
  double* next = solver_vectors_.data();
  for (Vec3Field<double>* f : {&w.cg.x, &w.cg.b, &w.cg.r, &w.cg.z, &w.cg.d, &w.cg.q}) {
    *f = {next, next + n, next + 2 * n};
    next += 3 * n;
  }
  w.block = solver_blocks_.data();
  solver_fixed_.assign(n, 0);
  w.fixed = solver_fixed_.data();
  const NeighborView<Real>& nb = buffers_.neighbors;
  solver_pairs_.assign(n * nb.capacity, 0.0);
  w.pairs = {solver_pairs_.data(), nb.capacity, nb.row_stride, nb.col_stride};
  w.rows = solver_rows_.allocate(n, nb.capacity);
  w.scalars = &solver_scalars_;
  const PhysicsSpec& ph = setup_.physics;
  buffers_.viscosity_settings = {ph.viscosity_tolerance, ph.viscosity_max_iterations};
  if (ph.viscosity_preconditioner == ViscosityPreconditioner::kTwoLevel) {
    coarse_.fine = fine_grid(nb.grid);
    const std::size_t cells = static_cast<std::size_t>(coarse_.fine.cells());
    coarse_ints_.assign(rigid_aggregates_ints(cells, n), 0);
    coarse_doubles_.assign(kRigidAggregatesDoubles, 0.0);
    coarse_.buf = rigid_aggregates_buffers(coarse_ints_.data(), cells, n, coarse_doubles_.data());
    coarse_.on = true;
    w.coarse = &coarse_;
  }
  if (ph.viscosity_warm_start) {
    warm_start_.assign(3 * n, Real(0));
    buffers_.viscosity_warm_start = {warm_start_.data(), warm_start_.data() + n,
                                     warm_start_.data() + 2 * n};
  }
}

template <typename Real>
void CpuSimulation<Real>::step(const ToolCommands& tools) {
  const TimeStepper::Choice dt = stepper_.take(step_index_ + 1, time_);
  if (stepper_.adaptive()) set_step_dt(params_, setup_, rho0_, dt.dt);
  set_tool_params(params_, tools_, tools);
  gs::step(exec_, buffers_, params_);
  ++step_index_;
  time_ = dt.lands ? stepper_.landing() : time_ + dt.dt;
  check_finite();
  if (stepper_.adaptive()) stepper_.set_motion(measure_motion(exec_, buffers_.particles, params_));
  if (params_.viscosity_implicit)
    record_viscosity_solve(solve_stats_, buffers_.viscosity_result, step_index_, setup_.physics);
}

template <typename Real>
void CpuSimulation<Real>::check_finite() const {
  gs::check_finite(buffers_.particles, step_index_, stepper_.record().last_dt, setup_, rho0_);
}

template <typename Real>
Snapshot CpuSimulation<Real>::snapshot() const {
  Snapshot s = make_snapshot(buffers_.particles, step_index_, time_, tools_);
  s.max_acceleration = stepper_.motion().max_acceleration;
  if (!warm_start_.empty()) s.fields.push_back(warm_start_field(warm_start_));
  return s;
}

template <typename Real>
void CpuSimulation<Real>::restore(const Snapshot& s) {
  load_snapshot(s, buffers_.particles, tools_);
  params_.tweezers_count = 0;  // no tool acts before the next step (its lists are stale too)
  if (!warm_start_.empty()) load_warm_start(s, warm_start_);
  coarse_.rebuild = true;
  step_index_ = s.step;
  time_ = s.time;
  if (stepper_.adaptive()) {
    Motion m = measure_motion(exec_, buffers_.particles, params_);
    m.max_acceleration = s.max_acceleration;  // the restored velocities give the speed
    m.most_accelerated = -1;                  // the snapshot keeps the value, not whose it was
    stepper_.set_motion(m);
  }
}

template <typename Real>
StepStats CpuSimulation<Real>::stats() const {
  StepStats st =
      compute_stats(buffers_.particles, buffers_.neighbors.grid, params_, setup_.body.temperature);
  st.rigid_pieces = buffers_.rigid.count[1];
  st.rigid_particle_steps = buffers_.rigid.particle_steps();
  st.grip_reaction = grip_reactions();
  st.viscosity_solve = solve_stats_;
  return st;
}

template <typename Real>
std::vector<Vec3d> CpuSimulation<Real>::grip_reactions() const {
  return gs::grip_reactions(exec_, buffers_.particles, buffers_.neighbors, params_);
}

template <typename Real>
std::vector<std::pair<std::string, double>> CpuSimulation<Real>::pass_times() const {
  return exec_.times();
}

template <typename Real>
std::string CpuSimulation<Real>::backend_name() const {
  return "cpu (" + std::to_string(exec_.threads()) + " threads, " +
         (std::is_same_v<Real, float> ? "float" : "double") + ")";
}

template class CpuSimulation<float>;
template class CpuSimulation<double>;

std::unique_ptr<Simulation> make_simulation(const SimulationSetup& setup) {
  if (setup.solver.precision == Precision::kDouble)
    return std::make_unique<CpuSimulation<double>>(setup);
  return std::make_unique<CpuSimulation<float>>(setup);
}

}  // namespace gs::cpu
