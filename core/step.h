// The step recipe (SPEC.md "Per-step order" 2.8), written once for every backend. A backend
// supplies an executor `exec` satisfying Executor (core/executor.h: parallel_for, sort_by_cell,
// parallel_reduce). An executor that also offers SIMD lanes (LaneExecutor, the CPU) runs the
// neighbour passes in their lane forms (one particle per lane, each lane summing its own
// neighbours in list order): the same pair functions, the same results bit for bit. One that
// offers lane groups instead (GroupExecutor, the GPU) splits each particle's neighbour loop over
// the group's lanes and adds up their sums; without either, the passes run the scalar loops (a
// group of one lane).
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>

#include "core/density_sph.h"
#include "core/executor.h"
#include "core/force_pass.h"
#include "core/heat_conduction_oda.h"
#include "core/integrate_symplectic_euler.h"
#include "core/neighbor_grid.h"
#include "core/neighbor_groups.h"
#include "core/neighbor_lanes.h"
#include "core/particle_state.h"
#include "core/particle_terms.h"
#include "core/pressure_wcsph.h"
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
  parallel_for_groups(exec, "neighbors", p.n,
                      [=] GS_HD(int i, LaneGroup g) { build_neighbor_list_group(nb, p, i, g); });
}

// Per particle, with no neighbour reads: the per-particle terms (VFT viscosity from the
// temperature, the tweezers' grip; core/particle_terms.h).
template <typename Real>
GS_HD GS_INLINE void particle_terms(const ParticleView<Real>& p, const StepParams<Real>& sp,
                                    int i) {
  ParticleTerms::apply(sp.particle_terms, sp, p, i);
}

// (2.15) pressure and the surface flag of particle i from its density.
template <typename Real>
GS_HD GS_INLINE void set_density(const ParticleView<Real>& p, const StepParams<Real>& sp, int i,
                                 Real rho) {
  p.density[i] = rho;
  p.pressure[i] = PressureWcsph::pressure(sp.glass_forces, sp, rho);
  p.flags[i] =
      is_surface_particle(sp, rho) ? (p.flags[i] | flag::kSurface) : (p.flags[i] & ~flag::kSurface);
}

// Neighbour lists, then (2.13, 2.15) density, pressure and the surface flag in the same loop: the
// density reads positions only, and the list it walks was just written. With lanes (the CPU): the
// lists of a block, then its densities one particle per lane, then the records of its particles
// (write_record) for the colour and force passes.
template <typename Real, Executor Exec>
void neighbors_density_pass(Exec& exec, const ParticleView<Real>& p, const NeighborView<Real>& nb,
                            const StepParams<Real>& sp) {
  if constexpr (kHasLanes<Real, Exec>) {
    static_assert(LaneExecutor<Exec, Real>, "an executor with Lanes<Real> must offer all of them");
    using L = typename Exec::template Lanes<Real>;
    using V = typename L::value;
    Real* const records = exec.template lane_scratch<Real>(std::size_t(kRecordFields) * p.n);
    exec.parallel_for_blocks("neighbors+density", p.n, L::width, [=](int i0) {
      build_neighbor_lists_lanes<Real, L>(nb, p, i0, i0 + L::width < p.n ? i0 + L::width : p.n);
      const LaneBlock<L::width> b = lane_block<L::width>(nb, p.n, i0);
      V sum{};
      for_each_neighbor_lanes<Real, V, typename L::mask>(
          nb, p, b, [&](const int*, auto keep, V, V, V, V r2) __attribute__((always_inline)) {
            sum = keep ? sum + poly6(sp.kernel, r2) : sum;
          });
      for (int l = 0; l < b.lanes; ++l) {
        const int i = b.slot[l];
        set_density(p, sp, i, b.count[l] ? sp.mass * sum[l] : density_sph(nb, p, sp, i));
        write_record(p, records, i);
      }
    });
  } else {
    parallel_for_groups(exec, "neighbors+density", p.n, [=] GS_HD(int i, LaneGroup g) {
      build_neighbor_list_group(nb, p, i, g);
      g.sync();
      const Real rho = density_sph(nb, p, sp, i, g);
      if (g.rank == 0) set_density(p, sp, i, rho);
    });
  }
}

// The end of color_temperature_pass for particle i at temperature t with its sums.
template <typename Real>
GS_HD GS_INLINE void set_color_temperature(const ParticleView<Real>& p, const StepParams<Real>& sp,
                                           int i, Real t, Real csum, Real tsum) {
  if (SurfaceTensionMorris2000::on(sp.glass_forces)) p.color[i] = sp.mass * csum;
  if (!sp.heat) return;
  const int m = material_of(p.flags[i]);
  Real dt = sp.conduction[m].conduction * tsum;
  if (p.flags[i] & flag::kSurface)
    dt += SurfaceHeatTerms::change(sp.surface_heat[m], sp, p.x[i], p.y[i], p.z[i], t);
  p.temperature_next[i] = t + dt;
}

