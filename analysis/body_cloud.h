// One frame of a run as the metrics see it: particle positions, temperatures and volumes, with the
// run's support radius and lattice spacing. Built from a dump frame and the dump's scenario.
#pragma once

#include <vector>

#include "core/simulation.h"
#include "core/snapshot.h"
#include "core/vec3.h"

namespace gs::analysis {

struct BodyCloud {
  std::vector<Vec3d> position;      // [m] (n)
  std::vector<double> temperature;  // [degC] (n); empty when the run has no temperature field
  std::vector<double> volume;       // [m^3] (n) particle volume m / rho
  double h = 0;                     // [m] kernel support radius
  double spacing = 0;               // [m] initial lattice spacing
  long long step = 0;               // [-] steps completed
  double time = 0;                  // [s] simulated time
};

// Throws InputError when the snapshot lacks positions or densities.
BodyCloud body_cloud(const Snapshot& snapshot, const SimulationSetup& setup);

}  // namespace gs::analysis
