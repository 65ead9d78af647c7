// The force pass of the step recipe (core/step.h): the acceleration of every particle that moves,
// from the force terms (core/force_terms.h). One loop over the neighbours for all pair terms (one
// sqrt per pair); each term keeps its own sums, so the result equals that of one loop per term
// bit for bit. The CPU's SIMD lanes run the same functions on a vector of particles
// (core/cpu/lane_passes.h).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/force_terms.h"
#include "core/neighbor_grid.h"
#include "core/neighbor_groups.h"
#include "core/particle_state.h"
#include "core/step_params.h"

namespace gs {

template <typename V>
using GlassSums = GlassForces::Sums<V>;

// Pair sums of particle i over its neighbours for the glass force terms among `acting`: all of
// them, or the share of lane g.rank of a group (core/neighbor_groups.h; GlassForces::group_sum
// then adds up the lanes).
template <typename Real, LaneGroup G = OneLane>
GS_HD GS_INLINE GlassSums<Real> glass_sums(const ParticleView<Real>& p,
                                           const NeighborView<Real>& nb, const StepParams<Real>& sp,
                                           unsigned acting, int i, G g = {}) {
  const unsigned reads = GlassForces::reads(acting);
  const ForceOperand<Real> a = force_operand(p, reads, i);
  GlassSums<Real> s;
  for_each_neighbor_group(nb, p, i, g, [&](int j, Real dx, Real dy, Real dz, Real r2) {
    GlassForces::add(s, acting, sp.glass_forces, sp, a, force_operand(p, reads, j),
                     PairDistance<Real>{dx, dy, dz, r2, std::sqrt(r2)}, true);
  });
  return s;
}

// Acceleration of particle i by the glass around it and gravity, without the tools;
// sums(acting) gives its pair sums for the terms among `acting`.
template <typename Real, typename Sums>
GS_HD GS_INLINE Vec3<Real> glass_acceleration(const ParticleView<Real>& p,
                                              const StepParams<Real>& sp, int i, Sums&& sums) {
  const unsigned acting = GlassForces::acting(sp.glass_forces, sp, p, i);
  return GlassForces::acceleration(acting, sp.glass_forces, sp, p, i, sums(acting));
}

// The tools' acceleration of particle i (they keep no pair sums).
template <typename Real>
GS_HD GS_INLINE Vec3<Real> tool_acceleration(const ParticleView<Real>& p,
                                             const StepParams<Real>& sp, int i) {
  const unsigned acting = ToolForces::acting(sp.tool_forces, sp, p, i);
  return ToolForces::acceleration(acting, sp.tool_forces, sp, p, i, ToolForces::Sums<Real>{});
}

// Whether a particle of these flags takes the glass forces: not gripped (the tools alone move
// it), held or frozen.
GS_HD GS_INLINE bool takes_glass_forces(std::uint32_t f) {
  return !(f & (flag::kGripped | flag::kFixed | flag::kFrozen));
}

// Acceleration of particle i; sums(acting) gives its pair sums and is called only for a particle
// that moves freely (takes_glass_forces).
template <typename Real, typename Sums>
GS_HD GS_INLINE Vec3<Real> particle_acceleration(const ParticleView<Real>& p,
                                                 const StepParams<Real>& sp, int i, Sums&& sums) {
  const std::uint32_t f = p.flags[i];
  // Held by the tweezers: only the tools act besides following M.
  if (f & flag::kGripped) return tool_acceleration(p, sp, i);
  if (f & (flag::kFixed | flag::kFrozen)) return {};
  Vec3<Real> a = glass_acceleration(p, sp, i, sums);
  if (ToolForces::acting(sp.tool_forces, sp, p, i)) a += tool_acceleration(p, sp, i);
  return a;
}

template <typename Real>
GS_HD GS_INLINE void store_acceleration(const ParticleView<Real>& p, int i, const Vec3<Real>& a) {
  p.ax[i] = a.x;
  p.ay[i] = a.y;
  p.az[i] = a.z;
}

// Where the force pass marks the rigid (frozen) particles for the rigid pieces' labelling
// (core/rigid_pieces_carlson2004.h): label[i] = i if rigid, else -1, and *any = 1 if any is. The
// pass visits every particle once after this step's viscosity and reads no neighbour's label, so
// marking there costs no pass (and no barrier) of its own. label null: no marks.
struct RigidMarks {
  int* label = nullptr;  // [-] (n)
  int* any = nullptr;    // [-] (1) set to 1 where a particle is rigid (every writer writes 1)
  GS_HD GS_INLINE void mark(std::uint32_t f, int i) const {
    if (label == nullptr) return;
    const bool rigid = (f & flag::kFrozen) != 0;
    label[i] = rigid ? i : -1;
    if (rigid) *any = 1;
  }
};

// The force pass: the acceleration of particle i, its pair sums over its neighbours shared by the
// group's lanes. Whether and which sums a particle needs depends on it alone: a group takes one
// branch. It also marks the rigid particles (RigidMarks).
template <typename Real>
struct ForcePass {
  using real = Real;
  ParticleView<Real> p;
  NeighborView<Real> nb;
  StepParams<Real> sp;
  RigidMarks marks;

  template <LaneGroup G>
  GS_HD void operator()(int i, G g) const {
    const Vec3<Real> a = particle_acceleration(p, sp, i, [&](unsigned acting) {
      GlassSums<Real> s = glass_sums(p, nb, sp, acting, i, g);
      GlassForces::group_sum(s, acting, g);
      return s;
    });
    if (g.rank == 0) {
      store_acceleration(p, i, a);
      marks.mark(p.flags[i], i);
    }
  }
};

}  // namespace gs
