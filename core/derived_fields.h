// The fields a step derives from positions and temperatures (density, pressure, the surface and
// VFT flags, colour field, normals, viscosity), computed for the current state without advancing
// it. A backend runs it on its initial state, so that frame 0 of a dump holds real values instead
// of zeros. It changes nothing a step reads before writing it: the trajectory is the same.
#pragma once

#include "core/step.h"

namespace gs {

template <typename Real, typename Exec>
void derive_fields(Exec& exec, StepBuffers<Real>& b, const StepParams<Real>& sp) {
  sort_and_reorder(exec, b);
  const NeighborView<Real> nb = b.neighbors;
  neighbors_density_pass(exec, b.particles, nb, sp);
  const ParticleView<Real> p = b.particles;
  const bool color = SurfaceTensionMorris2000::on(sp.glass_forces);
  const bool vft = GlassViscosityVft::on(sp.particle_terms);
  const bool surface =
      SurfaceTensionAkinci2013::on(sp.glass_forces) || (sp.surface_offset && sp.heat);
  if (!color && !surface && !vft) return;
  // The normals and offset flags as the colour pass computes them, without its colour and heat.
  StepParams<Real> q = sp;
  q.heat = 0;
  static_cast<SurfaceTensionMorris2000::Params<Real>&>(q.glass_forces).surface_tension = 0;
  exec.parallel_for("derived fields", p.n, [=] GS_HD(int i) {
    if (color) p.color[i] = SurfaceTensionMorris2000::color_field(nb, p, sp, i);
    if (surface) color_temperature_alone(nb, p, q, i);
    if (vft) GlassViscosityVft::apply(sp.particle_terms, sp, p, i);
  });
}

}  // namespace gs
