// The force terms: the acceleration of every particle that moves (SPEC.md 2.12-2.16, 2.24, 2.39).
// Each term is one struct in its own file (core/pressure_wcsph.h is the model of a pair term,
// core/gravity.h of a per-particle one; docs/adding-a-term.md), holding
//   template <typename Real> struct Params            its per-step constants (POD, to the device)
//   template <typename Real> static Params<Real> make(const SimulationSetup&)         host side
//   GS_HD static bool acts(params, sp, p, i)          whether it acts on particle i this step
//   GS_HD static Vec3<Real> acceleration(params, sp, p, i, sums)   its acceleration of particle i
//   static void add_limits(setup, rho0, max_speed, out)   optional: its explicit-step dt limits
//   static double body_acceleration(setup)            optional: [m/s^2] a bound of its
//                                                     acceleration, for the body-force dt limit
// and a pair term (a sum over the neighbours) also
//   static constexpr int kSums                        how many sums it keeps per particle
//   static constexpr unsigned kReads                  the ForceOperand fields it reads (read::)
//   GS_HD static void add(sums, params, sp, a, b, d, keep)   adds neighbour b of particle a
// The terms are registered by their lines in the lists at the end; nothing else names them. The
// force pass (core/force_pass.h) walks the neighbours once for every pair term of a list (one
// sqrt per pair), each term keeping its own sums, and adds the terms' accelerations in list order.
#pragma once

#include <string>
#include <type_traits>
#include <vector>

#include "core/force_pair.h"
#include "core/gravity.h"
#include "core/gs_hd.h"
#include "core/neighbor_groups.h"
#include "core/particle_state.h"
#include "core/pressure_wcsph.h"
#include "core/simulation.h"
#include "core/stability_limits.h"
#include "core/surface_tension_akinci2013.h"
#include "core/surface_tension_morris2000.h"
#include "core/term_list.h"
#include "core/tweezers_constriction.h"
#include "core/vec3.h"
#include "core/viscosity_muller2003.h"

namespace gs {

// The sums one pair term keeps for one particle (none for a per-particle term).
template <typename Term>
constexpr bool is_pair_term() {
  return requires {
    Term::kSums;
  };
}
template <typename Term>
constexpr int sums_of_term() {
  if constexpr (is_pair_term<Term>())
    return Term::kSums;
  else
    return 1;  // unused
}
template <typename Term, typename V>
struct PairSums {
  V s[sums_of_term<Term>()]{};
};

template <typename... Terms>
struct ForceList {
  // Every term's Params, one base each (core/term_list.h): StepParams holds one of these.
  template <typename Real>
  using Params = TermParams<Real, Terms...>;
  template <typename Real>
  static Params<Real> make(const SimulationSetup& s) {
    return Params<Real>::make(s);
  }

  // Every pair term's sums for one particle.
  template <typename V>
  struct Sums : PairSums<Terms, V>... {};

  // Bit k set: term k of the list acts on particle i (it depends on that particle alone).
  template <typename Real, typename SP>
  GS_HD static unsigned acting(const Params<Real>& q, const SP& sp, const ParticleView<Real>& p,
                               int i) {
    unsigned bits = 0, bit = 1;
    ((bits |= Terms::acts(q, sp, p, i) ? bit : 0u, bit <<= 1), ...);
    return bits;
  }

  // The bit of term T in an `acting` mask.
  template <typename T>
  GS_HD static constexpr unsigned bit_of() {
    unsigned found = 0, bit = 1;
    ((found |= std::is_same_v<T, Terms> ? bit : 0u, bit <<= 1), ...);
    return found;
  }
  // The ForceOperand fields the pair terms among `acting` read.
  GS_HD static unsigned reads(unsigned acting) {
    unsigned r = 0, bit = 1;
    ((r |= (acting & bit) ? reads_of<Terms>() : 0u, bit <<= 1), ...);
    return r;
  }

  // Adds neighbour b of particle a (distance d) to the sums of the pair terms among `acting`, where
  // `keep` (true, or a lane mask) holds.
  template <typename Real, typename SP, typename V, typename Keep>
  GS_HD static void add(Sums<V>& s, unsigned acting, const Params<Real>& q, const SP& sp,
                        const ForceOperand<V>& a, const ForceOperand<V>& b,
                        const PairDistance<V>& d, Keep keep) {
    unsigned bit = 1;
    ((add_term<Terms>(s, acting & bit, q, sp, a, b, d, keep), bit <<= 1), ...);
  }

