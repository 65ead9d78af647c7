// The neighbour passes of the step recipe (core/step.h) as the loop body of one particle: neighbour
// lists with density (2.13, 2.15), and colour field with temperature (2.18-2.21); the force pass
// is core/force_pass.h. Each pass is a struct of what it reads and a GS_HD operator()(i, group):
// particle i summed over its neighbours, alone or shared by a group of lanes
// (core/neighbor_groups.h). An executor may run a pass in a form of its own over the same
// functions (the CPU's SIMD lanes, core/cpu/lane_passes.h); run_neighbor_pass in core/step.h
// chooses.
#pragma once

#include "core/density_sph.h"
#include "core/heat_conduction_oda.h"
#include "core/kernels_muller2003.h"
#include "core/neighbor_grid.h"
#include "core/neighbor_groups.h"
#include "core/particle_state.h"
#include "core/particle_terms.h"
#include "core/pressure_wcsph.h"
#include "core/step_params.h"
#include "core/surface_heat_terms.h"
#include "core/surface_particles.h"
#include "core/surface_tension_morris2000.h"

namespace gs {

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
// density reads positions only, and the list it walks was just written.
template <typename Real>
struct DensityPass {
  using real = Real;
  ParticleView<Real> p;
  NeighborView<Real> nb;
  StepParams<Real> sp;

  template <LaneGroup G>
  GS_HD void operator()(int i, G g) const {
    build_neighbor_list_group(nb, p, i, g);
    g.sync();
    const Real rho = density_sph(nb, p, sp, i, g);
    if (g.rank == 0) set_density(p, sp, i, rho);
  }
};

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
template <typename Real, LaneGroup G = OneLane>
GS_HD GS_INLINE void color_temperature_alone(const NeighborView<Real>& nb,
                                             const ParticleView<Real>& p,
                                             const StepParams<Real>& sp, int i, G g = {}) {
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
// in one loop over the neighbours sharing W_poly6, each keeping its own sum. With `tools`, the
// same loop also does particle_terms for each particle after its new temperature (`after`: the
// state once the pass is done; it reads nothing of the neighbours).
template <typename Real>
struct ColorTemperaturePass {
  using real = Real;
  ParticleView<Real> p, after;
  NeighborView<Real> nb;
  StepParams<Real> sp;
  bool tools = false;

  template <LaneGroup G>
  GS_HD void operator()(int i, G g) const {
    color_temperature_alone(nb, p, sp, i, g);
    if (tools && g.rank == 0) particle_terms(after, sp, i);
  }
};

// What a pass hands the next ones when the executor runs no form of its own (see
// core/cpu/lane_passes.h for the records of the lanes).
struct NoRecords {};

}  // namespace gs
