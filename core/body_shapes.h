// The particles of a body (core/sim_spec.h BodySpec): the points of a cubic lattice of `spacing`
// inside its shape, centred on body.center. The lattice of a cube or box has particles_per_side
// (or round(side / spacing)) points per axis, symmetric about the centre; the other shapes take
// the points of a lattice with one point at the centre (a rod or tube along a coordinate axis:
// round(length / spacing) layers along it, symmetric about the centre) that lie inside the shape.
// A particle stands for a cube of spacing^3, so a body of volume V has about V / spacing^3
// particles. Host only.
#pragma once

#include <algorithm>
#include <array>
#include <limits>
#include <string>

#include "core/sim_spec.h"

namespace gs {

// The candidate lattice of a body: along axis a, the points (k - first[a]) * spacing from the
// centre for k = 0 .. count[a] - 1 (first[a] = (count[a] - 1) / 2).
struct BodyLattice {
  std::array<int, 3> count{};
  std::array<double, 3> first{};
};

BodyLattice body_lattice(const BodySpec& body);

// [m] the offset of lattice point (ix, iy, iz) from the body's centre.
inline Vec3d lattice_offset(const BodySpec& body, const BodyLattice& l, int ix, int iy, int iz) {
  return {(ix - l.first[0]) * body.spacing, (iy - l.first[1]) * body.spacing,
          (iz - l.first[2]) * body.spacing};
}

// Whether the point `offset` [m] from the body's centre is inside its shape.
bool inside_shape(const BodySpec& body, const Vec3d& offset);

// The unit vector of a rod's or tube's axis (the axis must have a non-zero finite length).
Vec3d unit_axis(const BodySpec& body);

// [-] relative slack of the inside tests, so that a point exactly on the surface counts as inside.
inline constexpr double kBodySlack = 1e-9;

// One row of a body's lattice (the indices along the other two axes fixed) as runs of the index
// along it, in increasing order: every point of a run with test false is inside the shape; a point
// of a run with test true is inside where inside_shape says so (the few points within ~1e-11 of
// the surface, where rounding decides); the points of no run are outside. A tube's row may have a
// hole, so up to 7 runs.
struct BodyRowRun {
  int begin = 0, end = 0;  // index along the row in [begin, end)
  bool test = false;
};
struct BodyRow {
  std::array<BodyRowRun, 7> runs{};
  int count = 0;  // runs in use
};

// The rows along lattice axis `along` of a body, each from where the shape's quadratic along the
// row (sphere, ellipsoid, the distance from a rod's axis) and the axial bound cross the surface:
// O(1) a row, with no test of any point away from the surface (core/body_rows.cpp).
class BodyRows {
 public:
  explicit BodyRows(const BodySpec& body, int along = 0);
  const BodyLattice& lattice() const { return lattice_; }
  // The row at indices j, k along the axes after `along`, cyclically (iy, iz for rows along x).
  BodyRow row(int j, int k) const;

 private:
  const BodySpec& body_;
  BodyLattice lattice_;
  int along_;
  Vec3d axis_;           // rod, tube: unit_axis
  double outer_ = 0;     // sphere, rod, tube: radius^2 (1 + slack); ellipsoid: 1 + slack
  double inner_ = 0;     // tube: the inner radius^2 (1 + slack)
  double half_ = 0;      // rod, tube: (half the length (1 + slack))^2
  double band_ = 0;      // the quadratics' rounding band: a point nearer its limit is tested
  bool bounded_ = true;  // false where a limit is not finite: every point is tested
};

// Lattice indices per axis, lo..hi inclusive (empty where lo > hi on an axis).
struct BodyIndexBox {
  std::array<int, 3> lo{}, hi{};
};

// The indices of the body's lattice points that may lie within one spacing of the box [lo, hi]
// of positions [m] (a superset whatever the rounding: one index more each side).
BodyIndexBox body_indices_near(const BodySpec& body, const BodyLattice& l, const Vec3d& lo,
                               const Vec3d& hi);

// fn(offset, k) for every particle of the body with indices in `box`, in lattice order (x fastest,
// z slowest): offset [m] from the centre, k its lattice indices. O(particles + rows) of the box.
template <typename Fn>
void for_each_body_point(const BodySpec& body, const BodyIndexBox& box, Fn&& fn) {
  const BodyRows rows(body);
  const BodyLattice& l = rows.lattice();
  for (int iz = std::max(box.lo[2], 0); iz <= std::min(box.hi[2], l.count[2] - 1); ++iz)
    for (int iy = std::max(box.lo[1], 0); iy <= std::min(box.hi[1], l.count[1] - 1); ++iy) {
      const BodyRow row = rows.row(iy, iz);
      for (int r = 0; r < row.count; ++r)
        for (int ix = std::max(row.runs[r].begin, box.lo[0]);
             ix < std::min(row.runs[r].end, box.hi[0] + 1); ++ix) {
          const Vec3d d = lattice_offset(body, l, ix, iy, iz);
          if (!row.runs[r].test || inside_shape(body, d)) fn(d, std::array<int, 3>{ix, iy, iz});
        }
    }
}

// fn(offset, k) for every particle of the body, in lattice order.
template <typename Fn>
void for_each_body_point(const BodySpec& body, Fn&& fn) {
  const BodyLattice l = body_lattice(body);
  for_each_body_point(
      body, BodyIndexBox{{0, 0, 0}, {l.count[0] - 1, l.count[1] - 1, l.count[2] - 1}}, fn);
}

// The lowest lattice z index that holds a particle of the body (0 for a cube or box).
int lowest_layer(const BodySpec& body);

// [-] particles of the body, counted row by row (a cube: particles_per_side^3).
long long body_particle_count(const BodySpec& body);

// [m^3] the shape's volume, from its dimensions (a cube: (particles_per_side spacing)^3).
double body_volume(const BodySpec& body);

// [m] lowest and highest particle position of the body, per axis (row by row).
struct BodyExtent {
  // The empty box (lo +inf, hi -inf): what adding boxes or points starts from.
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  Vec3d lo{kInf, kInf, kInf}, hi{-kInf, -kInf, -kInf};
  // Grows to hold the box [a, b].
  void add(const Vec3d& a, const Vec3d& b) {
    lo = {std::min(lo.x, a.x), std::min(lo.y, a.y), std::min(lo.z, a.z)};
    hi = {std::max(hi.x, b.x), std::max(hi.y, b.y), std::max(hi.z, b.z)};
  }
  void add(const BodyExtent& e) { add(e.lo, e.hi); }
};
BodyExtent body_extent(const BodySpec& body);

// The first problem with a body's dimensions (<= 0, below one spacing, a tube wall not thinner
// than its radius, a zero axis, too few or too many particles) as {key, message}: key the
// BodySpec key it concerns ("radius", "axis", ...), which the message starts with; empty when
// there is none.
struct BodyProblem {
  std::string key, message;
};
BodyProblem body_dimension_problem(const BodySpec& body);

// [-] a body has at least this many particles: fewer is no continuum for a kernel of 2 spacings.
inline constexpr long long kMinBodyParticles = 8;

const char* shape_name(BodyShape shape);

}  // namespace gs
