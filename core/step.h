// The step recipe (SPEC.md "Per-step order" 2.8), written once for every backend. A backend
// supplies an executor `exec` with
//   exec.parallel_for(const char* label, int n, fn)  // fn(int i) for i in [0, n), GS_HD
//   exec.sort_by_cell(const char* label, int n, int cells, const int* cell, const std::int32_t* id,
//                     int* cell_start, int* order)
// where sort_by_cell orders particles by (cell, id): cell_start (cells + 1 entries) is the
// exclusive prefix sum of the cell counts with cell_start[cells] = n, and order[k] is the current
// slot of the particle that goes to slot k. The executor times each call by its label.
// Lambdas capture views and params by value (`[=] GS_HD`), never host objects, so the CUDA backend
// runs the same bodies as device lambdas.
#pragma once

#include <cmath>
#include <cstdint>
#include <utility>

#include "core/air_cooling.h"
#include "core/burner_heating.h"
#include "core/density_sph.h"
#include "core/domain_box.h"
#include "core/glass_viscosity_vft.h"
#include "core/gravity.h"
#include "core/heat_conduction_oda.h"
#include "core/integrate_symplectic_euler.h"
#include "core/neighbor_grid.h"
#include "core/particle_state.h"
#include "core/pressure_wcsph.h"
#include "core/step_params.h"
#include "core/surface_particles.h"
#include "core/surface_tension_morris2000.h"
#include "core/tweezers_constriction.h"
#include "core/viscosity_muller2003.h"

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
};

// Grid: cell of each particle, counting sort by (cell, id), reorder of the state fields; sets the
// grid's cell_start.
template <typename Real, typename Exec>
void sort_and_reorder(Exec& exec, StepBuffers<Real>& b) {
  const int n = b.particles.n;
  const ParticleView<Real> src = b.particles, dst = b.spare;
  const GridView<Real> g = b.neighbors.grid;
  int* const cell = b.cell;
  const int* const order = b.order;
  exec.parallel_for("grid.cell", n,
                    [=] GS_HD(int i) { cell[i] = cell_index(g, src.x[i], src.y[i], src.z[i]); });
  exec.sort_by_cell("grid.sort", n, g.cells(), b.cell, src.id, b.cell_start, b.order);
  exec.parallel_for("grid.reorder", n, [=] GS_HD(int k) {
    const int i = order[k];
    dst.x[k] = src.x[i];
    dst.y[k] = src.y[i];
    dst.z[k] = src.z[i];
    dst.vx[k] = src.vx[i];
    dst.vy[k] = src.vy[i];
    dst.vz[k] = src.vz[i];
    if (src.temperature) dst.temperature[k] = src.temperature[i];
    dst.flags[k] = src.flags[i];
    dst.id[k] = src.id[i];
  });
  std::swap(b.particles, b.spare);
  b.neighbors.grid.cell_start = b.cell_start;
}

// Grid and neighbour lists.
template <typename Real, typename Exec>
void sort_into_cells(Exec& exec, StepBuffers<Real>& b) {
  sort_and_reorder(exec, b);
  const ParticleView<Real> p = b.particles;
  const NeighborView<Real> nb = b.neighbors;
  exec.parallel_for("neighbors", p.n, [=] GS_HD(int i) { build_neighbor_list(nb, p, i); });
}

// Neighbour lists, then (2.13, 2.15) density, pressure and the surface flag in the same loop: the
// density reads positions only, and the list it walks was just written.
template <typename Real, typename Exec>
void neighbors_density_pass(Exec& exec, const ParticleView<Real>& p, const NeighborView<Real>& nb,
                            const StepParams<Real>& sp) {
  exec.parallel_for("neighbors+density", p.n, [=] GS_HD(int i) {
    build_neighbor_list(nb, p, i);
    const Real rho = density_sph(nb, p, sp, i);
    p.density[i] = rho;
    p.pressure[i] = pressure_wcsph(sp, rho);
    p.flags[i] = is_surface_particle(sp, rho) ? (p.flags[i] | flag::kSurface)
                                              : (p.flags[i] & ~flag::kSurface);
  });
}