  // The group's total of every lane's sums, for the pair terms among `acting`
  // (core/neighbor_groups.h; all lanes of the group take part).
  template <typename Real, LaneGroup G>
  GS_HD static void group_sum(Sums<Real>& s, unsigned acting, G g) {
    unsigned bit = 1;
    ((group_sum_term<Terms>(s, acting & bit, g), bit <<= 1), ...);
  }

  // The sums of lane l of a vector of lanes. Host only.
  template <typename Real, typename V>
  static Sums<Real> lane(const Sums<V>& v, int l) {
    Sums<Real> s;
    (lane_term<Terms>(s, v, l), ...);
    return s;
  }

  // The acceleration of particle i by the terms among `acting`, added in list order (the first
  // one's value, then a + each next), from the pair sums s.
  template <typename Real, typename SP>
  GS_HD static Vec3<Real> acceleration(unsigned acting, const Params<Real>& q, const SP& sp,
                                       const ParticleView<Real>& p, int i, const Sums<Real>& s) {
    Vec3<Real> a;
    bool first = true;
    unsigned bit = 1;
    auto add_one = [&](bool on, const Vec3<Real>& t) {
      if (!on) return;
      a = first ? t : a + t;
      first = false;
    };
    ((acting & bit ? add_one(true, Terms::acceleration(q, sp, p, i, sums_of<Terms>(s))) : void(),
      bit <<= 1),
     ...);
    return a;
  }

  // The terms' dt limits, in list order, and the sum of their body accelerations. Host only.
  static void add_limits(const SimulationSetup& s, double rho0, double max_speed,
                         std::vector<StabilityLimit>& out) {
    (limits_of<Terms>(s, rho0, max_speed, out), ...);
  }
  static double body_acceleration(const SimulationSetup& s) {
    double a = 0;
    ((a += body_acceleration_of<Terms>(s)), ...);
    return a;
  }

 private:
  template <typename Term>
  static constexpr unsigned reads_of() {
    if constexpr (is_pair_term<Term>())
      return Term::kReads;
    else
      return 0u;
  }
  template <typename Term, typename V>
  GS_HD static const V* sums_of(const Sums<V>& s) {
    return static_cast<const PairSums<Term, V>&>(s).s;
  }
  template <typename Term, typename Real, typename SP, typename V, typename Keep>
  GS_HD static void add_term(Sums<V>& s, unsigned on, const Params<Real>& q, const SP& sp,
                             const ForceOperand<V>& a, const ForceOperand<V>& b,
                             const PairDistance<V>& d, Keep keep) {
    if constexpr (is_pair_term<Term>())
      if (on) Term::add(static_cast<PairSums<Term, V>&>(s).s, q, sp, a, b, d, keep);
  }
  template <typename Term, typename Real, LaneGroup G>
  GS_HD static void group_sum_term(Sums<Real>& s, unsigned on, G g) {
    if constexpr (is_pair_term<Term>())
      if (on)
        for (Real& v : static_cast<PairSums<Term, Real>&>(s).s) v = g.sum(v);
  }
  template <typename Term, typename Real, typename V>
  static void lane_term(Sums<Real>& s, const Sums<V>& v, int l) {
    if constexpr (is_pair_term<Term>())
      for (int k = 0; k < Term::kSums; ++k)
        static_cast<PairSums<Term, Real>&>(s).s[k] =
            static_cast<const PairSums<Term, V>&>(v).s[k][l];
  }
  template <typename Term>
  static void limits_of(const SimulationSetup& s, double rho0, double max_speed,
                        std::vector<StabilityLimit>& out) {
    if constexpr (requires { Term::add_limits(s, rho0, max_speed, out); })
      Term::add_limits(s, rho0, max_speed, out);
  }
  template <typename Term>
  static double body_acceleration_of(const SimulationSetup& s) {
    if constexpr (requires { Term::body_acceleration(s); })
      return Term::body_acceleration(s);
    else
      return 0;
  }
};

// The registries, one line per term, added up in this order.
// The glass and gravity: what moves a free particle and pushes on a tweezers' grip.
// clang-format off
using GlassForces = ForceList<
    Gravity
  , PressureWcsph
  , ViscosityMuller2003
  , SurfaceTensionMorris2000
  , SurfaceTensionAkinci2013
>;
// The tools: all that acts on a gripped particle, added to the glass forces of the others.
using ToolForces = ForceList<
    TweezersAttraction
>;
// clang-format on

}  // namespace gs
