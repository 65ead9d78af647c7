// The step recipe (SPEC.md "Per-step order" 2.8), written once for every backend. A backend
// supplies an executor `exec` satisfying Executor (core/executor.h: parallel_for, sort_by_cell,
// parallel_reduce). The neighbour passes (core/neighbor_passes.h, core/force_pass.h) are written
// once as the loop body of one particle; run_neighbor_pass below is the one hook where an
// executor's parallel forms come in: SIMD lanes (LaneExecutor, the CPU; core/cpu/lane_passes.h:
// one particle per lane, each lane summing its own neighbours in list order, the same results bit
// for bit) or lane groups (GroupExecutor, the GPU: each particle's neighbour loop split over the
// group's lanes, their sums added up); without either, a group of one lane (the scalar loops).
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <utility>

#include "core/cpu/lane_passes.h"
#include "core/density_sph.h"
#include "core/executor.h"
#include "core/force_pass.h"
#include "core/heat_conduction_oda.h"
#include "core/integrate_symplectic_euler.h"
#include "core/neighbor_grid.h"
#include "core/neighbor_groups.h"
#include "core/neighbor_passes.h"
#include "core/particle_state.h"
#include "core/particle_terms.h"
#include "core/pressure_wcsph.h"
#include "core/rigid_pieces_carlson2004.h"
#include "core/step_params.h"
#include "core/surface_heat_terms.h"
#include "core/surface_particles.h"
#include "core/surface_tension_morris2000.h"
#include "core/viscosity_weiler2018.h"
#include "core/wall_contact_coulomb.h"

