// The motion the adaptive dt reads after a step (core/time_step.h): the largest speed over all
// particles, the largest acceleration over those that integrate and the lowest viscosity the next
// step gives them (its VFT law at their temperature: a restart field, so a resumed run measures
// the same), in one parallel_reduce. max and min are exact in any grouping, so every thread count
// (and a resumed run) gives the same bits.
#pragma once

#include <cmath>
#include <cstdint>

#include "core/executor.h"
#include "core/glass_viscosity_vft.h"
#include "core/particle_state.h"
#include "core/step_params.h"
#include "core/time_step.h"

namespace gs {

// Squared speed and acceleration maxima and the ids of the particles that hold them (the lower id
// on a tie, so the pick too is exact in any grouping), and the viscosity minimum.
struct MotionSquares {
  static constexpr double kNoViscosity = 1e300;  // [Pa s] the minimum's identity
  double v2 = 0, a2 = 0;
  int fastest = -1, most_accelerated = -1;  // [-] particle ids; -1: none
  double mu = kNoViscosity;                 // [Pa s]
};

GS_HD GS_INLINE bool holds_max(double a, int id_a, double b, int id_b) {
  return a > b || (a == b && id_b < 0) || (a == b && id_a >= 0 && id_a < id_b);
}

template <typename Real, Executor Exec>
Motion measure_motion(Exec& exec, const ParticleView<Real>& p, const StepParams<Real>& sp) {
  const GlassViscosityVft::Params<Real> vft = sp.particle_terms;
  const bool viscous = GlassViscosityVft::on(vft) && p.temperature != nullptr;
  const MotionSquares m = exec.parallel_reduce(
      "dt auto", p.n, MotionSquares{},
      [=] GS_HD(int i) {
        const double vx = p.vx[i], vy = p.vy[i], vz = p.vz[i];
        const double ax = p.ax[i], ay = p.ay[i], az = p.az[i];
        const bool still = (p.flags[i] & (flag::kFixed | flag::kFrozen)) != 0;
        double mu = MotionSquares::kNoViscosity;
        if (viscous && !still) {
          const auto v = GlassViscosityVft::at(vft, p.temperature[i], material_of(p.flags[i]));
          if (!v.frozen) mu = double(v.mu);
        }
        return MotionSquares{vx * vx + vy * vy + vz * vz, still ? 0.0 : ax * ax + ay * ay + az * az,
                             p.id[i], p.id[i], mu};
      },
      [] GS_HD(MotionSquares a, MotionSquares b) {
        const bool av = holds_max(a.v2, a.fastest, b.v2, b.fastest);
        const bool aa = holds_max(a.a2, a.most_accelerated, b.a2, b.most_accelerated);
        return MotionSquares{av ? a.v2 : b.v2, aa ? a.a2 : b.a2, av ? a.fastest : b.fastest,
                             aa ? a.most_accelerated : b.most_accelerated,
                             a.mu < b.mu ? a.mu : b.mu};
      });
  return {std::sqrt(m.v2), std::sqrt(m.a2), m.fastest, m.most_accelerated,
          m.mu < MotionSquares::kNoViscosity ? m.mu : 0.0};
}

}  // namespace gs
