// Rigid pieces of cold glass, after the rigid-fluid method of M. Carlson, P. J. Mucha and G. Turk,
// "Rigid fluid: animating the interplay between rigid bodies and fluid", ACM Trans. Graph. 23(3),
// 2004, 377-384. Frozen particles (core/glass_viscosity_vft.h: below the freeze temperature) take
// the forces of the glass around them like fluid; then the velocities of each connected piece of
// frozen particles are projected onto the rigid motion that keeps the piece's linear and angular
// momentum (their eq. 5-7):
//   V = sum m v_i / M,  L = sum m (x_i - X) x v_i,  omega = I^-1 L,  v_i = V + omega x (x_i - X),
// with I = sum m (|r_i|^2 E - r_i r_i^T) (r_i = x_i - X). The piece then moves rigidly: x_i' = X +
// dt V + R(omega dt) (x_i - X) (Rodrigues), which keeps its shape exactly. Forces inside a piece
// cancel in its momentum, so pairs of one piece are skipped, and pairs of two pieces feel pressure
// only. Pieces are the connected components of frozen particles over the neighbour pairs, labelled
// by the smallest slot in each (a union-find whose roots are the smaller slot: the same labels for
// any thread count). A piece holding a held particle (the holder) stays put, one holding a gripped
// particle moves with its tweezers; a piece that would cross a wall is moved back as a whole,
// keeps `restitution` of its normal velocity and takes the wall's condition on its tangential
// velocity as a whole (walls(); core/wall_contact_coulomb.h per particle would squash it).
// On a GPU (an executor with block groups) the labels come from a concurrent union-find and a
// stable sort (label_concurrent), and each piece moves by one thread block (move_piece's group).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/executor.h"
#include "core/force_pass.h"
#include "core/force_terms.h"
#include "core/neighbor_grid.h"
#include "core/particle_state.h"
#include "core/step_params.h"
#include "core/vec3.h"

namespace gs {

// Scratch of the rigid pieces, set up by the backend (n = particle count).
struct RigidBuffers {
  int* label = nullptr;        // [-] (n) smallest slot of the particle's piece; -1: not rigid
  int* label_next = nullptr;   // [-] (n) scratch of the grouping
  int* piece_start = nullptr;  // [-] (n + 2) first member of the piece of root slot r
  int* member = nullptr;       // [-] (n) rigid slots grouped by piece, in slot order within each
  int* border = nullptr;       // [-] (n) 1: a rigid particle with a neighbour outside its piece
  // [-] (5) this step's rigid particles, rigid pieces, 1 where any particle is rigid, and the
  // rigid particle-steps since the start as count[3] + 2^30 count[4] (ints: the scratch is int):
  // on the device with the labels, so that the step needs no value on the host (a CUDA graph
  // replays it).
  int* count = nullptr;
  // GPU only (label_concurrent; null elsewhere), each (n): the sort keys (label + 1 of a rigid
  // slot, 0 for a fluid one), the keys sorted, and the slots 0 .. n - 1 (set once: the values).
  int* key = nullptr;
  int* key_sorted = nullptr;
  int* slot = nullptr;
  long long particle_steps() const { return count[3] + (static_cast<long long>(count[4]) << 30); }
};

// [-] bits of label_concurrent's sort keys for n particles: keys 0 .. n.
inline int rigid_key_bits(int n) {
  int bits = 1;
  while ((1ll << bits) <= n) ++bits;
  return bits;
}

// [-] ints of scratch RigidBuffers need for n particles, and the buffers in `scratch` (host or
// device memory of that many ints).
inline std::size_t rigid_scratch_size(int n) {
  return 5 * static_cast<std::size_t>(n) + 7;
}
inline RigidBuffers rigid_buffers(int* scratch, int n) {
  RigidBuffers r;
  r.label = scratch;
  r.label_next = r.label + n;
  r.member = r.label_next + n;
  r.border = r.member + n;
  r.piece_start = r.border + n;
  r.count = r.piece_start + n + 2;
  return r;
}

struct RigidPiecesCarlson2004 {
  GS_HD static bool rigid(std::uint32_t f) { return (f & flag::kFrozen) != 0; }