namespace gs {

template <typename Real>
struct StepBuffers {
  ParticleView<Real> particles;  // the state; each step leaves it in cell order
  ParticleView<Real> spare;      // same fields; the reorder writes here, then the two swap
  // Grid geometry from make_grid in neighbors.grid (the step sets its cell_start), and neighbour
  // list storage: list (n * capacity), count (n), capacity, strides, set up by the backend.
  NeighborView<Real> neighbors;
  int* cell = nullptr;        // [-] (n) cell of each particle before the reorder
  int* order = nullptr;       // [-] (n) sorted slot -> current slot
  int* cell_start = nullptr;  // [-] (grid.cells() + 1)
  // The implicit viscosity solve (sp.viscosity_implicit): scratch, the warm start by particle id
  // (3 x n, null: off), the CG settings, and the outcome of this step's solve.
  WeilerBuffers viscosity_solver;
  Vec3Field<Real> viscosity_warm_start;
  CgSettings viscosity_settings;
  CgResult viscosity_result;
  RigidBuffers rigid;  // the pieces of frozen glass (core/rigid_pieces_carlson2004.h)
};

// Grid: cell of each particle, counting sort by (cell, id), reorder of the carried fields (the
// field table, core/particle_fields.h); sets the grid's cell_start.
template <typename Real, Executor Exec>
void sort_and_reorder(Exec& exec, StepBuffers<Real>& b) {
  const ParticleView<Real> src = b.particles, dst = b.spare;
  const GridView<Real> g = b.neighbors.grid;
  exec.sort_by_cell(
      "grid", src.n, g.cells(),
      [=] GS_HD(int i) { return cell_index(g, src.x[i], src.y[i], src.z[i]); }, src.id, b.cell,
      b.cell_start, b.order, [=] GS_HD(int k, int i) { move_carried_fields(dst, src, k, i); });
  std::swap(b.particles, b.spare);
  b.neighbors.grid.cell_start = b.cell_start;
}

// Grid and neighbour lists.
template <typename Real, Executor Exec>
void sort_into_cells(Exec& exec, StepBuffers<Real>& b) {
  sort_and_reorder(exec, b);
  const ParticleView<Real> p = b.particles;
  const NeighborView<Real> nb = b.neighbors;
  parallel_for_groups(exec, "neighbors", p.n, [=] GS_HD(int i, GroupOf<Exec> g) {
    build_neighbor_list_group(nb, p, i, g);
  });
}

// The loop body of `pass` for every particle over the executor's lane groups (a named function:
// nvcc wants the parent of a device lambda to have a stated return type).
template <Executor Exec, typename Pass>
void run_groups(Exec& exec, const char* label, const Pass& pass) {
  parallel_for_groups(exec, label, pass.p.n, [=] GS_HD(int i, GroupOf<Exec> g) { pass(i, g); });
}

// The one place a neighbour pass meets the executor: an executor with SIMD lanes (LaneExecutor,
// the CPU) runs the pass's lane form (core/cpu/lane_passes.h), any other runs its loop body for
// every particle over the executor's lane groups, or one lane per particle (GroupExecutor, the
// GPU; parallel_for_groups). `records` is what the passes before handed on (NoRecords, or the
// lanes' LaneRecords of this step's density pass); returns what this one hands on.
template <Executor Exec, typename Pass, typename Records>
auto run_neighbor_pass(Exec& exec, const char* label, const Pass& pass, Records records) {
  using Real = typename Pass::real;
  if constexpr (kHasLanes<Real, Exec>) {
    static_assert(LaneExecutor<Exec, Real>, "an executor with Lanes<Real> must offer all of them");
    return run_lanes(exec, label, pass, records);
  } else {
    run_groups(exec, label, pass);
    return records;
  }
}

// Neighbour lists, then density, pressure and the surface flag (DensityPass); returns the records
// for the passes after it.
template <typename Real, Executor Exec>
auto neighbors_density_pass(Exec& exec, const ParticleView<Real>& p, const NeighborView<Real>& nb,
                            const StepParams<Real>& sp) {
  return run_neighbor_pass(exec, "neighbors+density", DensityPass<Real>{p, nb, sp}, NoRecords{});
}

// Colour field, Akinci normals, offset surface flags and next temperature
// (ColorTemperaturePass); then the next temperature becomes
// current. Each term keeps its own sum, so the results equal those of separate loops bit for
// bit. With both on, the same loop also does particle_terms for each particle after its new
// temperature, on every executor: one loop and one barrier fewer. Returns whether it did.
template <typename Real, Executor Exec, typename Records>
bool color_temperature_pass(Exec& exec, ParticleView<Real>& state, const NeighborView<Real>& nb,
                            const StepParams<Real>& sp, Records records) {
  const bool color = SurfaceTensionMorris2000::on(sp.glass_forces), heat = sp.heat;
  const bool normal = SurfaceTensionAkinci2013::on(sp.glass_forces);
  if (!color && !normal && !heat) return false;
  const bool tools = (color || normal) && heat && ParticleTerms::any(sp.particle_terms);
  const char* const label =
      tools   ? (color ? "color+temperature+viscosity+tools" : "normal+temperature+viscosity+tools")
      : color ? (heat ? "color+temperature" : "color")
      : normal ? (heat ? "normal+temperature" : "normal")
               : "temperature";
  ParticleView<Real> after = state;  // the state once this pass is done
  if (heat) after.temperature = state.temperature_next;
  run_neighbor_pass(exec, label, ColorTemperaturePass<Real>{state, after, nb, sp, tools}, records);
  if (heat) std::swap(state.temperature, state.temperature_next);
  return tools;
}

// One step: grid -> neighbour lists + density -> colour field + temperature -> viscosity from T +
// tools -> forces -> rigid pieces' forces -> implicit viscosity (when chosen) -> integrate ->
// walls -> rigid pieces' motion. Work is fused into one
// loop wherever no particle reads a neighbour's result of that loop: each loop ends in a barrier,
// and on a loaded machine a barrier waits for a descheduled thread.
template <typename Real, Executor Exec>
void step(Exec& exec, StepBuffers<Real>& b, const StepParams<Real>& sp) {
  sort_and_reorder(exec, b);
  const NeighborView<Real> nb = b.neighbors;
  // The lanes' records of this step's density pass are handed to the passes that read them.
  const auto records = neighbors_density_pass(exec, b.particles, nb, sp);
  const bool tools_done = color_temperature_pass(exec, b.particles, nb, sp, records);
  const ParticleView<Real> p = b.particles;
  if (!tools_done && ParticleTerms::any(sp.particle_terms))
    exec.parallel_for("viscosity+tools", p.n, [=] GS_HD(int i) { particle_terms(p, sp, i); });
  run_neighbor_pass(exec, "forces",
                    ForcePass<Real>{p, nb, sp, RigidPiecesCarlson2004::marks(b.rigid, p)}, records);
  const bool rigid = RigidPiecesCarlson2004::forces(exec, b.rigid, p, nb, sp);
  if (sp.viscosity_implicit) {
    // A backend (or test) that did not allocate the solve's scratch would write through null.
    if (b.viscosity_solver.fixed == nullptr)
      throw std::logic_error("step: the implicit viscosity solve has no scratch (WeilerBuffers)");
    b.viscosity_result =
        viscosity_weiler2018(exec, ListPairs<Real>{nb, p}, p, sp, b.viscosity_solver,
                             b.viscosity_warm_start, b.viscosity_settings);
  }
  exec.parallel_for("integrate", p.n, [=] GS_HD(int i) {
    integrate_symplectic_euler(p, sp, i);
    if (!RigidPiecesCarlson2004::rigid(p.flags[i])) wall_contact_coulomb(p, sp, i);
  });
  if (rigid) RigidPiecesCarlson2004::move(exec, b.rigid, p, sp);
}

}  // namespace gs
