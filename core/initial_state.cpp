#include "core/initial_state.h"

#include "core/density_sph.h"
#include "core/holder_rod.h"

namespace gs {

int particle_count(const BodySpec& body) {
  const long long n = body.particles_per_side;
  return static_cast<int>(n * n * n);
}

double rest_density(const SimulationSetup& setup) {
  const double s = setup.body.spacing;
  return lattice_rest_density(s, support_radius(setup),
                              setup.material.density * s * s * s);
}

template <typename Real>
void fill_initial_state(const SimulationSetup& setup, const ParticleView<Real>& p) {
  const BodySpec& body = setup.body;
  const int n = body.particles_per_side;
  const double c = 0.5 * (n - 1);
  int k = 0;
  for (int iz = 0; iz < n; ++iz)
    for (int iy = 0; iy < n; ++iy)
      for (int ix = 0; ix < n; ++ix, ++k) {
        p.x[k] = static_cast<Real>(body.center.x + (ix - c) * body.spacing);
        p.y[k] = static_cast<Real>(body.center.y + (iy - c) * body.spacing);
        p.z[k] = static_cast<Real>(body.center.z + (iz - c) * body.spacing);
        p.vx[k] = p.vy[k] = p.vz[k] = 0;
        if (p.temperature) p.temperature[k] = static_cast<Real>(body.temperature);
        p.flags[k] = held_by_holder(body, ix, iy, iz) ? flag::kFixed : 0u;
        p.id[k] = k;
      }
}

template void fill_initial_state<float>(const SimulationSetup&, const ParticleView<float>&);
template void fill_initial_state<double>(const SimulationSetup&, const ParticleView<double>&);

}  // namespace gs