  // The root of slot i's piece, halving the path on the way.
  GS_HD static int find(int* parent, int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }

  // Labels and groups the pieces of particles 0 .. n - 1 in one serial loop, after the force
  // pass's marks (marks()) gave every rigid slot its own label: union-find over the rigid
  // neighbour pairs, the root of each union the smaller slot (so each piece's label is its
  // smallest slot, whatever the order of the unions), then a counting sort of the rigid slots by
  // label (piece_start, member: slot order within each piece). O(n) with ~27 neighbours each;
  // serial because one task costs one barrier, where the rounds of a parallel labelling cost one
  // each (on a loaded 2-core machine a barrier costs more than this loop at 4096 particles). With
  // nothing rigid it returns at once.
  template <typename Real>
  GS_HD static void label_serial(const RigidBuffers& r, const ParticleView<Real>& p,
                                 const NeighborView<Real>& nb) {
    const int n = p.n;
    int* const lab = r.label;
    int* const c = r.count;
    c[0] = c[1] = 0;
    if (c[2] == 0) return;
    c[2] = 0;
    for (int i = 0; i < n; ++i) c[0] += lab[i] >= 0 ? 1 : 0;
    c[3] += c[0];  // n < 2^30 (check_setup's largest scene): no overflow before the carry
    c[4] += c[3] >> 30;
    c[3] &= (1 << 30) - 1;
    // Every rigid neighbour is in the same piece (the pieces are the components of these
    // pairs), so a particle with no fluid neighbour has no pair outside its piece: `border` 0.
    for (int i = 0; i < n; ++i) {
      if (lab[i] < 0) continue;
      int fluid = 0;
      int a = find(lab, i);  // the root of i's piece, kept through its unions (the smaller root)
      for_each_neighbor(nb, p, i, [&](int j, Real, Real, Real, Real) {
        if (lab[j] < 0) {
          fluid = 1;
          return;
        }
        if (j >= i) return;
        const int b = find(lab, j);
        if (a == b) return;
        lab[a > b ? a : b] = a < b ? a : b;
        a = a < b ? a : b;
      });
      r.border[i] = fluid;
    }
    int* const start = r.piece_start;
    for (int k = 0; k <= n + 1; ++k) start[k] = 0;
    for (int i = 0; i < n; ++i) {
      if (lab[i] < 0) continue;
      lab[i] = find(lab, i);
      c[1] += lab[i] == i ? 1 : 0;
      ++start[lab[i] + 1];
    }
    for (int k = 0; k < n; ++k) start[k + 1] += start[k];
    int* const cursor = r.label_next;  // scratch: the next free member entry of each piece
    for (int k = 0; k < n; ++k) cursor[k] = start[k];
    for (int i = 0; i < n; ++i)
      if (lab[i] >= 0) r.member[cursor[lab[i]]++] = i;
  }

  // label_concurrent's find: the root of slot i's piece while other threads hook roots. On the
  // device the loads are volatile (another thread's hook must be seen, not a cached label); with
  // `halve` it points each slot on the way at its grandparent, an ancestor, so the pieces stay
  // the same (a hook changes roots only, and a slot that is no root never becomes one again).
  GS_HD static int root_of(int* lab, int i, bool halve) {
    volatile int* const v = lab;
    for (;;) {
      const int up = v[i];
      if (up == i) return i;
      const int grand = v[up];
      if (halve && grand != up) v[i] = grand;
      i = grand;
    }
  }
  // Hooks root hi onto lo unless another thread hooked hi first; whether it did. Atomic on the
  // device; the host version only lets the GS_HD bodies compile (a host runs label_serial).
  GS_HD static bool hook(int* lab, int hi, int lo) {
#if defined(__CUDA_ARCH__)
    return atomicCAS(&lab[hi], hi, lo) == hi;
#else
    if (lab[hi] != hi) return false;
    lab[hi] = lo;
    return true;
#endif
  }
  GS_HD static void count_one(int* c) {
#if defined(__CUDA_ARCH__)
    atomicAdd(c, 1);
#else
    ++*c;
#endif
  }

