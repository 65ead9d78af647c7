// What a pair force term (core/force_terms.h) is handed for each pair: the fields of the particle
// and of its neighbour (ForceOperand, the fields named by the terms' kReads) and their distance.
#pragma once

#include "core/gs_hd.h"
#include "core/particle_state.h"

namespace gs {

// The fields a pair term may read of a particle and its neighbour (ForceOperand, kReads). A term
// that reads a field none reads yet adds it here, in ForceOperand and in force_operand (and its
// lane form, core/cpu/lane_passes.h).
namespace read {
enum : unsigned {
  kPressure = 1u,
  kDensity = 2u,
  kViscosity = 4u,
  kVelocity = 8u,
  kColor = 16u,
  kNormal = 32u,  // normal_x/y/z (Akinci 2013)
};
}

// What the pair terms read of one particle (a, or its neighbour b). V: Real, or a vector of lanes.
template <typename V>
struct ForceOperand {
  V pressure{}, density{}, viscosity{}, color{}, vx{}, vy{}, vz{}, nx{}, ny{}, nz{};
};

// The fields `reads` names of particle j.
template <typename Real>
GS_HD GS_INLINE ForceOperand<Real> force_operand(const ParticleView<Real>& p, unsigned reads,
                                                 int j) {
  ForceOperand<Real> o;
  if (reads & read::kPressure) o.pressure = p.pressure[j];
  if (reads & read::kDensity) o.density = p.density[j];
  if (reads & read::kViscosity) o.viscosity = p.viscosity[j];
  if (reads & read::kVelocity) {
    o.vx = p.vx[j];
    o.vy = p.vy[j];
    o.vz = p.vz[j];
  }
  if (reads & read::kColor) o.color = p.color[j];
  if (reads & read::kNormal) {
    o.nx = p.normal_x[j];
    o.ny = p.normal_y[j];
    o.nz = p.normal_z[j];
  }
  return o;
}

// A pair a, b: (dx, dy, dz) = r_a - r_b, r2 = |.|^2, r = sqrt(r2).
template <typename V>
struct PairDistance {
  V dx, dy, dz, r2, r;
};

}  // namespace gs
