// What every list of terms (core/force_terms.h, core/particle_terms.h, core/surface_heat_terms.h)
// holds: one Params with every term's Params as a base (so a term's function is handed its own),
// made from the scenario term by term.
#pragma once

#include "core/simulation.h"

namespace gs {

template <typename Real, typename... Terms>
struct TermParams : Terms::template Params<Real>... {
  static TermParams make(const SimulationSetup& s) {
    TermParams q;
    ((static_cast<typename Terms::template Params<Real>&>(q) = Terms::template make<Real>(s)), ...);
    return q;
  }
};

}  // namespace gs
