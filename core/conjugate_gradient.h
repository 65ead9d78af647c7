// Preconditioned conjugate gradients (Hestenes and Stiefel 1952; the preconditioned form of Saad,
// "Iterative Methods for Sparse Linear Systems", 2nd ed., algorithm 9.1) on vectors of one Vec3 per
// particle, in double, matrix-free: the caller supplies A as apply(in, out) and the preconditioner
// as a per-particle function. A must be symmetric positive definite in the plain inner product (the
// mass-weighted one, when every particle has the same mass). The loops run on the executor; the dot
// products are its reductions, so the CPU's iterates are the same bits for any thread count. The
// scalars (alpha, beta, the stopping test) live where the passes run (CgScalars, core/executor.h's
// reduce_into and iterate): on a GPU no value goes to the host inside the loop, which runs as
// chunks of iterations in CUDA graphs, or inside one kernel (GS_HD: the loop runs on a device
// executor there, core/cuda/persistent_executor.h).
#pragma once

#include <cmath>

#include "core/executor.h"
#include "core/gs_hd.h"
#include "core/vec3.h"

namespace gs {

struct CgSettings {
  double tolerance = 1e-6;   // [-] stop at |b - A x| <= tolerance * scale (the caller's scale)
  int max_iterations = 100;  // [-] at most this many iterations
};

struct CgResult {
  int iterations = 0;      // iterations done
  double residual = 0;     // [-] |r| / scale of the recursively updated residual r
  bool converged = false;  // residual <= tolerance within max_iterations
};

// The vectors of one solve, n entries each: x holds the initial guess and receives the solution.
struct CgVectors {
  Vec3Field<double> x, b, r, z, d, q;
};

// The scalars of one solve, in the executor's memory (the device's on a GPU). The caller sets ss
// before the solve; the solve leaves the rest.
struct CgScalars {
  LoopFlag loop;          // done: stopped (converged, at the cap, or A not positive definite on
                          // d); count: iterations done
  double ss = 0;          // [-] scale^2 of the stopping test (0 on entry: |b|^2)
  double threshold = 0;   // [-] tolerance^2 ss
  double rr = 0, rz = 0;  // [-] r . r and r . z of the current residual
  double alpha = 0, beta = 0;
  GS_HD bool converged() const { return ss == 0 || rr <= threshold; }
};

// The result on the host, from the scalars after the solve.
inline CgResult cg_result(const CgScalars& s) {
  CgResult result;
  result.iterations = s.loop.count;
  result.converged = s.converged();
  result.residual = s.ss > 0 ? std::sqrt(s.rr / s.ss) : 0;
  return result;
}

// The coarse step before every preconditioner pass of a two-level preconditioner (a coarse
// level's restriction and solve of the residual r; no-ops once gate->done), and fused() the part
// of it that runs inside CG's own passes (add_residual(i, r_i) where the residual is updated,
// clear(i) in the preconditioner pass; GS_HD); NoCoarse: none, and each iteration's residual
// update and preconditioner share one pass.
struct NoFusedCoarse {
  GS_HD void add_residual(int, const Vec3<double>&) const {}
  GS_HD void clear(int) const {}
};
struct NoCoarse {
  GS_HD bool active() const { return false; }
  GS_HD void operator()(Vec3Field<double>, const LoopFlag*) const {}
  GS_HD NoFusedCoarse fused() const { return {}; }
};

// (r . r, r . z) in one reduction.
struct CgDots {
  double rr = 0, rz = 0;
};
struct CgAddDots {
  GS_HD CgDots operator()(CgDots a, CgDots t) const { return CgDots{a.rr + t.rr, a.rz + t.rz}; }
};

// (Named functors, not lambdas: nvcc takes no device lambda inside a lambda, and these are
// captured by the passes' lambdas.)
// The stopping test after r . r and r . z of a new residual.
struct CgTake {
  CgScalars* s;
  int cap;  // settings.max_iterations
  GS_HD void operator()(CgDots t) const {
    s->rr = t.rr;
    s->rz = t.rz;
    if (!(t.rr > s->threshold) || s->loop.count >= cap) s->loop.done = 1;
  }
};
// The same where the loop may already be done (the passes after it are no-ops).
struct CgTakeUnlessDone {
  CgTake take;
  GS_HD void operator()(CgDots t) const {
    if (!take.s->loop.done) take(t);
  }
};
// An iteration's new residual: beta from the old r . z, one more iteration, the stopping test.
struct CgAdvance {
  CgTake take;
  GS_HD void operator()(CgDots t) const {
    CgScalars* const s = take.s;
    if (s->loop.done) return;
    s->beta = t.rz / s->rz;
    ++s->loop.count;
    take(t);
  }
};
// alpha from d . A d.
struct CgAlpha {
  CgScalars* s;
  GS_HD void operator()(double dq) const {
    if (s->loop.done) return;
    if (!(dq > 0)) {
      s->loop.done = 1;  // A is not positive definite on d (or NaN): not converged
      return;
    }
    s->alpha = s->rz / dq;
  }
};
struct CgIgnore {
  GS_HD void operator()(double) const {}
};

// z = M^-1 r after the coarse step, then finish(r . r, r . z) (two-level preconditioners).
GS_HD_TEMPLATE
template <typename Exec, typename Precondition, typename Coarse, typename Finish>
GS_HD void cg_precondition_pass(Exec& exec, int n, const CgVectors& v, const CgScalars* s,
                                const Precondition& precondition, const Coarse& coarse,
                                const Finish& finish) {
  coarse(v.r, &s->loop);
  const Vec3Field<double> r = v.r, z = v.z;
  const auto fused = coarse.fused();
  reduce_into(
      exec, "cg precondition", n, CgDots{},
      [=] GS_HD(int i) {
        fused.clear(i);
        if (s->loop.done) return CgDots{};
        const Vec3<double> ri = r.get(i), zi = precondition(i, ri);
        z.set(i, zi);
        return CgDots{dot(ri, ri), dot(ri, zi)};
      },
      CgAddDots{}, finish);
}

// One CG iteration's passes (the body of conjugate_gradient's loop).
template <typename Exec, typename Apply, typename Precondition, typename Coarse>
struct CgIteration {
  Exec& exec;
  int n;
  CgVectors v;
  CgScalars* s;
  const Apply& apply;
  const Precondition& precondition;
  const Coarse& coarse;
  int cap;
  GS_HD_TEMPLATE
  GS_HD void operator()() const {
    const Vec3Field<double> x = v.x, r = v.r, z = v.z, d = v.d, q = v.q;
    CgScalars* const sc = s;
    const Precondition pre = precondition;
    const CgAdvance advance{CgTake{sc, cap}};
    apply(d, q, CgAlpha{sc}, &sc->loop);
    if (coarse.active()) {
      const auto fused = coarse.fused();
      exec.parallel_for("cg update", n, [=] GS_HD(int i) {
        if (sc->loop.done) return;
        const double alpha = sc->alpha;
        x.set(i, x.get(i) + alpha * d.get(i));
        const Vec3<double> ri = r.get(i) - alpha * q.get(i);
        r.set(i, ri);
        fused.add_residual(i, ri);
      });
      // r . r with r . z after the coarse step (the last iteration's coarse step is spent for
      // nothing).
      cg_precondition_pass(exec, n, v, sc, precondition, coarse, advance);
    } else {
      reduce_into(
          exec, "cg update", n, CgDots{},
          [=] GS_HD(int i) {
            if (sc->loop.done) return CgDots{};
            const double alpha = sc->alpha;
            x.set(i, x.get(i) + alpha * d.get(i));
            const Vec3<double> ri = r.get(i) - alpha * q.get(i);
            const Vec3<double> zi = pre(i, ri);
            r.set(i, ri);
            z.set(i, zi);
            return CgDots{dot(ri, ri), dot(ri, zi)};
          },
          CgAddDots{}, advance);
    }
    exec.parallel_for("cg update", n, [=] GS_HD(int i) {
      if (!sc->loop.done) d.set(i, z.get(i) + sc->beta * d.get(i));
    });
  }
};

// Solves A x = b. apply(Vec3Field<double> in, Vec3Field<double> out, finish, gate) sets out = A in
// on the executor and calls finish(in . out) there (one pass: a reduce_into whose map writes
// out), doing nothing once gate->done (gate null: always runs); precondition(i, r_i) (GS_HD)
// returns z_i = M_i^-1 r_i. The stopping test is |r| <= tolerance * scale, scale^2 = s->ss as the
// caller set it: the caller says what size of residual matters (|b| is no such measure where b
// holds large terms that cancel in the solution; 0: |b|). residual_given: v.r already holds
// b - A x (the caller built x from vectors whose products with A it had). coarse.active():
// coarse(r, gate) runs before each preconditioner pass (which may then read what it computed).
// Each iteration is three passes: A d with d . A d, the update of x, r, z with r . r and r . z,
// and the new direction; with an active coarse level the update of x and r and that of z (with
// r . r and r . z) are two passes with coarse(r) between them. Read the result with
// cg_result(read_value(exec, s)).
GS_HD_TEMPLATE
template <typename Exec, typename Apply, typename Precondition, typename Coarse = NoCoarse>
GS_HD void conjugate_gradient(Exec& exec, int n, const CgVectors& v, CgScalars* s,
                              const Apply& apply, const Precondition& precondition,
                              const CgSettings& settings, bool residual_given = false,
                              const Coarse& coarse = {}) {
  const Vec3Field<double> x = v.x, b = v.b, r = v.r, z = v.z, d = v.d, q = v.q;
  const double tolerance2 = settings.tolerance * settings.tolerance;
  const int cap = settings.max_iterations;
  const bool two_level = coarse.active();
  reduce_into(
      exec, "cg dot", n, 0.0, [=] GS_HD(int i) { return length_squared(b.get(i)); },
      [] GS_HD(double a, double t) { return a + t; },
      [=] GS_HD(double bb) {
        if (!(s->ss > 0)) s->ss = bb;
        s->threshold = tolerance2 * s->ss;
        s->loop = LoopFlag{s->ss == 0 ? 1 : 0, 0};  // b = 0: x = 0 exactly
      });
  if (!residual_given) apply(x, q, CgIgnore{}, &s->loop);
  const CgTakeUnlessDone take{CgTake{s, cap}};
  const auto fused = coarse.fused();
  reduce_into(
      exec, "cg update", n, CgDots{},
      [=] GS_HD(int i) {
        if (s->loop.done) {
          x.set(i, Vec3<double>{});
          return CgDots{};
        }
        const Vec3<double> ri = residual_given ? r.get(i) : b.get(i) - q.get(i);
        r.set(i, ri);
        if (two_level) {
          fused.add_residual(i, ri);
          return CgDots{dot(ri, ri), 0};
        }
        const Vec3<double> zi = precondition(i, ri);
        z.set(i, zi);
        d.set(i, zi);
        return CgDots{dot(ri, ri), dot(ri, zi)};
      },
      CgAddDots{},
      [=] GS_HD(CgDots t) {
        if (!two_level) take(t);
      });
  if (two_level) {
    cg_precondition_pass(exec, n, v, s, precondition, coarse, take);
    exec.parallel_for("cg update", n, [=] GS_HD(int i) {
      if (!s->loop.done) d.set(i, z.get(i));
    });
  }
  iterate(exec, "cg iteration",
          CgIteration<Exec, Apply, Precondition, Coarse>{exec, n, v, s, apply, precondition, coarse,
                                                         cap},
          &s->loop);
}

}  // namespace gs
