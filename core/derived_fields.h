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
  if (!sp.surface_tension && !sp.viscosity) return;
  exec.parallel_for("derived fields", p.n, [=] GS_HD(int i) {
    if (sp.surface_tension) p.color[i] = color_field(nb, p, sp, i);
    if (sp.viscosity) glass_viscosity_vft(p, sp, i);
  });
}

}  // namespace gs
