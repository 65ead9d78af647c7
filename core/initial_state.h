// The initial state both backends start from: the particles of each body (core/body_shapes.h) in
// order (the first body, then setup.more_bodies), at the body's temperature, at rest, with the
// holder's particles fixed and the body's material index in the flags; ids count up in that order
// and within a body follow its lattice order (x fastest, z slowest).
#pragma once

#include <string>
#include <vector>

#include "core/particle_state.h"
#include "core/simulation.h"

namespace gs {

// [-] body.particles_per_side a setup may ask for (the schema and check_setup read these): a cube
// of at least 2 per side, and no more than keeps 3 n^3 (the interleaved position components of a
// snapshot or a frame, indexed by int) within a 32-bit int. kMaxParticles bounds all bodies
// together the same way.
inline constexpr int kMinParticlesPerSide = 2;
inline constexpr int kMaxParticlesPerSide = 894;
inline constexpr long long kMaxParticles =
    static_cast<long long>(kMaxParticlesPerSide) * kMaxParticlesPerSide * kMaxParticlesPerSide;

// The bodies of a setup: body 0 is setup.body, body k > 0 is setup.more_bodies[k - 1].
int body_count(const SimulationSetup& setup);
const BodySpec& body_at(const SimulationSetup& setup, int k);
const MaterialSpec& material_at(const SimulationSetup& setup, int k);

// The distinct materials of the bodies, in order of first use; material_index(setup, k) is body
// k's index in it (what flag::material_of gives for its particles).
std::vector<MaterialSpec> setup_materials(const SimulationSetup& setup);
int material_index(const SimulationSetup& setup, int k);

// The setup as material m alone sees it, for the per-material constants (core/step_params.h) and
// checks: material m, and the hottest initial temperature of the bodies made of it.
SimulationSetup material_setup(const SimulationSetup& setup, int m);

// [-] particles of all bodies together.
long long particle_count(const SimulationSetup& setup);

// The first two bodies with particles closer than one spacing, as a sentence naming them and
// where ("" when none): "bodies 0 and 1 overlap: ...".
struct BodyOverlap {
  int first = -1, second = -1;  // body indices; -1: none
  std::string message;
};
BodyOverlap first_body_overlap(const SimulationSetup& setup);

// WCSPH rest density rho0 (2.15) of the setup's lattice.
double rest_density(const SimulationSetup& setup);

// Fills position, velocity, temperature (when allocated), flags and id of p (p.n particles).
template <typename Real>
void fill_initial_state(const SimulationSetup& setup, const ParticleView<Real>& p);

}  // namespace gs
