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
#include "core/surface_tension_akinci2013.h"
#include "core/surface_tension_morris2000.h"

namespace gs {

// Per particle, with no neighbour reads: the per-particle terms (VFT viscosity from the
// temperature, the tweezers' grip; core/particle_terms.h).
template <typename Real>
GS_HD GS_INLINE void particle_terms(const ParticleView<Real>& p, const StepParams<Real>& sp,
                                    int i) {
  ParticleTerms::apply(sp.particle_terms, sp, p, i);
}

// (2.15) pressure and (density detection) the surface flag of particle i from its density.
template <typename Real>
GS_HD GS_INLINE void set_density(const ParticleView<Real>& p, const StepParams<Real>& sp, int i,
                                 Real rho) {
  p.density[i] = rho;
  p.pressure[i] = PressureWcsph::pressure(sp.glass_forces, sp, rho);
  if (sp.surface_offset) return;  // the colour pass sets the flag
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

// The colour pass's sums besides colour and conduction: the neighbourhood offset (surface
// detection, core/surface_particles.h) and the Akinci normal (core/surface_tension_akinci2013.h).
template <typename V>
struct SurfaceSums {
  Vec3<V> offset, normal;
};

template <typename Real, typename V, typename Keep>
GS_HD GS_INLINE void surface_sums_add(SurfaceSums<V>& s, const StepParams<Real>& sp, Keep keep, V w,
                                      V rhoj, V dx, V dy, V dz, V r2) {
  if (sp.surface_offset) surface_offset_add(s.offset, keep, w, dx, dy, dz);
  if (SurfaceTensionAkinci2013::on(sp.glass_forces))
    SurfaceTensionAkinci2013::normal_add(s.normal, sp.kernel, keep, rhoj, dx, dy, dz, r2);
}

// The end of color_temperature_pass for particle i at temperature t with its sums: the colour,
// the normal, the surface flag (offset detection) and the next temperature, whose surface heat
// terms act on the particle's exposed area.
template <typename Real>
GS_HD GS_INLINE void set_color_temperature(const ParticleView<Real>& p, const StepParams<Real>& sp,
                                           int i, Real t, Real csum, Real tsum,
                                           const SurfaceSums<Real>& ss) {
  if (SurfaceTensionMorris2000::on(sp.glass_forces)) p.color[i] = sp.mass * csum;
  if (SurfaceTensionAkinci2013::on(sp.glass_forces)) {
    const Real f = sp.kernel.h * sp.mass;
    p.normal_x[i] = f * ss.normal.x;
    p.normal_y[i] = f * ss.normal.y;
    p.normal_z[i] = f * ss.normal.z;
  }
  Real area = 1;  // [s^2] exposed area
  if (sp.surface_offset) {
    area = exposed_area_ratio(sp, ss.offset);
    p.flags[i] = area > 0 ? (p.flags[i] | flag::kSurface) : (p.flags[i] & ~flag::kSurface);
  }
  if (!sp.heat) return;
  const int m = material_of(p.flags[i]);
  Real dt = sp.conduction[m].conduction * tsum;
  if (p.flags[i] & flag::kSurface) {
    const Real change = SurfaceHeatTerms::change(sp.surface_heat[m], sp, p.x[i], p.y[i], p.z[i], t);
    dt += sp.surface_offset ? area * change : change;
  }
  p.temperature_next[i] = t + dt;
}

// Colour field, normal, surface flag and next temperature of particle i from all its neighbours,
// or from a group's lanes (core/neighbor_groups.h; lane 0 stores).
template <typename Real, LaneGroup G = OneLane>
GS_HD GS_INLINE void color_temperature_alone(const NeighborView<Real>& nb,
                                             const ParticleView<Real>& p,
                                             const StepParams<Real>& sp, int i, G g = {}) {
  const bool color = SurfaceTensionMorris2000::on(sp.glass_forces), heat = sp.heat;
  const Real t = heat ? p.temperature[i] : Real(0);
  Real csum = 0, tsum = 0;
  SurfaceSums<Real> ss;
  for_each_neighbor_group(nb, p, i, g, [&](int j, Real dx, Real dy, Real dz, Real r2) {
    const Real w = poly6(sp.kernel, r2);
    if (color) csum += SurfaceTensionMorris2000::color_pair(w, p.density[j]);
    if (heat) tsum += HeatConductionOda::pair(t, p.temperature[j], w);
    surface_sums_add(ss, sp, true, w, p.density[j], dx, dy, dz, r2);
  });
  csum = g.sum(csum);
  tsum = g.sum(tsum);
  if (sp.surface_offset) ss.offset = {g.sum(ss.offset.x), g.sum(ss.offset.y), g.sum(ss.offset.z)};
  if (SurfaceTensionAkinci2013::on(sp.glass_forces))
    ss.normal = {g.sum(ss.normal.x), g.sum(ss.normal.y), g.sum(ss.normal.z)};
  if (g.rank == 0) set_color_temperature(p, sp, i, t, csum, tsum, ss);
}

// (2.21) colour field, Akinci normals, surface flags (offset detection) and (2.18-2.20) next
// temperature from conduction and the surface heat terms, in one loop over the neighbours sharing
// W_poly6, each keeping its own sum. With `tools`, the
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
