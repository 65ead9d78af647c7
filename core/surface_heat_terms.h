// The surface heat terms: the temperature changes a surface particle gets per step from outside
// the body (SPEC.md 2.19, 2.20). Each term is one struct in its own file (core/air_cooling.h is
// the model; docs/adding-a-term.md), holding
//   template <typename Real> struct Params             its per-step constants (POD, to the device)
//   static Params<Real> make(const SimulationSetup&)   host side, from the scenario
//   static double per_step_fraction(setup)            the linearised fraction of the difference it
//                                                      removes per step (explicit: stable <= 1)
//   static const char* knob(bool si), kName            for the stability message
//   GS_HD static Real add(sum, params, sp, x, y, z, t) sum plus its change of a surface particle
// and is registered by its line in the list below; nothing else names it.
#pragma once

#include <string>

#include "core/air_cooling.h"
#include "core/burner_heating.h"
#include "core/gs_hd.h"
#include "core/radiation_stefan_boltzmann.h"
#include "core/simulation.h"
#include "core/term_list.h"

namespace gs {

template <typename... Terms>
struct SurfaceHeatList {
  // Every term's Params, one base each (core/term_list.h): StepParams holds one of these.
  template <typename Real>
  using Params = TermParams<Real, Terms...>;
  template <typename Real>
  static Params<Real> make(const SimulationSetup& s) {
    return Params<Real>::make(s);
  }

  // The sum of the terms' changes for a surface particle at (x, y, z), temperature t, in list
  // order.
  template <typename Real, typename SP>
  GS_HD static Real change(const Params<Real>& q, const SP& sp, Real x, Real y, Real z, Real t) {
    Real sum = 0;
    ((sum = Terms::add(sum, static_cast<const typename Terms::template Params<Real>&>(q), sp, x, y,
                       z, t)),
     ...);
    return sum;
  }

  // The terms that act (a fraction above 0 or always on): their summed fraction, names joined by
  // " + " and knobs by ", ".
  struct Fraction {
    double total = 0;
    std::string names, knobs;
  };
  static Fraction per_step_fraction(const SimulationSetup& s) {
    const bool si = s.physics.heat_model == HeatModel::kSi;
    Fraction f;
    auto add = [&](double v, const char* name, const char* knob, bool optional) {
      if (optional && !(v > 0)) return;
      f.total += v;
      f.names += (f.names.empty() ? "" : " + ") + std::string(name);
      f.knobs += (f.knobs.empty() ? "" : ", ") + std::string(knob);
    };
    (add(Terms::per_step_fraction(s), Terms::kName, Terms::knob(si), optional<Terms>()), ...);
    return f;
  }

 private:
  // A term that says kOptional = true is left out of the message while it is off.
  template <typename Term>
  static constexpr bool optional() {
    if constexpr (requires { Term::kOptional; })
      return Term::kOptional;
    else
      return false;
  }
};

// The registry: one line per term, added up in this order.
// clang-format off
using SurfaceHeatTerms = SurfaceHeatList<
    AirCooling
  , BurnerHeating
  , RadiationStefanBoltzmann
>;
// clang-format on

}  // namespace gs