  // label_serial's labels, members and counts on a GPU, in passes that need no value on the host
  // (a CUDA graph replays them): each rigid particle joins its piece with those of its smaller
  // rigid neighbours, hooking the larger root onto the smaller (whatever the order of the hooks,
  // each piece's root ends as its smallest slot: label_serial's label); then every label becomes
  // its root, a stable sort of the slots by label + 1 (0 for fluid) puts each piece's members
  // together in slot order after the fluid slots, and piece_start marks where each piece's
  // members begin and end in that order. Nothing rigid: every pass finds only fluid.
  template <typename Real, Executor Exec>
  static void label_concurrent(Exec& exec, const RigidBuffers& r, const ParticleView<Real>& p,
                               const NeighborView<Real>& nb) {
    const int n = p.n;
    int* const lab = r.label;
    int* const c = r.count;
    int* const border = r.border;
    exec.parallel_for("rigid labels", n, [=] GS_HD(int i) {
      if (i == 0) c[0] = c[1] = 0;  // the next pass counts
      if (lab[i] < 0) return;
      int fluid = 0;
      for_each_neighbor(nb, p, i, [&](int j, Real, Real, Real, Real) {
        if (lab[j] < 0) {
          fluid = 1;
          return;
        }
        if (j >= i) return;
        for (;;) {
          const int a = root_of(lab, i, true), b = root_of(lab, j, true);
          if (a == b || hook(lab, a > b ? a : b, a < b ? a : b)) break;
        }
      });
      border[i] = fluid;
    });
    int* const key = r.key;
    exec.parallel_for("rigid labels", n, [=] GS_HD(int i) {
      if (lab[i] < 0) {
        key[i] = 0;
        return;
      }
      // No halving here: it could write a slot's old grandparent over the root stored below.
      const int root = root_of(lab, i, false);
      lab[i] = root;
      key[i] = root + 1;
      count_one(&c[0]);
      if (root == i) count_one(&c[1]);
    });
    const int* const sorted = r.key_sorted;
    exec.sort_pairs("rigid labels", n, rigid_key_bits(n), key, r.key_sorted, r.slot, r.member);
    int* const start = r.piece_start;
    exec.parallel_for("rigid labels", n, [=] GS_HD(int k) {
      if (k == 0) {  // label_serial's counters (c[0] is complete: the pass before counted it)
        c[2] = 0;
        c[3] += c[0];
        c[4] += c[3] >> 30;
        c[3] &= (1 << 30) - 1;
      }
      // Piece root kk - 1 runs from its first sorted position to its last; where piece kk
      // follows it both write start[kk], the same value.
      const int kk = sorted[k];
      if (kk == 0) return;
      if (k == 0 || sorted[k - 1] != kk) start[kk - 1] = k;
      if (k == n - 1 || sorted[k + 1] != kk) start[kk] = k + 1;
    });
  }

  // Where the force pass marks the rigid particles for label(): none without the VFT viscosity
  // (nothing freezes).
  template <typename Real>
  static RigidMarks marks(const RigidBuffers& r, const ParticleView<Real>& p) {
    if (!p.viscosity) return {};
    return {r.label, r.count + 2};
  }

  // The labels and members of this step's pieces, and their counts in r.count, from the force
  // pass's marks: on a GPU label_concurrent; elsewhere one task, which returns at once where
  // nothing is rigid (count[2] 0, which it leaves 0 for the next step's marks).
  template <typename Real, Executor Exec>
  static void label(Exec& exec, const RigidBuffers& r, const ParticleView<Real>& p,
                    const NeighborView<Real>& nb) {
    if constexpr (kHasBlocks<Exec>) {
      static_assert(BlockExecutor<Exec>, "an executor with a BlockGroup must sort pairs");
      label_concurrent(exec, r, p, nb);
    } else {
      exec.parallel_for("rigid labels", 1, [=] GS_HD(int) { label_serial(r, p, nb); });
    }
  }

