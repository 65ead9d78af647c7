// The holder (SPEC.md: lampworking glass sits on a rod): which lattice particles it fixes in place.
// kRod: particles within `radius` of the body's vertical axis and at most `height` above the lowest
// layer (the rod's tip inside the glass); kBottomLayer: the lowest `layers` layers.
#pragma once

#include "core/sim_spec.h"

namespace gs {

// Lattice particle (ix, iy, iz) of an n^3 cube, iz = 0 lowest. Host only.
inline bool held_by_holder(const BodySpec& body, int ix, int iy, int iz) {
  const HolderSpec& h = body.holder;
  const double c = 0.5 * (body.particles_per_side - 1);
  switch (h.kind) {
    case HolderKind::kNone:
      return false;
    case HolderKind::kBottomLayer:
      return iz < h.layers;
    case HolderKind::kRod: {
      const double dx = (ix - c) * body.spacing, dy = (iy - c) * body.spacing;
      return dx * dx + dy * dy <= h.radius * h.radius && iz * body.spacing <= h.height;
    }
  }
  return false;
}

}  // namespace gs
