// Preconditioned conjugate gradients (Hestenes and Stiefel 1952; the preconditioned form of Saad,
// "Iterative Methods for Sparse Linear Systems", 2nd ed., algorithm 9.1) on vectors of one Vec3 per
// particle, in double, matrix-free: the caller supplies A as apply(in, out) and the preconditioner
// as a per-particle function. A must be symmetric positive definite in the plain inner product (the
// mass-weighted one, when every particle has the same mass). The loops run on the executor; the dot
// products are its parallel_reduce, so the CPU's iterates are the same bits for any thread count.
#pragma once

#include <cmath>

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

// The host step before every preconditioner pass of a two-level preconditioner (a coarse level's
// restriction and solve of the residual r); NoCoarse: none, and each iteration's residual update
// and preconditioner share one pass.
struct NoCoarse {
  bool active() const { return false; }
  void operator()(Vec3Field<double>) const {}
};

// (r . r, r . z) in one reduction.
struct CgDots {
  double rr = 0, rz = 0;
};

// z = M^-1 r after the coarse level's host step, returning r . r and r . z in one reduction
// (two-level preconditioners).
template <typename Exec, typename Precondition, typename Coarse>
CgDots cg_precondition_pass(Exec& exec, int n, const CgVectors& v, const Precondition& precondition,
                            const Coarse& coarse) {
  coarse(v.r);
  const Vec3Field<double> r = v.r, z = v.z;
  return exec.parallel_reduce(
      "cg precondition", n, CgDots{},
      [=] GS_HD(int i) {
        const Vec3<double> ri = r.get(i), zi = precondition(i, ri);
        z.set(i, zi);
        return CgDots{dot(ri, ri), dot(ri, zi)};
      },
      [] GS_HD(CgDots s, CgDots t) {
        return CgDots{s.rr + t.rr, s.rz + t.rz};
      });
}

// Solves A x = b. apply(Vec3Field<double> in, Vec3Field<double> out) sets out = A in on the
// executor and returns in . out (one pass: a parallel_reduce whose map writes out);
// precondition(i, r_i) (GS_HD) returns z_i = M_i^-1 r_i. The stopping test is
// |r| <= tolerance * scale: the caller says what size of residual matters (|b| is no such measure
// where b holds large terms that cancel in the solution; 0: |b|). residual_given: v.r already
// holds b - A x (the caller built x from vectors whose products with A it had).
// coarse.active(): coarse(r) runs on the host before each preconditioner pass (which may then
// read what it computed).
// Each iteration is three passes: A d with d . A d, the update of x, r, z with r . r and r . z,
// and the new direction; with an active coarse level the update of x and r and that of z (with
// r . r and r . z) are two passes with coarse(r) between them.
template <typename Exec, typename Apply, typename Precondition, typename Coarse = NoCoarse>
CgResult conjugate_gradient(Exec& exec, int n, const CgVectors& v, const Apply& apply,
                            const Precondition& precondition, const CgSettings& settings,
                            double scale = 0, bool residual_given = false,
                            const Coarse& coarse = {}) {
  const Vec3Field<double> x = v.x, b = v.b, r = v.r, z = v.z, d = v.d, q = v.q;
  const auto add = [] GS_HD(double s, double t) { return s + t; };
  const auto add_dots = [] GS_HD(CgDots s, CgDots t) { return CgDots{s.rr + t.rr, s.rz + t.rz}; };
  CgResult result;
  const double ss =
      scale > 0 ? scale * scale
                : exec.parallel_reduce(
                      "cg dot", n, 0.0, [=] GS_HD(int i) { return length_squared(b.get(i)); }, add);
  if (ss == 0) {  // b = 0: x = 0 exactly
    exec.parallel_for("cg update", n, [=] GS_HD(int i) { x.set(i, Vec3<double>{}); });
    result.converged = true;
    return result;
  }
  if (!residual_given) apply(x, q);
  const bool two_level = coarse.active();
  CgDots dots = exec.parallel_reduce(
      "cg update", n, CgDots{},
      [=] GS_HD(int i) {
        const Vec3<double> ri = residual_given ? r.get(i) : b.get(i) - q.get(i);
        r.set(i, ri);
        if (two_level) return CgDots{dot(ri, ri), 0};
        const Vec3<double> zi = precondition(i, ri);
        z.set(i, zi);
        d.set(i, zi);
        return CgDots{dot(ri, ri), dot(ri, zi)};
      },
      add_dots);
  if (two_level) {
    dots = cg_precondition_pass(exec, n, v, precondition, coarse);
    exec.parallel_for("cg update", n, [=] GS_HD(int i) { d.set(i, z.get(i)); });
  }
  const double threshold = settings.tolerance * settings.tolerance * ss;
  while (dots.rr > threshold && result.iterations < settings.max_iterations) {
    const double dq = apply(d, q);
    if (!(dq > 0)) break;  // A is not positive definite on d (or NaN): stop, not converged
    const double alpha = dots.rz / dq;
    CgDots next;
    if (two_level) {
      // The residual's update, then r . r with r . z after the coarse step: one value handed to
      // the host per pass (the last iteration's coarse step is spent for nothing).
      exec.parallel_for("cg update", n, [=] GS_HD(int i) {
        x.set(i, x.get(i) + alpha * d.get(i));
        r.set(i, r.get(i) - alpha * q.get(i));
      });
      next = cg_precondition_pass(exec, n, v, precondition, coarse);
    } else {
      next = exec.parallel_reduce(
          "cg update", n, CgDots{},
          [=] GS_HD(int i) {
            x.set(i, x.get(i) + alpha * d.get(i));
            const Vec3<double> ri = r.get(i) - alpha * q.get(i);
            const Vec3<double> zi = precondition(i, ri);
            r.set(i, ri);
            z.set(i, zi);
            return CgDots{dot(ri, ri), dot(ri, zi)};
          },
          add_dots);
    }
    const double beta = next.rz / dots.rz;
    dots = next;
    ++result.iterations;
    if (dots.rr <= threshold) break;
    exec.parallel_for("cg update", n, [=] GS_HD(int i) { d.set(i, z.get(i) + beta * d.get(i)); });
  }
  result.residual = std::sqrt(dots.rr / ss);
  result.converged = dots.rr <= threshold;
  return result;
}

}  // namespace gs
