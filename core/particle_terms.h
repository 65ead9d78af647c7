// The per-particle terms: what a step sets of each particle from its own state alone, after its
// new temperature and before the forces (SPEC.md 2.17, 2.6). Each term is one struct in its own
// file (core/glass_viscosity_vft.h is the model; docs/adding-a-term.md), holding
//   template <typename Real> struct Params             its per-step constants (POD, to the device)
//   template <typename Real> static Params<Real> make(const SimulationSetup&)          host side
//   GS_HD static bool on(params)                        whether it acts this run
//   GS_HD static void apply(params, sp, p, i)           sets its fields of particle i
// and is registered by its line in the list below; nothing else names it.
#pragma once

#include "core/glass_viscosity_vft.h"
#include "core/gs_hd.h"
#include "core/particle_state.h"
#include "core/simulation.h"
#include "core/term_list.h"
#include "core/tweezers_constriction.h"

namespace gs {

template <typename... Terms>
struct ParticleList {
  // Every term's Params, one base each (core/term_list.h): StepParams holds one of these.
  template <typename Real>
  using Params = TermParams<Real, Terms...>;
  template <typename Real>
  static Params<Real> make(const SimulationSetup& s) {
    return Params<Real>::make(s);
  }

  // Whether any term acts this run.
  template <typename Real>
  GS_HD static bool any(const Params<Real>& q) {
    return (Terms::on(q) || ...);
  }

  // Every term that is on, in list order, on particle i.
  template <typename Real, typename SP>
  GS_HD static void apply(const Params<Real>& q, const SP& sp, const ParticleView<Real>& p, int i) {
    ((Terms::on(q) ? Terms::apply(q, sp, p, i) : void()), ...);
  }
};

// The registry: one line per term, applied in this order.
// clang-format off
using ParticleTerms = ParticleList<
    GlassViscosityVft
  , TweezersGrip
>;
// clang-format on

}  // namespace gs
