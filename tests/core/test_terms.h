// One term alone, summed by its own functions, for the tests of that term (the step sums all terms
// of a list in one loop with the same functions, core/force_pass.h).
#pragma once

#include <cmath>

#include "core/force_terms.h"
#include "core/heat_conduction_oda.h"
#include "core/neighbor_grid.h"
#include "core/step_params.h"

namespace gs::test {

// The acceleration of particle i by the glass pair force term Term alone.
template <typename Term, typename Real>
Vec3<Real> pair_term_acceleration(const NeighborView<Real>& nb, const ParticleView<Real>& p,
                                  const StepParams<Real>& sp, int i) {
  const auto& q = sp.glass_forces;
  const ForceOperand<Real> a = force_operand(p, Term::kReads, i);
  Real s[Term::kSums] = {};
  for_each_neighbor(nb, p, i, [&](int j, Real dx, Real dy, Real dz, Real r2) {
    Term::add(s, q, sp, a, force_operand(p, Term::kReads, j),
              PairDistance<Real>{dx, dy, dz, r2, std::sqrt(r2)}, true);
  });
  return Term::acceleration(q, sp, p, i, s);
}

// (2.18) the conduction's temperature change of particle i over one step [degC].
template <typename Real>
Real conduction_change(const NeighborView<Real>& nb, const ParticleView<Real>& p,
                       const StepParams<Real>& sp, int i) {
  const Real ti = p.temperature[i];
  Real sum = 0;
  for_each_neighbor(nb, p, i, [&](int j, Real, Real, Real, Real r2) {
    sum += HeatConductionOda::pair(ti, p.temperature[j], poly6(sp.kernel, r2));
  });
  return sp.conduction[material_of(p.flags[i])].conduction * sum;
}

}  // namespace gs::test
