// The holder (SPEC.md: lampworking glass sits on a rod): which particles of a body it fixes in
// place. kRod: particles within `radius` of the vertical line through the body's centre and at most
// `height` above the body's lowest lattice layer (the rod's tip inside the glass); kBottomLayer:
// the lowest `layers` lattice layers.
#pragma once

#include "core/sim_spec.h"
#include "core/vec3.h"

namespace gs {

// The particle at `offset` [m] from the body's centre, `layer` lattice layers above its lowest
// one. Host only.
inline bool held_by_holder(const BodySpec& body, const Vec3d& offset, int layer) {
  const HolderSpec& h = body.holder;
  switch (h.kind) {
    case HolderKind::kNone:
      return false;
    case HolderKind::kBottomLayer:
      return layer < h.layers;
    case HolderKind::kRod:
      return offset.x * offset.x + offset.y * offset.y <= h.radius * h.radius &&
             layer * body.spacing <= h.height;
  }
  return false;
}

}  // namespace gs
