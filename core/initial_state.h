// The initial state both backends start from: an n^3 cubic lattice centred at body.center, at
// body.temperature, at rest, with the holder's particles fixed; ids follow the lattice order
// (x fastest, z slowest, iz = 0 lowest).
#pragma once

#include "core/particle_state.h"
#include "core/simulation.h"

namespace gs {

// [-] body.particles_per_side a setup may ask for (the schema and check_setup read these): a cube
// of at least 2 per side, and no more than keeps 3 n^3 (the interleaved position components of a
// snapshot or a frame, indexed by int) within a 32-bit int.
inline constexpr int kMinParticlesPerSide = 2;
inline constexpr int kMaxParticlesPerSide = 894;

int particle_count(const BodySpec& body);

// WCSPH rest density rho0 (2.15) of the setup's lattice.
double rest_density(const SimulationSetup& setup);

// Fills position, velocity, temperature (when allocated), flags and id of p (p.n particles).
template <typename Real>
void fill_initial_state(const SimulationSetup& setup, const ParticleView<Real>& p);

}  // namespace gs
