// The reaction of the gripped glass on each tweezers (force feedback; docs/physics.md "Grip
// reaction"). The tweezers hold their gripped particles on the tool's path (the grip is a
// constraint: core/integrate_symplectic_euler.h), so everything else that pushes those particles,
// the glass around them and gravity, pushes the tool instead:
//   F_t = sum over the particles i gripped by tweezers t of m (a_pressure + a_viscous +
//         a_surface + g)_i                                                   [N]
// the force the glass exerts on the tweezers; the hand holding them must exert -F_t. Left out:
// the constriction attraction (2.39), a correction of the discretisation toward the start point S
// rather than a contact force, and the inertia m dv/dt of the gripped particles, which the grip
// sets to the tool's velocity in one step (an impulse, ~1e-5 kg of glass at hand accelerations
// of a few m/s^2 gives < 1e-4 N). The burner exerts no force: it only heats (2.20).
// One per-particle function, summed by the executor's parallel_reduce, on every backend.
#pragma once

#include <cstdint>
#include <vector>

#include "core/force_pass.h"
#include "core/neighbor_grid.h"
#include "core/particle_state.h"
#include "core/step_params.h"
#include "core/vec3.h"

namespace gs {

// The force [N] of the glass and gravity on particle i when tweezers `tool` grips it, else zero.
template <typename Real>
GS_HD GS_INLINE Vec3d grip_reaction_of(const ParticleView<Real>& p, const NeighborView<Real>& nb,
                                       const StepParams<Real>& sp, int tool, int i) {
  const std::uint32_t f = p.flags[i];
  if (!(f & flag::kGripped) || tool_of(f) != tool) return {};
  const Vec3<Real> a = glass_acceleration(
      p, sp, i, [&](unsigned acting) { return glass_sums(p, nb, sp, acting, i); });
  return Vec3d{double(a.x), double(a.y), double(a.z)} * double(sp.mass);
}

// F_t of every tweezers of this step's commands (zero for an open grip), from the state and
// neighbour lists a step left: between steps, since a reduction returns to the host.
template <typename Real, typename Exec>
std::vector<Vec3d> grip_reactions(Exec& exec, const ParticleView<Real>& p,
                                  const NeighborView<Real>& nb, const StepParams<Real>& sp) {
  std::vector<Vec3d> out(static_cast<std::size_t>(sp.tweezers_count));
  if (!TweezersGrip::on(sp.particle_terms)) return out;
  for (int t = 0; t < sp.tweezers_count; ++t) {
    if (!sp.tool[t].active) continue;
    out[static_cast<std::size_t>(t)] = exec.parallel_reduce(
        "grip reaction", p.n, Vec3d{},
        [=] GS_HD(int i) { return grip_reaction_of(p, nb, sp, t, i); },
        [] GS_HD(const Vec3d& a, const Vec3d& b) { return a + b; });
  }
  return out;
}

}  // namespace gs
