// The force pass of the step recipe (core/step.h): (2.14, 2.16, 2.25, 2.39, gravity), the
// acceleration of every particle that moves. One loop over the neighbours for all three pair forces
// (one sqrt per pair); each term keeps its own sum, so the result equals that of the per-term
// functions bit for bit. An executor that offers SIMD lanes (Exec::Lanes, the CPU) runs the same
// pair functions on a vector of consecutive particles: each lane sums its own neighbours in list
// order and rounds exactly as the scalar loop does, so the results stay bit-identical.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/executor.h"
#include "core/gravity.h"
#include "core/neighbor_grid.h"
#include "core/neighbor_groups.h"
#include "core/neighbor_lanes.h"
#include "core/particle_state.h"
#include "core/pressure_wcsph.h"
#include "core/step_params.h"
#include "core/surface_particles.h"
#include "core/surface_tension_morris2000.h"
#include "core/tweezers_constriction.h"
#include "core/viscosity_muller2003.h"

namespace gs {

// Pair sums of one particle, before the factors m / rho_i. V: Real, or a vector of lanes.
template <typename V>
struct ForceSums {
  Vec3<V> ap;       // (2.14) sum_j -s_p (r_i - r_j)
  Vec3<V> av;       // (2.16) sum_j s_v (v_j - v_i)
  ColorSums<V> cs;  // (2.22, 2.23)
};

// What the pair terms read of one particle (i or its neighbour j).
template <typename V>
struct ForceOperand {
  V pressure{}, density{}, viscosity{}, color{}, vx{}, vy{}, vz{};
};

template <typename Real>
GS_HD GS_INLINE ForceOperand<Real> force_operand(const ParticleView<Real>& p, bool visc, bool color,
                                                 int j) {
  ForceOperand<Real> o;
  o.pressure = p.pressure[j];
  o.density = p.density[j];
  if (visc) {
    o.viscosity = p.viscosity[j];
    o.vx = p.vx[j];
    o.vy = p.vy[j];
    o.vz = p.vz[j];
  }
  if (color) o.color = p.color[j];
  return o;
}

// Adds neighbour b of particle a at (dx, dy, dz) = r_a - r_b, r2 = |.|^2, r = sqrt(r2), where
// `keep` (true, or a lane mask) holds.
template <typename Real, typename V, typename Keep>
GS_HD GS_INLINE void force_pair_add(ForceSums<V>& f, const StepParams<Real>& sp, bool surface,
                                    Keep keep, const ForceOperand<V>& a, const ForceOperand<V>& b,
                                    V dx, V dy, V dz, V r2, V r) {
  const V s = pressure_pair(sp, a.pressure, b.pressure, b.density, r);
  f.ap.x = keep ? f.ap.x - s * dx : f.ap.x;
  f.ap.y = keep ? f.ap.y - s * dy : f.ap.y;
  f.ap.z = keep ? f.ap.z - s * dz : f.ap.z;
  if (explicit_viscosity(sp)) {
    const V sv = viscosity_pair(sp, a.viscosity, b.viscosity, b.density, r);
    f.av.x = keep ? f.av.x + sv * (b.vx - a.vx) : f.av.x;
    f.av.y = keep ? f.av.y + sv * (b.vy - a.vy) : f.av.y;
    f.av.z = keep ? f.av.z + sv * (b.vz - a.vz) : f.av.z;
  }
  if (surface) color_sums_add(f.cs, sp, keep, a.color, b.color, b.density, dx, dy, dz, r2);
}

// Pair sums of particle i over its neighbours: all of them, or the share of lane g.rank of a group
// (core/neighbor_groups.h; group_sum then adds up the lanes).
template <typename Real>
GS_HD GS_INLINE ForceSums<Real> force_sums(const ParticleView<Real>& p,
                                           const NeighborView<Real>& nb, const StepParams<Real>& sp,
                                           bool surface, int i, LaneGroup g = {}) {
  const ForceOperand<Real> a = force_operand(p, explicit_viscosity(sp), surface, i);
  ForceSums<Real> f;
  for_each_neighbor_group(nb, p, i, g, [&](int j, Real dx, Real dy, Real dz, Real r2) {
    force_pair_add(f, sp, surface, true, a, force_operand(p, explicit_viscosity(sp), surface, j),
                   dx, dy, dz, r2, std::sqrt(r2));
  });
  return f;
}

// The group's total of every lane's sums (those the terms that are on use).
template <typename Real>
GS_HD GS_INLINE ForceSums<Real> group_sum(LaneGroup g, ForceSums<Real> f, bool visc, bool surface) {
  f.ap = {g.sum(f.ap.x), g.sum(f.ap.y), g.sum(f.ap.z)};
  if (visc) f.av = {g.sum(f.av.x), g.sum(f.av.y), g.sum(f.av.z)};
  if (surface) {
    f.cs.n = {g.sum(f.cs.n.x), g.sum(f.cs.n.y), g.sum(f.cs.n.z)};
    f.cs.lap = g.sum(f.cs.lap);
  }
  return f;
}

// Acceleration of particle i by the glass around it and gravity (pressure, viscosity, surface
// tension), without the tools; sums(surface) gives its pair sums.
template <typename Real, typename Sums>
GS_HD GS_INLINE Vec3<Real> glass_acceleration(const ParticleView<Real>& p,
                                              const StepParams<Real>& sp, int i, Sums&& sums) {
  const Real rhoi = p.density[i];
  const bool surface = sp.surface_tension && is_surface_particle(sp, rhoi);
  const ForceSums<Real> s = sums(surface);
  const Real m_rho = sp.mass / rhoi;
  Vec3<Real> a = gravity_acceleration(sp) + s.ap * m_rho;
  if (explicit_viscosity(sp)) a += s.av * m_rho;
  if (surface) a += surface_tension_from_sums(s.cs, sp, rhoi);
  return a;
}

// Acceleration of particle i; sums(surface) gives its pair sums and is called only for a particle
// that moves freely.
template <typename Real, typename Sums>
GS_HD GS_INLINE Vec3<Real> particle_acceleration(const ParticleView<Real>& p,
                                                 const StepParams<Real>& sp, int i, Sums&& sums) {
  const std::uint32_t f = p.flags[i];
  // Held by the tweezers: only the pull toward S acts besides following M.
  if (f & flag::kGripped) return tweezers_attraction(p, sp, i);
  if (f & (flag::kFixed | flag::kFrozen)) return {};
  Vec3<Real> a = glass_acceleration(p, sp, i, sums);
  if (sp.tweezers) a += tweezers_attraction(p, sp, i);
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
  const bool visc = explicit_viscosity(sp);
  bool surface = false;
  for (int l = 0; l < W; ++l)
    surface = surface || (sp.surface_tension && is_surface_particle(sp, p.density[b.slot[l]]));
  ForceOperand<V> a;
  a.pressure = gather<V, W>(p.pressure, b.slot);
  if (visc) {
    a.viscosity = gather<V, W>(p.viscosity, b.slot);
    a.vx = gather<V, W>(p.vx, b.slot);
    a.vy = gather<V, W>(p.vy, b.slot);
    a.vz = gather<V, W>(p.vz, b.slot);
  }
  if (surface) a.color = gather<V, W>(p.color, b.slot);
  ForceSums<V> f;
  for_each_neighbor_record_lanes<L>(
      nb, p, records, b,
      [&](const int* j, auto keep, const V* rec, V dx, V dy, V dz, V r2)
          __attribute__((always_inline)) {
            ForceOperand<V> o;
            o.pressure = rec[record::kPressure];
            o.density = rec[record::kDensity];
            if (visc) {
              o.viscosity = gather<V, W>(p.viscosity, j);
              o.vx = rec[record::kVx];
              o.vy = rec[record::kVy];
              o.vz = rec[record::kVz];
            }
            if (surface) o.color = gather<V, W>(p.color, j);
            V r;
            for (int l = 0; l < W; ++l) r[l] = std::sqrt(r2[l]);
            force_pair_add(f, sp, surface, keep, a, o, dx, dy, dz, r2, r);
          });
  for (int l = 0; l < b.lanes; ++l) {
    const int i = b.slot[l];
    store_acceleration(p, i, particle_acceleration(p, sp, i, [&](bool surface_i) {
                         if (nb.count[i] >= nb.capacity) return force_sums(p, nb, sp, surface_i, i);
                         ForceSums<Real> s;
                         s.ap = {f.ap.x[l], f.ap.y[l], f.ap.z[l]};
                         s.av = {f.av.x[l], f.av.y[l], f.av.z[l]};
                         s.cs.n = {f.cs.n.x[l], f.cs.n.y[l], f.cs.n.z[l]};
                         s.cs.lap = f.cs.lap[l];
                         return s;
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
      const Vec3<Real> a = particle_acceleration(p, sp, i, [&](bool surface) {
        return group_sum(g, force_sums(p, nb, sp, surface, i, g), explicit_viscosity(sp), surface);
      });
      if (g.rank == 0) store_acceleration(p, i, a);
    });
  }
}

}  // namespace gs