// Colour field and next temperature of particle i from all its neighbours, or from a group's lanes
// (core/neighbor_groups.h; lane 0 stores).
template <typename Real>
GS_HD GS_INLINE void color_temperature_alone(const NeighborView<Real>& nb,
                                             const ParticleView<Real>& p,
                                             const StepParams<Real>& sp, int i, LaneGroup g = {}) {
  const bool color = SurfaceTensionMorris2000::on(sp.glass_forces), heat = sp.heat;
  const Real t = heat ? p.temperature[i] : Real(0);
  Real csum = 0, tsum = 0;
  for_each_neighbor_group(nb, p, i, g, [&](int j, Real, Real, Real, Real r2) {
    const Real w = poly6(sp.kernel, r2);
    if (color) csum += SurfaceTensionMorris2000::color_pair(w, p.density[j]);
    if (heat) tsum += HeatConductionOda::pair(t, p.temperature[j], w);
  });
  csum = g.sum(csum);
  tsum = g.sum(tsum);
  if (g.rank == 0) set_color_temperature(p, sp, i, t, csum, tsum);
}

// (2.21) colour field and (2.18-2.20) next temperature from conduction and the surface heat terms,
// in one loop over the neighbours sharing W_poly6; then the next temperature becomes current.
// Each keeps its own sum, so the results equal those of separate loops (heat_conduction_oda) bit
// for bit. With both terms on, the same loop also does particle_terms for each particle after its
// new temperature (it reads nothing of the neighbours), on every executor: one loop and one
// barrier fewer. Returns whether it did.
template <typename Real, Executor Exec>
bool color_temperature_pass(Exec& exec, ParticleView<Real>& state, const NeighborView<Real>& nb,
                            const StepParams<Real>& sp) {
  const bool color = SurfaceTensionMorris2000::on(sp.glass_forces), heat = sp.heat;
  if (!color && !heat) return false;
  const ParticleView<Real> p = state;
  const char* const label = color ? (heat ? "color+temperature" : "color") : "temperature";
  const bool tools = color && heat && ParticleTerms::any(sp.particle_terms);
  ParticleView<Real> after = p;  // the state once this pass is done
  if (heat) after.temperature = p.temperature_next;
  if constexpr (kHasLanes<Real, Exec>) {
    static_assert(LaneExecutor<Exec, Real>, "an executor with Lanes<Real> must offer all of them");
    using L = typename Exec::template Lanes<Real>;
    using V = typename L::value;
    constexpr int W = L::width;
    const Real* const records = exec.template lane_scratch<Real>(std::size_t(kRecordFields) * p.n);
    exec.parallel_for_blocks(
        tools ? "color+temperature+viscosity+tools" : label, p.n, W, [=](int i0) {
          const LaneBlock<W> b = lane_block<W>(nb, p.n, i0);
          const V t = heat ? gather<V, W>(p.temperature, b.slot) : V{};
          V csum{}, tsum{};
          for_each_neighbor_record_lanes<L>(
              nb, p, records, b,
              [&](const int* j, auto keep, const V* f, V, V, V,
                  V r2) __attribute__((always_inline)) {
                const V w = poly6(sp.kernel, r2);
                if (color)
                  csum = keep ? csum + SurfaceTensionMorris2000::color_pair(w, f[record::kDensity])
                              : csum;
                if (heat)
                  tsum = keep ? tsum + HeatConductionOda::pair(t, gather<V, W>(p.temperature, j), w)
                              : tsum;
              });
          for (int l = 0; l < b.lanes; ++l) {
            const int i = b.slot[l];
            if (b.count[l])
              set_color_temperature(p, sp, i, t[l], csum[l], tsum[l]);
            else
              color_temperature_alone(nb, p, sp, i);
            if (tools) particle_terms(after, sp, i);
          }
        });
    if (heat) std::swap(state.temperature, state.temperature_next);
    return tools;
  } else {
    parallel_for_groups(exec, tools ? "color+temperature+viscosity+tools" : label, p.n,
                        [=] GS_HD(int i, LaneGroup g) {
                          color_temperature_alone(nb, p, sp, i, g);
                          if (tools && g.rank == 0) particle_terms(after, sp, i);
                        });
    if (heat) std::swap(state.temperature, state.temperature_next);
    return tools;
  }
}

// One step: grid -> neighbour lists + density -> colour field + temperature -> viscosity from T +
// tools -> forces -> implicit viscosity (when chosen) -> integrate -> walls. Work is fused into one
// loop wherever no particle reads a neighbour's result of that loop: each loop ends in a barrier,
// and on a loaded machine a barrier waits for a descheduled thread.
template <typename Real, Executor Exec>
void step(Exec& exec, StepBuffers<Real>& b, const StepParams<Real>& sp) {
  sort_and_reorder(exec, b);
  const NeighborView<Real> nb = b.neighbors;
  neighbors_density_pass(exec, b.particles, nb, sp);
  const bool tools_done = color_temperature_pass(exec, b.particles, nb, sp);
  const ParticleView<Real> p = b.particles;
  if (!tools_done && ParticleTerms::any(sp.particle_terms))
    exec.parallel_for("viscosity+tools", p.n, [=] GS_HD(int i) { particle_terms(p, sp, i); });
  force_pass(exec, p, nb, sp);
  if (sp.viscosity_implicit)
    b.viscosity_result =
        viscosity_weiler2018(exec, ListPairs<Real>{nb, p}, p, sp, b.viscosity_solver,
                             b.viscosity_warm_start, b.viscosity_settings);
  exec.parallel_for("integrate", p.n, [=] GS_HD(int i) {
    integrate_symplectic_euler(p, sp, i);
    wall_contact_coulomb(p, sp, i);
  });
}

}  // namespace gs