// (2.21) colour field and (2.18-2.20) next temperature from conduction, air cooling and the burner,
// in one loop over the neighbours sharing W_poly6; then the next temperature becomes current.
// Each keeps its own sum, so the results equal color_field and heat_conduction_oda bit for bit.
template <typename Real, typename Exec>
void color_temperature_pass(Exec& exec, ParticleView<Real>& state, const NeighborView<Real>& nb,
                            const StepParams<Real>& sp) {
  if (!sp.surface_tension && !sp.heat) return;
  const ParticleView<Real> p = state;
  const bool color = sp.surface_tension, heat = sp.heat;
  exec.parallel_for(color ? (heat ? "color+temperature" : "color") : "temperature", p.n,
                    [=] GS_HD(int i) {
                      const Real t = heat ? p.temperature[i] : Real(0);
                      Real csum = 0, tsum = 0;
                      for_each_neighbor(nb, p, i, [&](int j, Real, Real, Real, Real r2) {
                        const Real w = poly6(sp.kernel, r2);
                        if (color) csum += color_field_pair(p, j, w);
                        if (heat) tsum += heat_conduction_pair(p, t, j, w);
                      });
                      if (color) p.color[i] = sp.mass * csum;
                      if (!heat) return;
                      Real dt = sp.conduction * tsum;
                      if (p.flags[i] & flag::kSurface)
                        dt += air_cooling(sp, t) + burner_heating(sp, p.x[i], p.y[i], p.z[i], t);
                      p.temperature_next[i] = t + dt;
                    });
  if (heat) std::swap(state.temperature, state.temperature_next);
}

// (2.14, 2.16, 2.25, 2.39, gravity) acceleration of every particle that moves.
template <typename Real, typename Exec>
void force_pass(Exec& exec, const ParticleView<Real>& p, const NeighborView<Real>& nb,
                const StepParams<Real>& sp) {
  exec.parallel_for("forces", p.n, [=] GS_HD(int i) {
    Vec3<Real> a;
    const std::uint32_t f = p.flags[i];
    if (f & flag::kGripped) {
      // Held by the tweezers: only the pull toward S acts besides following M.
      a = tweezers_attraction(p, sp, i);
    } else if (!(f & (flag::kFixed | flag::kFrozen))) {
      // One loop over the neighbours for all three pair forces (one sqrt per pair); each term
      // keeps its own sum, so the result equals that of the per-term functions bit for bit.
      const Real pi = p.pressure[i], mui = sp.viscosity ? p.viscosity[i] : Real(0);
      const Real rhoi = p.density[i], ci = sp.surface_tension ? p.color[i] : Real(0);
      const Real vxi = p.vx[i], vyi = p.vy[i], vzi = p.vz[i];
      const bool visc = sp.viscosity;
      const bool surface = sp.surface_tension && is_surface_particle(sp, rhoi);
      Vec3<Real> ap, av;
      ColorSums<Real> cs;
      for_each_neighbor(nb, p, i, [&](int j, Real dx, Real dy, Real dz, Real r2) {
        const Real r = std::sqrt(r2);
        const Real s = pressure_pair(p, sp, pi, j, r);
        ap.x -= s * dx;
        ap.y -= s * dy;
        ap.z -= s * dz;
        if (visc) {
          const Real sv = viscosity_pair(p, sp, mui, j, r);
          av.x += sv * (p.vx[j] - vxi);
          av.y += sv * (p.vy[j] - vyi);
          av.z += sv * (p.vz[j] - vzi);
        }
        if (surface) color_sums_add(cs, p, sp, ci, j, dx, dy, dz, r2);
      });
      const Real m_rho = sp.mass / rhoi;
      a = gravity_acceleration(sp) + ap * m_rho;
      if (visc) a += av * m_rho;
      if (surface) a += surface_tension_from_sums(cs, sp, rhoi);
      if (sp.tweezers) a += tweezers_attraction(p, sp, i);
    }
    p.ax[i] = a.x;
    p.ay[i] = a.y;
    p.az[i] = a.z;
  });
}

// One step: grid -> neighbour lists + density -> colour field + temperature -> viscosity from T +
// tools -> forces -> integrate -> walls. Work is fused into one loop wherever no particle reads a
// neighbour's result of that loop: each loop ends in a barrier, and on a loaded machine a barrier
// waits for a descheduled thread.
template <typename Real, typename Exec>
void step(Exec& exec, StepBuffers<Real>& b, const StepParams<Real>& sp) {
  sort_and_reorder(exec, b);
  const NeighborView<Real> nb = b.neighbors;
  neighbors_density_pass(exec, b.particles, nb, sp);
  color_temperature_pass(exec, b.particles, nb, sp);
  const ParticleView<Real> p = b.particles;
  // Per particle, with no neighbour reads: one loop for both.
  if (sp.viscosity || sp.tweezers)
    exec.parallel_for("viscosity+tools", p.n, [=] GS_HD(int i) {
      if (sp.viscosity) glass_viscosity_vft(p, sp, i);
      if (sp.tweezers) tweezers_grip(p, sp, i);
    });
  force_pass(exec, p, nb, sp);
  exec.parallel_for("integrate", p.n, [=] GS_HD(int i) {
    integrate_symplectic_euler(p, sp, i);
    domain_box(p, sp, i);
  });
}

}  // namespace gs
