// Host only: the neighbour passes in the form of the CPU's SIMD lanes (LaneExecutor,
// core/executor.h; core/cpu/openmp_executor.h): blocks of L::width consecutive particles, one per
// lane, over the same pair functions as the passes' own loops (core/neighbor_passes.h,
// core/force_pass.h), each lane summing its neighbours in list order: the same bits. The density
// pass also copies the fields the later passes read of every neighbour into records
// (core/cpu/neighbor_lanes.h), handed to them as LaneRecords: the recipe's order, density ->
// colour -> forces, is then in its types, and the force pass checks (check_records) that no pass
// in between changed a recorded field.
#pragma once

#include <cmath>
#include <cstddef>

#include "core/cpu/neighbor_lanes.h"
#include "core/executor.h"
#include "core/force_pass.h"
#include "core/neighbor_passes.h"

namespace gs {

// The density pass's copy of the recorded fields of every particle (kRecordFields each).
template <typename Real>
struct LaneRecords {
  const Real* data = nullptr;
};

// With lanes: the lists of a block, then its densities one particle per lane, then the records of
// its particles (write_record) for the colour and force passes.
template <typename Exec, typename Real>
LaneRecords<Real> run_lanes(Exec& exec, const char* label, const DensityPass<Real>& pass,
                            NoRecords) {
  const ParticleView<Real> p = pass.p;
  const NeighborView<Real> nb = pass.nb;
  const StepParams<Real> sp = pass.sp;
  using L = typename Exec::template Lanes<Real>;
  using V = typename L::value;
  Real* const records = exec.template lane_scratch<Real>(std::size_t(kRecordFields) * p.n);
  exec.parallel_for_blocks(label, p.n, L::width, [=](int i0) {
    build_neighbor_lists_lanes<Real, L>(nb, p, i0, i0 + L::width < p.n ? i0 + L::width : p.n);
    const LaneBlock<L::width> b = lane_block<L::width>(nb, p.n, i0);
    V sum{};
    for_each_neighbor_lanes<Real, V, typename L::mask>(
        nb, p, b, [&](const int*, auto keep, V, V, V, V r2) __attribute__((always_inline)) {
          sum = keep ? sum + poly6(sp.kernel, r2) : sum;
        });
    for (int l = 0; l < b.lanes; ++l) {
      const int i = b.slot[l];
      set_density(p, sp, i, b.count[l] ? sp.mass * sum[l] : density_sph(nb, p, sp, i));
      write_record(p, records, i);
    }
  });
  return {records};
}

template <typename Exec, typename Real>
LaneRecords<Real> run_lanes(Exec& exec, const char* label, const ColorTemperaturePass<Real>& pass,
                            LaneRecords<Real> rec) {
  const ParticleView<Real> p = pass.p, after = pass.after;
  const NeighborView<Real> nb = pass.nb;
  const StepParams<Real> sp = pass.sp;
  const bool color = SurfaceTensionMorris2000::on(sp.glass_forces), heat = sp.heat;
  const bool tools = pass.tools;
  const Real* const records = rec.data;
  using L = typename Exec::template Lanes<Real>;
  using V = typename L::value;
  constexpr int W = L::width;
  exec.parallel_for_blocks(label, p.n, W, [=](int i0) {
    const LaneBlock<W> b = lane_block<W>(nb, p.n, i0);
    const V t = heat ? lanes_of<V, W>(p.temperature, b.slot) : V{};
    V csum{}, tsum{};
    SurfaceSums<V> ss;
    for_each_neighbor_record_lanes<L>(
        nb, p, records, b,
        [&](const int* j, auto keep, const V* f, V dx, V dy, V dz, V r2)
            __attribute__((always_inline)) {
              const V w = poly6(sp.kernel, r2);
              if (color)
                csum = keep ? csum + SurfaceTensionMorris2000::color_pair(w, f[record::kDensity])
                            : csum;
              if (heat)
                tsum = keep ? tsum + HeatConductionOda::pair(t, lanes_of<V, W>(p.temperature, j), w)
                            : tsum;
              surface_sums_add(ss, sp, keep, w, f[record::kDensity], dx, dy, dz, r2);
            });
    for (int l = 0; l < b.lanes; ++l) {
      const int i = b.slot[l];
      const SurfaceSums<Real> si{{ss.offset.x[l], ss.offset.y[l], ss.offset.z[l]},
                                 {ss.normal.x[l], ss.normal.y[l], ss.normal.z[l]}};
      if (b.count[l])
        set_color_temperature(p, sp, i, t[l], csum[l], tsum[l], si);
      else
        color_temperature_alone(nb, p, sp, i);
      if (tools) particle_terms(after, sp, i);
    }
  });
  return rec;
}

// Host only: the particles of block b, one per lane of L (the executor's Lanes<Real>), reading the
// neighbours' records (write_record, by the step's density pass) for the fields they hold; a
// particle whose list overflowed is done alone by the grid scan.
template <typename Real, typename L, int W = L::width>
void force_lanes(const ParticleView<Real>& p, const NeighborView<Real>& nb, const Real* records,
                 const StepParams<Real>& sp, const RigidMarks& marks, const LaneBlock<W>& b) {
  using V = typename L::value;
  check_records(p, records, b);
  // The terms that act on some lane's particle that takes the glass forces: a gripped, held or
  // frozen one uses no glass sums here (particle_acceleration; the rigid pieces' pass sets the
  // frozen ones'), and a block of only such particles walks no neighbours.
  unsigned acting = 0;
  for (int l = 0; l < W; ++l)
    if (takes_glass_forces(p.flags[b.slot[l]]))
      acting |= GlassForces::acting(sp.glass_forces, sp, p, b.slot[l]);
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
  if (reads & read::kNormal) {
    a.nx = lanes_of<V, W>(p.normal_x, b.slot);
    a.ny = lanes_of<V, W>(p.normal_y, b.slot);
    a.nz = lanes_of<V, W>(p.normal_z, b.slot);
  }
  GlassSums<V> s;
  if (acting)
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
              if (reads & read::kNormal) {
                o.nx = lanes_of<V, W>(p.normal_x, j);
                o.ny = lanes_of<V, W>(p.normal_y, j);
                o.nz = lanes_of<V, W>(p.normal_z, j);
              }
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
    marks.mark(p.flags[i], i);
  }
}

template <typename Exec, typename Real>
LaneRecords<Real> run_lanes(Exec& exec, const char* label, const ForcePass<Real>& pass,
                            LaneRecords<Real> rec) {
  using L = typename Exec::template Lanes<Real>;
  const ParticleView<Real> p = pass.p;
  const NeighborView<Real> nb = pass.nb;
  const StepParams<Real> sp = pass.sp;
  const RigidMarks marks = pass.marks;
  const Real* const records = rec.data;
  exec.parallel_for_blocks(label, p.n, L::width, [=](int i0) {
    force_lanes<Real, L>(p, nb, records, sp, marks, lane_block<L::width>(nb, p.n, i0));
  });
  return rec;
}

}  // namespace gs
