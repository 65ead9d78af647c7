// The force pass of the step recipe (core/step.h): the acceleration of every particle that moves,
// from the force terms (core/force_terms.h). One loop over the neighbours for all pair terms (one
// sqrt per pair); each term keeps its own sums, so the result equals that of one loop per term
// bit for bit. An executor that offers SIMD lanes (Exec::Lanes, the CPU) runs the same pair
// functions on a vector of consecutive particles: each lane sums its own neighbours in list order
// and rounds exactly as the scalar loop does, so the results stay bit-identical.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/executor.h"
#include "core/force_terms.h"
#include "core/neighbor_grid.h"
#include "core/neighbor_groups.h"
#include "core/neighbor_lanes.h"
#include "core/particle_state.h"
#include "core/step_params.h"

namespace gs {

template <typename V>
using GlassSums = GlassForces::Sums<V>;

// Pair sums of particle i over its neighbours for the glass force terms among `acting`: all of
// them, or the share of lane g.rank of a group (core/neighbor_groups.h; GlassForces::group_sum
// then adds up the lanes).
template <typename Real>
GS_HD GS_INLINE GlassSums<Real> glass_sums(const ParticleView<Real>& p,
                                           const NeighborView<Real>& nb, const StepParams<Real>& sp,
                                           unsigned acting, int i, LaneGroup g = {}) {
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

// Acceleration of particle i; sums(acting) gives its pair sums and is called only for a particle
// that moves freely.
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

// Host only: the particles of block b, one per lane of L (the executor's Lanes<Real>), reading the
// neighbours' records (write_record, by the step's density pass) for the fields they hold; a
// particle whose list overflowed is done alone by the grid scan.
template <typename Real, typename L, int W = L::width>
void force_lanes(const ParticleView<Real>& p, const NeighborView<Real>& nb, const Real* records,
                 const StepParams<Real>& sp, const LaneBlock<W>& b) {
  using V = typename L::value;
  check_records(p, records, b);
  unsigned acting = 0;  // the terms that act on some lane's particle
  for (int l = 0; l < W; ++l) acting |= GlassForces::acting(sp.glass_forces, sp, p, b.slot[l]);
  const unsigned reads = GlassForces::reads(acting);
  ForceOperand<V> a;
  if (reads & read::kPressure) a.pressure = lanes_of<V, W>(p.pressure, b.slot);
  if (reads & read::kDensity) a.density = lanes_of<V, W>(p.density, b.slot);
  if (reads & read::kViscosity) a.viscosity = lanes_of<V, W>(p.viscosity, b.slot);
  if (reads & read::kVelocity) {
    a.vx = lanes_of<V, W>(p.vx, b.slot);
    a.vy = lanes_of<V, W>(p.vy, b.slot);
    a.vz = lanes_of<V, W>(p.vz, b.slot);
  }
  if (reads & read::kColor) a.color = lanes_of<V, W>(p.color, b.slot);
  GlassSums<V> s;
  for_each_neighbor_record_lanes<L>(
      nb, p, records, b,
      [&](const int* j, auto keep, const V* rec, V dx, V dy, V dz, V r2)
          __attribute__((always_inline)) {
            // The recorded fields from the records, the others loaded (lanes_of).
            ForceOperand<V> o;
            o.pressure = rec[record::kPressure];
            o.density = rec[record::kDensity];
            o.vx = rec[record::kVx];
            o.vy = rec[record::kVy];
            o.vz = rec[record::kVz];
            if (reads & read::kViscosity) o.viscosity = lanes_of<V, W>(p.viscosity, j);
            if (reads & read::kColor) o.color = lanes_of<V, W>(p.color, j);
            V r;
            for (int l = 0; l < W; ++l) r[l] = std::sqrt(r2[l]);
            GlassForces::add(s, acting, sp.glass_forces, sp, a, o,
                             PairDistance<V>{dx, dy, dz, r2, r}, keep);
          });
  for (int l = 0; l < b.lanes; ++l) {
    const int i = b.slot[l];
    store_acceleration(p, i, particle_acceleration(p, sp, i, [&](unsigned acting_i) {
                         if (nb.count[i] >= nb.capacity) return glass_sums(p, nb, sp, acting_i, i);
                         return GlassForces::lane<Real>(s, l);
                       }));
  }
}

template <typename Real, Executor Exec>
void force_pass(Exec& exec, const ParticleView<Real>& p, const NeighborView<Real>& nb,
                const StepParams<Real>& sp) {
  if constexpr (kHasLanes<Real, Exec>) {
    static_assert(LaneExecutor<Exec, Real>, "an executor with Lanes<Real> must offer all of them");
    using L = typename Exec::template Lanes<Real>;
    const Real* const records = exec.template lane_scratch<Real>(std::size_t(kRecordFields) * p.n);
    exec.parallel_for_blocks("forces", p.n, L::width, [=](int i0) {
      force_lanes<Real, L>(p, nb, records, sp, lane_block<L::width>(nb, p.n, i0));
    });
  } else {
    parallel_for_groups(exec, "forces", p.n, [=] GS_HD(int i, LaneGroup g) {
      // Whether and which sums a particle needs depends on it alone: a group takes one branch.
      const Vec3<Real> a = particle_acceleration(p, sp, i, [&](unsigned acting) {
        GlassSums<Real> s = glass_sums(p, nb, sp, acting, i, g);
        GlassForces::group_sum(s, acting, g);
        return s;
      });
      if (g.rank == 0) store_acceleration(p, i, a);
    });
  }
}

}  // namespace gs
