// A snapshot's positions and temperatures as the float arrays a ParticlesView borrows: the app's
// frames, `glasssim render` and the render tests all draw dumped or downloaded states this way.
#pragma once

#include <vector>

#include "core/snapshot.h"
#include "render/renderer.h"

namespace gs::render {

class SnapshotParticles {
 public:
  // Copies "position" and "temperature" (f32 or f64) to float; a snapshot without temperatures
  // (heat off) reads `uniform_temperature` [degC] everywhere. The view borrows this object's
  // arrays until the next call. Throws RunError when the snapshot has no positions.
  ParticlesView view(const Snapshot& snapshot, double support_radius, double spacing,
                     double uniform_temperature);

 private:
  std::vector<float> position_;     // [m] (count * 3)
  std::vector<float> temperature_;  // [degC] (count)
};

}  // namespace gs::render
