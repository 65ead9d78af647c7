// The fields a step derives from positions and temperatures (density, pressure, the surface and
// VFT flags, colour field, viscosity), computed for the current state without advancing it. A
// backend runs it on its initial state, so that frame 0 of a dump holds real values instead of
// zeros. It changes nothing a step reads before writing it: the trajectory is the same.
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
  if (!color && !vft) return;
  exec.parallel_for("derived fields", p.n, [=] GS_HD(int i) {
    if (color) p.color[i] = SurfaceTensionMorris2000::color_field(nb, p, sp, i);
    if (vft) GlassViscosityVft::apply(sp.particle_terms, sp, p, i);
  });
}

}  // namespace gs