  // The acceleration of rigid particle i by the glass outside its piece and gravity: fluid
  // neighbours act by every glass term, those of other pieces by all but viscosity.
  template <typename Real>
  GS_HD static Vec3<Real> acceleration(const ParticleView<Real>& p, const NeighborView<Real>& nb,
                                       const StepParams<Real>& sp, const int* lab, int i) {
    const unsigned acting = GlassForces::acting(sp.glass_forces, sp, p, i);
    const unsigned between = acting & ~GlassForces::bit_of<ViscosityMuller2003>();
    const unsigned reads = GlassForces::reads(acting);
    const ForceOperand<Real> a = force_operand(p, reads, i);
    GlassSums<Real> s;
    for_each_neighbor(nb, p, i, [&](int j, Real dx, Real dy, Real dz, Real r2) {
      if (lab[j] == lab[i]) return;
      GlassForces::add(s, lab[j] >= 0 ? between : acting, sp.glass_forces, sp, a,
                       force_operand(p, reads, j),
                       PairDistance<Real>{dx, dy, dz, r2, std::sqrt(r2)}, true);
    });
    return GlassForces::acceleration(acting, sp.glass_forces, sp, p, i, s);
  }

  // Labels the pieces and sets the acceleration of every rigid particle (after the force pass,
  // which leaves them none and marks them); returns whether any particle can be rigid (VFT
  // viscosity on). A particle off the border of its piece has no pair to sum: its acceleration is
  // that of no neighbours (gravity), the same bits as the loop that skips every pair.
  template <typename Real, Executor Exec>
  static bool forces(Exec& exec, const RigidBuffers& r, const ParticleView<Real>& p,
                     const NeighborView<Real>& nb, const StepParams<Real>& sp) {
    if (!p.viscosity) return false;  // without the VFT viscosity nothing freezes
    label(exec, r, p, nb);
    const int* lab = r.label;
    const int* border = r.border;
    exec.parallel_for("rigid forces", p.n, [=] GS_HD(int i) {
      if (lab[i] < 0) return;
      if (border[i]) {
        store_acceleration(p, i, acceleration(p, nb, sp, lab, i));
      } else {
        const unsigned acting = GlassForces::acting(sp.glass_forces, sp, p, i);
        store_acceleration(
            p, i, GlassForces::acceleration(acting, sp.glass_forces, sp, p, i, GlassSums<Real>{}));
      }
    });
    return true;
  }

  // The walls for a piece whose members would end this step at origin + rotated(i), the piece
  // as a whole in the form core/wall_contact_coulomb.h takes for a particle: past a wall it is
  // moved back onto it by one shift and keeps `restitution` of its normal velocity; then free
  // slip keeps its tangential velocity V_t, friction shrinks |V_t| by mu dv_n, and no slip (also
  // within `reach` of the wall) takes it all, the position following as x += dt dv. Adds to
  // `shift` [m] and changes V; returns whether a no-slip wall holds the piece (its spin stops).
  template <typename Real, typename Rotated, LaneGroup G>
  GS_HD static bool walls(const StepParams<Real>& sp, const int* member, int begin, int end,
                          const Vec3<double>& origin, const Rotated& rotated, Vec3<double>& V,
                          double* shift, G g) {
    const double lo[3] = {double(sp.lo_x), double(sp.lo_y), double(sp.lo_z)};
    const double hi[3] = {double(sp.hi_x), double(sp.hi_y), double(sp.hi_z)};
    // [m] per axis the largest lo - x (under) and x - hi (over) over the members (> 0: past
    // the wall): this lane's members, then the group's
    double gap_of[6] = {-1e300, -1e300, -1e300, -1e300, -1e300, -1e300};
    double* const under = gap_of;
    double* const over = gap_of + 3;
    for (int k = begin + g.rank; k < end; k += g.size) {
      const Vec3<double> x = origin + rotated(member[k]);
      const double xa[3] = {x.x, x.y, x.z};
      for (int a = 0; a < 3; ++a) {
        under[a] = std::fmax(under[a], lo[a] - xa[a]);
        over[a] = std::fmax(over[a], xa[a] - hi[a]);
      }
    }
    g.max_each(gap_of, 6);
    double v[3] = {V.x, V.y, V.z};
    const double e = double(sp.restitution), dt = sp.dt;
    bool held = false;
    for (int wall = 0; wall < kWallCount; ++wall) {
      const int a = wall / 2, b = (a + 1) % 3, c = (a + 2) % 3;
      const double sign = wall % 2 == 0 ? 1 : -1, gap = wall % 2 == 0 ? under[a] : over[a];
      const WallParams<Real>& w = sp.wall[wall];
      if (!(gap > 0) && !(w.condition == kWallNoSlip && gap >= -double(w.reach))) continue;
      const double before = v[a];
      if (gap > 0) {
        shift[a] += sign * gap;
        if (sign * v[a] < 0) v[a] = -e * v[a];
      }
      if (w.condition == kWallFreeSlip) continue;
      double keep = 0;  // share of V_t kept: 0 for no slip
      if (w.condition == kWallFriction) {
        const double dvn = sign * (v[a] - before), vt = std::sqrt(v[b] * v[b] + v[c] * v[c]);
        const double mu = double(w.coefficient);
        keep = vt > mu * dvn ? 1 - mu * dvn / vt : 0;
      }
      shift[b] += dt * (keep - 1) * v[b];
      shift[c] += dt * (keep - 1) * v[c];
      v[b] *= keep;
      v[c] *= keep;
      held = held || w.condition == kWallNoSlip;
    }
    V = Vec3<double>{v[0], v[1], v[2]};
    return held;
  }

