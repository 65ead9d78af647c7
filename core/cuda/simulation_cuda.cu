#include "core/cuda/simulation_cuda.h"

#include <string>
#include <type_traits>

#include "core/cuda/compiled_once.h"
#include "core/derived_fields.h"
#include "core/error.h"
#include "core/grip_reaction.h"
#include "core/initial_state.h"
#include "core/stability_limits.h"
#include "core/state_io.h"
#include "core/time_step_motion.h"

namespace gs::cuda {

namespace {

template <typename Real>
GridView<Real> grid_geometry(const SimulationSetup& setup) {
  const double h = support_radius(setup);
  return make_grid<Real>(setup.physics.domain_min, setup.physics.domain_max, h);
}

// The setup's particle count, after the checks that must pass before anything is allocated.
template <typename Real>
int checked_particle_count(const SimulationSetup& setup, double rho0) {
  check_setup(setup, rho0);
  const int n = static_cast<int>(particle_count(setup));
  require_device_memory(n, CudaSimulation<Real>::device_bytes(setup));
  return n;
}

// Smallest slot whose position, velocity or temperature is not finite (or n), into *first_bad.
template <typename Real>
void find_first_non_finite(CudaExecutor& exec, const ParticleView<Real>& p, int* first_bad) {
  const int n = p.n;
  exec.launch(1, [=] __device__(int) { *first_bad = n; });
  exec.launch(p.n, [=] __device__(int i) {
    const Real s = p.x[i] + p.y[i] + p.z[i] + p.vx[i] + p.vy[i] + p.vz[i] +
                   (p.temperature ? p.temperature[i] : Real(0));
    if (!isfinite(s)) atomicMin(first_bad, i);
  });
}

// slot[i] = i: the rigid pieces' sort values (RigidBuffers::slot), set once.
void set_slots(CudaExecutor& exec, int* slot, int n) {
  exec.launch(n, [=] __device__(int i) { slot[i] = i; });
}

int checked_lanes(int lanes) {
  if (lanes != 0 && lanes != 1 && lanes != 4 && lanes != 8 && lanes != 16)
    throw InputError("CUDA lanes per particle must be 0 (automatic), 1, 4, 8 or 16, not " +
                     std::to_string(lanes));
  return lanes;
}

}  // namespace

template <typename Real>
std::size_t CudaSimulation<Real>::device_bytes(const SimulationSetup& setup) {
  const int n = static_cast<int>(particle_count(setup));
  const int cells = grid_geometry<Real>(setup).cells();
  const ParticleFields fields = particle_fields(setup.physics);
  const std::size_t state = 2 * DeviceParticles<Real>::bytes(n, fields, setup.physics.heat);
  const std::size_t grid =
      ((3 + kNeighborCapacity) * static_cast<std::size_t>(n) + cells + 2) * sizeof(int);
  const std::size_t rigid = (rigid_scratch_size(n) + 3 * static_cast<std::size_t>(n)) * sizeof(int);
  return state + grid + rigid + CellSort::device_bytes(n, cells) +
         PairSort::device_bytes(n, rigid_key_bits(n));
}

template <typename Real>
CudaSimulation<Real>::CudaSimulation(const SimulationSetup& setup, const Options& options,
                                     const DeviceInfo& device)
    : setup_(setup),
      options_(options),
      device_name_(device.name),
      rho0_(rest_density(setup)),
      n_(checked_particle_count<Real>(setup, rho0_)),
      grid_(grid_geometry<Real>(setup)),
      state_{DeviceParticles<Real>(n_, particle_fields(setup.physics), setup.physics.heat),
             DeviceParticles<Real>(n_, particle_fields(setup.physics), setup.physics.heat)},
      cell_(static_cast<std::size_t>(n_)),
      order_(static_cast<std::size_t>(n_)),
      cell_start_(static_cast<std::size_t>(grid_.cells()) + 1),
      neighbor_list_(static_cast<std::size_t>(kNeighborCapacity) * static_cast<std::size_t>(n_)),
      neighbor_count_(static_cast<std::size_t>(n_)),
      first_bad_(1),
      rigid_scratch_(rigid_scratch_size(n_)),
      rigid_sort_(3 * static_cast<std::size_t>(n_)),
      sort_(n_, grid_.cells()),
      rigid_pair_sort_(n_, rigid_key_bits(n_)),
      exec_(stream_.get(), device.multiprocessors, checked_lanes(options.lanes_per_particle)),
      params_(make_step_params<Real>(setup, rho0_)),
      host_(n_, particle_fields(setup.physics), setup.physics.heat) {
  count_ = n_;
  buffers_.particles = state_[0].view();
  buffers_.spare = state_[1].view();
  NeighborView<Real>& nb = buffers_.neighbors;
  nb.grid = grid_;
  nb.list = neighbor_list_.data();
  nb.count = neighbor_count_.data();
  nb.capacity = kNeighborCapacity;
  // Column-major: a warp's threads read entry k of consecutive slots from consecutive addresses.
  nb.row_stride = 1;
  nb.col_stride = n_;
  buffers_.cell = cell_.data();
  buffers_.order = order_.data();
  buffers_.cell_start = cell_start_.data();
  buffers_.rigid = rigid_buffers(rigid_scratch_.data(), n_);
  // The counts start at 0 (the rigid particle-steps add up from there).
  GS_CUDA_CHECK(cudaMemsetAsync(rigid_scratch_.data(), 0, rigid_scratch_.bytes(), stream_.get()));
  RigidBuffers& rigid = buffers_.rigid;
  rigid.key = rigid_sort_.data();
  rigid.key_sorted = rigid.key + n_;
  rigid.slot = rigid.key_sorted + n_;
  set_slots(exec_, rigid.slot, n_);
  exec_.set_cell_sort(&sort_);
  exec_.set_pair_sort(&rigid_pair_sort_);
  exec_.set_fused_up_to(options_.fused_loops_up_to);
  if (options_.time_passes) exec_.set_timer(&timer_);
  fill_initial_state(setup, host_.view());
  copy_fields(buffers_.particles, host_.view(), cudaMemcpyHostToDevice, stream_.get());
  stepper_ = TimeStepper(setup_, rho0_);
  if (params_.viscosity_implicit) allocate_viscosity_solver();
  derive_fields(exec_, buffers_, params_);
  GS_CUDA_CHECK(cudaStreamSynchronize(stream_.get()));
}

template <typename Real>
void CudaSimulation<Real>::allocate_viscosity_solver() {
  const std::size_t n = static_cast<std::size_t>(n_);
  solver_vectors_ = DeviceBuffer<double>(18 * n);
  solver_blocks_ = DeviceBuffer<Sym3>(n);
  solver_scalars_ = DeviceBuffer<WeilerScalars>(1);
  WeilerBuffers& w = buffers_.viscosity_solver;
  double* next = solver_vectors_.data();
  for (Vec3Field<double>* f : {&w.cg.x, &w.cg.b, &w.cg.r, &w.cg.z, &w.cg.d, &w.cg.q}) {
    *f = {next, next + n, next + 2 * n};
    next += 3 * n;
  }
  w.block = solver_blocks_.data();
  w.scalars = solver_scalars_.data();
  solver_fixed_ = DeviceBuffer<std::uint8_t>(n);
  w.fixed = solver_fixed_.data();
  const NeighborView<Real>& nb = buffers_.neighbors;
  solver_pairs_ = DeviceBuffer<double>(n * nb.capacity);
  w.pairs = {solver_pairs_.data(), nb.capacity, nb.row_stride, nb.col_stride};
  const PhysicsSpec& ph = setup_.physics;
  buffers_.viscosity_settings = {ph.viscosity_tolerance, ph.viscosity_max_iterations};
  if (ph.viscosity_preconditioner == ViscosityPreconditioner::kTwoLevel) {
    coarse_.fine = fine_grid(nb.grid);
    const std::size_t cells = static_cast<std::size_t>(coarse_.fine.cells());
    coarse_ints_ = DeviceBuffer<int>(rigid_aggregates_ints(cells, n));
    coarse_doubles_ = DeviceBuffer<double>(kRigidAggregatesDoubles);
    coarse_.buf = rigid_aggregates_buffers(coarse_ints_.data(), cells, n, coarse_doubles_.data());
    coarse_.on = true;
    w.coarse = &coarse_;
  }
  if (ph.viscosity_warm_start) {
    warm_start_ = DeviceBuffer<Real>(3 * n);
    GS_CUDA_CHECK(cudaMemsetAsync(warm_start_.data(), 0, warm_start_.bytes(), stream_.get()));
    buffers_.viscosity_warm_start = {warm_start_.data(), warm_start_.data() + n,
                                     warm_start_.data() + 2 * n};
  }
}

template <typename Real>
void CudaSimulation<Real>::step(const ToolCommands& tools) {
  const TimeStepper::Choice dt = stepper_.take(step_index_ + 1, time_);
  if (stepper_.adaptive()) set_step_dt(params_, setup_, rho0_, dt.dt);
  set_tool_params(params_, tools_, tools);
  if (options_.time_passes || params_.viscosity_implicit) {
    gs::step(exec_, buffers_, params_);
    if (params_.viscosity_implicit)
      record_viscosity_solve(solve_stats_, buffers_.viscosity_result, step_index_ + 1,
                             setup_.physics);
  } else {
    timer_.begin("step", stream_.get());
    if (options_.graphs) {
      // The recipe swaps buffer views on the host; a capture after a failed update starts over.
      const StepBuffers<Real> before = buffers_;
      graph_.run(exec_, [&] {
        buffers_ = before;
        gs::step(exec_, buffers_, params_);
      });
    } else {
      gs::step(exec_, buffers_, params_);
    }
    timer_.end(stream_.get());
  }
  ++step_index_;
  time_ = dt.lands ? stepper_.landing() : time_ + dt.dt;
  // The next dt is needed on the host (the tools are placed at t + dt): one reduction and its
  // copy to the host per step, only with solver.dt: auto.
  if (stepper_.adaptive()) stepper_.set_motion(measure_motion(exec_, buffers_.particles, params_));
  if (options_.finite_check_every > 0 && step_index_ % options_.finite_check_every == 0)
    check_finite_on_device();
}

template <typename Real>
void CudaSimulation<Real>::check_finite_on_device() {
  if (check_pending_) read_finite_check();
  find_first_non_finite(exec_, buffers_.particles, first_bad_.data());
  GS_CUDA_CHECK(cudaMemcpyAsync(first_bad_host_.get(), first_bad_.data(), sizeof(int),
                                cudaMemcpyDeviceToHost, stream_.get()));
  GS_CUDA_CHECK(cudaEventRecord(check_done_.get(), stream_.get()));
  check_pending_ = true;
}

template <typename Real>
void CudaSimulation<Real>::read_finite_check() {
  // Issued finite_check_every steps ago: this waits only when the GPU is that far behind.
  GS_CUDA_CHECK(cudaEventSynchronize(check_done_.get()));
  check_pending_ = false;
  if (*first_bad_host_.get() < n_) download();
}

template <typename Real>
void CudaSimulation<Real>::download() const {
  copy_fields(host_.view(), buffers_.particles, cudaMemcpyDeviceToHost, stream_.get());
  GS_CUDA_CHECK(cudaStreamSynchronize(stream_.get()));
  check_finite(host_.view(), step_index_, stepper_.record().last_dt, setup_, rho0_);
}

template <typename Real>
Snapshot CudaSimulation<Real>::snapshot() const {
  download();
  Snapshot s = make_snapshot(host_.view(), step_index_, time_, tools_);
  s.max_acceleration = stepper_.motion().max_acceleration;
  if (warm_start_.size() > 0) {
    std::vector<Real> warm(warm_start_.size());
    warm_start_.download(warm.data(), warm.size(), stream_.get());
    GS_CUDA_CHECK(cudaStreamSynchronize(stream_.get()));
    s.fields.push_back(warm_start_field(warm));
  }
  return s;
}

template <typename Real>
void CudaSimulation<Real>::restore(const Snapshot& snapshot) {
  ToolState tools;
  load_snapshot(snapshot, host_.view(), tools);
  copy_fields(buffers_.particles, host_.view(), cudaMemcpyHostToDevice, stream_.get());
  std::vector<Real> warm(warm_start_.size());
  if (!warm.empty()) {
    load_warm_start(snapshot, warm);
    warm_start_.upload(warm.data(), warm.size(), stream_.get());
  }
  GS_CUDA_CHECK(cudaStreamSynchronize(stream_.get()));
  coarse_.rebuild = true;
  tools_ = tools;
  params_.tweezers_count = 0;  // no tool acts before the next step (its lists are stale too)
  step_index_ = snapshot.step;
  time_ = snapshot.time;
  if (stepper_.adaptive()) {
    Motion m = measure_motion(exec_, buffers_.particles, params_);
    m.max_acceleration = snapshot.max_acceleration;  // the restored velocities give the speed
    m.most_accelerated = -1;  // the snapshot keeps the value, not whose it was
    stepper_.set_motion(m);
  }
}

template <typename Real>
StepStats CudaSimulation<Real>::stats() const {
  download();
  StepStats st = compute_stats(host_.view(), grid_, params_, setup_.body.temperature);
  int counts[5] = {};
  GS_CUDA_CHECK(cudaMemcpyAsync(counts, buffers_.rigid.count, sizeof counts, cudaMemcpyDeviceToHost,
                                stream_.get()));
  GS_CUDA_CHECK(cudaStreamSynchronize(stream_.get()));
  st.rigid_pieces = counts[1];
  RigidBuffers host_counts;
  host_counts.count = counts;
  st.rigid_particle_steps = host_counts.particle_steps();
  st.grip_reaction = grip_reactions();
  st.viscosity_solve = solve_stats_;
  return st;
}

template <typename Real>
std::vector<Vec3d> CudaSimulation<Real>::grip_reactions() const {
  return gs::grip_reactions(exec_, buffers_.particles, buffers_.neighbors, params_);
}

template <typename Real>
std::vector<std::pair<std::string, double>> CudaSimulation<Real>::pass_times() const {
  std::vector<std::pair<std::string, double>> times = timer_.totals();
  for (auto& part : exec_.fused_pass_times()) times.push_back(std::move(part));
  return times;
}

template <typename Real>
std::string CudaSimulation<Real>::backend_name() const {
  const char* mode = options_.time_passes
                         ? "timed passes"
                         : (options_.graphs && !params_.viscosity_implicit ? "graphs" : "direct");
  return "cuda (" + device_name_ + ", " + (std::is_same_v<Real, float> ? "float" : "double") +
         ", " + mode + ")";
}

template <typename Real>
DeviceState CudaSimulation<Real>::device_state() const {
  const ParticleView<Real>& p = buffers_.particles;
  DeviceState d;
  d.count = n_;
  d.double_precision = std::is_same_v<Real, double>;
  d.x = p.x;
  d.y = p.y;
  d.z = p.z;
  d.temperature = p.temperature;
  d.id = p.id;
  d.stream = stream_.get();
  return d;
}

template class CudaSimulation<float>;
template class CudaSimulation<double>;

std::unique_ptr<Simulation> make_simulation(const SimulationSetup& setup, const Options& options) {
  const DeviceInfo device = require_device();
  if (setup.solver.precision == Precision::kDouble)
    return std::make_unique<CudaSimulation<double>>(setup, options, device);
  return std::make_unique<CudaSimulation<float>>(setup, options, device);
}

std::unique_ptr<Simulation> make_simulation(const SimulationSetup& setup) {
  return make_simulation(setup, Options{});
}

// The compiled_once.h functions: the simulation's own instantiations.
void sort_into_cells_compiled(CudaExecutor& exec, StepBuffers<float>& b) {
  sort_into_cells(exec, b);
}
void label_rigid_pieces_compiled(CudaExecutor& exec, const RigidBuffers& r,
                                 const ParticleView<float>& p, const NeighborView<float>& nb) {
  RigidPiecesCarlson2004::label(exec, r, p, nb);
}
void move_rigid_pieces_compiled(CudaExecutor& exec, const RigidBuffers& r,
                                const ParticleView<float>& p, const StepParams<float>& sp) {
  RigidPiecesCarlson2004::move(exec, r, p, sp);
}

}  // namespace gs::cuda