  // Moves the piece with members member[begin, end) rigidly by dt (see the top of the file),
  // from their velocities after this step's forces. The group's lanes share the members (lane r
  // takes begin + r, + size, ...) and add up their sums; one lane runs the serial loops exactly.
  template <typename Real, LaneGroup G>
  GS_HD static void move_piece(const ParticleView<Real>& p, const StepParams<Real>& sp,
                               const int* member, int begin, int end, G g) {
    const double dt = sp.dt, count = end - begin;
    Vec3<double> X, V;
    bool held = false;
    int gripped = end;  // this lane's first gripped member
    for (int k = begin + g.rank; k < end; k += g.size) {
      const int i = member[k];
      X += Vec3<double>{double(p.x[i]), double(p.y[i]), double(p.z[i])};
      V += Vec3<double>{double(p.vx[i]), double(p.vy[i]), double(p.vz[i])};
      held = held || (p.flags[i] & flag::kFixed);
      if (gripped == end && (p.flags[i] & flag::kGripped)) gripped = k;
    }
    {
      double t[6] = {X.x, X.y, X.z, V.x, V.y, V.z};
      g.sum_each(t, 6);
      X = Vec3<double>{t[0], t[1], t[2]};
      V = Vec3<double>{t[3], t[4], t[5]};
    }
    // -1: a member is held (whatever grips another); else the first gripped member, or end.
    const int first = g.min(held ? -1 : gripped);
    if (first < 0) {  // stays exactly where it is
      for (int k = begin + g.rank; k < end; k += g.size)
        p.vx[member[k]] = p.vy[member[k]] = p.vz[member[k]] = 0;
      return;
    }
    const int grip = first < end ? tool_of(p.flags[member[first]]) : -1;
    X = X * (1 / count);
    V = V * (1 / count);
    // Per unit particle mass: L and I of the piece about X.
    // A tiny isotropic term, 1e-9 s^2 per particle (s from its volume m / rho0), keeps I invertible
    // for a row of particles; each step keeps all but ~1e-9 / (|r|^2 / s^2) of the spin.
    const double side = std::cbrt(double(sp.mass) / double(sp.rho0)), self = 1e-9 * side * side;
    Vec3<double> L;
    double ixx = g.rank == 0 ? count * self : 0, iyy = ixx, izz = ixx, ixy = 0, ixz = 0, iyz = 0;
    for (int k = begin + g.rank; k < end; k += g.size) {
      const int i = member[k];
      const Vec3<double> d{p.x[i] - X.x, p.y[i] - X.y, p.z[i] - X.z};
      L += cross(d, Vec3<double>{double(p.vx[i]), double(p.vy[i]), double(p.vz[i])});
      ixx += d.y * d.y + d.z * d.z;
      iyy += d.x * d.x + d.z * d.z;
      izz += d.x * d.x + d.y * d.y;
      ixy -= d.x * d.y;
      ixz -= d.x * d.z;
      iyz -= d.y * d.z;
    }
    {
      double t[9] = {L.x, L.y, L.z, ixx, iyy, izz, ixy, ixz, iyz};
      g.sum_each(t, 9);
      L = Vec3<double>{t[0], t[1], t[2]};
      ixx = t[3];
      iyy = t[4];
      izz = t[5];
      ixy = t[6];
      ixz = t[7];
      iyz = t[8];
    }
    Vec3<double> w;  // [1/s] omega = I^-1 L by the adjugate (I is symmetric positive definite)
    {
      const double c00 = iyy * izz - iyz * iyz, c01 = ixz * iyz - ixy * izz,
                   c02 = ixy * iyz - ixz * iyy, c11 = ixx * izz - ixz * ixz,
                   c12 = ixy * ixz - ixx * iyz, c22 = ixx * iyy - ixy * ixy;
      const double det = ixx * c00 + ixy * c01 + ixz * c02;
      w = Vec3<double>{c00 * L.x + c01 * L.y + c02 * L.z, c01 * L.x + c11 * L.y + c12 * L.z,
                       c02 * L.x + c12 * L.y + c22 * L.z} *
          (1 / det);
    }
    if (grip >= 0) {
      const TweezersParams<Real>& t = sp.tool[grip];
      V = Vec3<double>{double(t.vx), double(t.vy), double(t.vz)};
      w = Vec3<double>{};
    }
    // Rodrigues: R r = r cos a + (u x r) sin a + u (u . r)(1 - cos a), a = |omega| dt.
    double ca = 1, sa = 0;
    Vec3<double> u;
    const auto turn = [&] {
      const double angle = length(w) * dt;
      u = angle > 0 ? w * (1 / length(w)) : Vec3<double>{};
      ca = std::cos(angle);
      sa = std::sin(angle);
    };
    turn();
    const auto rotated = [&](int i) {
      const Vec3<double> d{p.x[i] - X.x, p.y[i] - X.y, p.z[i] - X.z};
      return d * ca + cross(u, d) * sa + u * (dot(u, d) * (1 - ca));
    };
    double shift[3] = {0, 0, 0};
    const Vec3<double> free = V;
    if (walls(sp, member, begin, end, X + V * dt, rotated, V, shift, g)) {
      w = Vec3<double>{};  // held by a no-slip wall: no spin either, and no turn this step
      turn();
      V = free;
      for (double& s : shift) s = 0;
      walls(sp, member, begin, end, X + V * dt, rotated, V, shift, g);
    }
    // The free motion plus the walls' shift (V is the velocity after the walls).
    const Vec3<double> origin = X + free * dt + Vec3<double>{shift[0], shift[1], shift[2]};
    for (int k = begin + g.rank; k < end; k += g.size) {
      const int i = member[k];
      const Vec3<double> d = rotated(i);
      const Vec3<double> x = origin + d, v = V + cross(w, d);
      p.x[i] = static_cast<Real>(x.x);
      p.y[i] = static_cast<Real>(x.y);
      p.z[i] = static_cast<Real>(x.z);
      p.vx[i] = static_cast<Real>(v.x);
      p.vy[i] = static_cast<Real>(v.y);
      p.vz[i] = static_cast<Real>(v.z);
    }
  }

  // After the integrator (which gave the rigid particles v + dt a and left them in place): every
  // piece moves rigidly, each by one loop over its members (on a GPU one thread block's).
  template <typename Real, Executor Exec>
  static void move(Exec& exec, const RigidBuffers& r, const ParticleView<Real>& p,
                   const StepParams<Real>& sp) {
    const int n = p.n;
    const int* lab = r.label;
    const int* start = r.piece_start;
    const int* member = r.member;
    parallel_for_selected(
        exec, "rigid pieces", n, [=] GS_HD(int root) { return lab[root] == root; },
        [=] GS_HD(int root, BlockGroupOf<Exec> g) {
          move_piece(p, sp, member, start[root], start[root + 1], g);
        });
  }
};

}  // namespace gs
