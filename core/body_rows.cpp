// The rows of a body's lattice (core/body_shapes.h BodyRows) and what is counted row by row: the
// particle count, the extent, the lowest layer. Along a row (x = (ix - first) s, iy and iz fixed)
// each limit of inside_shape is a convex quadratic q(x) <= limit: |offset|^2 of a sphere,
// |offset / radii|^2 of an ellipsoid, the squared distance from a rod's or tube's axis and the
// squared axial coordinate. The points where q is more than band / 2 below every limit are inside
// and those more than band / 2 above one are outside, whatever the rounding (inside_shape's and
// ours are some 1e-15 of the scale, band is 1e-11 of it); the few between are tested with
// inside_shape itself, so that a count is exactly the count of the points for_each_body_point
// visited one by one before rows.
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/body_shapes.h"

namespace gs {
namespace {

// Indices ix in [lo, hi]; empty where lo > hi.
struct Span {
  int lo = 0, hi = -1;
  bool has(int i) const { return lo <= i && i <= hi; }
};

Span meet(Span a, Span b) {
  return {std::max(a.lo, b.lo), std::min(a.hi, b.hi)};
}

// q(x) = q0 + 2 b x + a x^2 along a row, a >= 0.
struct Quadratic {
  double q0, b, a;
};

// A row of n points at x = (ix - first) s.
struct RowPoints {
  int n;
  double first, s;
};

// The ix of the row where q(x) <= limit, from the roots by the stable formula: q at a computed
// root is the limit to a few rounding units of q's size. A row along which q changes by less than
// band / 8 is q(0) everywhere (a rod's distance along a row parallel to its axis).
Span where_below(const Quadratic& q, double limit, double band, const RowPoints& row) {
  const Span all{0, row.n - 1}, none{};
  const double reach = row.first * row.s;
  if (2 * std::abs(q.b) * reach + q.a * reach * reach <= band / 8)
    return q.q0 <= limit ? all : none;
  const double c = q.q0 - limit, disc = q.b * q.b - q.a * c;
  if (disc < 0) return none;
  // k == 0 only where b == 0 and a c == 0 (a > 0 here): the vertex x = 0 is on the limit.
  const double k = -(q.b + std::copysign(std::sqrt(disc), q.b));
  double x0 = 0, x1 = 0;
  if (k != 0) {
    x0 = k / q.a;  // +-inf where a == 0: q is linear, below the limit on one side of c / k
    x1 = c / k;
    if (x0 > x1) std::swap(x0, x1);
  }
  const double lo = std::ceil(row.first + x0 / row.s), hi = std::floor(row.first + x1 / row.s);
  const double out = row.n;  // clamped before the conversion to int
  return meet(all, {static_cast<int>(std::clamp(lo, -1.0, out)),
                    static_cast<int>(std::clamp(hi, -1.0, out))});
}

// The runs of the points of `maybe` (those no limit rules out), less the sure hole, each tested
// unless it is sure (inside every outer limit) and out of the hole's maybe.
BodyRow runs_of(Span maybe, Span sure, Span hole_sure, Span hole_maybe) {
  BodyRow row;
  if (maybe.lo > maybe.hi) return row;
  std::array<int, 8> cut{maybe.lo,     maybe.hi + 1,     sure.lo,       sure.hi + 1,
                         hole_sure.lo, hole_sure.hi + 1, hole_maybe.lo, hole_maybe.hi + 1};
  std::sort(cut.begin(), cut.end());
  for (std::size_t k = 0; k + 1 < cut.size(); ++k) {
    const int begin = std::max(cut[k], maybe.lo), end = std::min(cut[k + 1], maybe.hi + 1);
    if (begin >= end || hole_sure.has(begin)) continue;
    const bool test = !sure.has(begin) || hole_maybe.has(begin);
    BodyRowRun& last = row.runs[std::max(row.count - 1, 0)];
    if (row.count > 0 && last.end == begin && last.test == test)
      last.end = end;
    else
      row.runs[row.count++] = {begin, end, test};
  }
  return row;
}

double squared(double v) {
  return v * v;
}

}  // namespace

BodyRows::BodyRows(const BodySpec& body) : body_(body), lattice_(body_lattice(body)) {
  const double slack = 1 + kBodySlack;
  const bool ellipsoid = body.shape == BodyShape::kEllipsoid;
  const std::array<double, 3> radii{body.radii.x, body.radii.y, body.radii.z};
  double reach2 = 0;  // the largest q of the box's points ([m^2]; ellipsoid: [-])
  for (int a = 0; a < 3; ++a)
    reach2 += squared(lattice_.first[a] * body.spacing / (ellipsoid ? radii[a] : 1.0));
  switch (body.shape) {
    case BodyShape::kCube:
    case BodyShape::kBox:
      break;
    case BodyShape::kSphere:
      outer_ = body.radius * body.radius * slack;
      break;
    case BodyShape::kEllipsoid:
      outer_ = slack;
      break;
    case BodyShape::kRod:
    case BodyShape::kTube:
      axis_ = unit_axis(body);
      outer_ = body.radius * body.radius * slack;
      half_ = squared(0.5 * body.length * slack);
      if (body.shape == BodyShape::kTube) inner_ = squared(body.radius - body.wall) * slack;
      break;
  }
  band_ = 1e-11 * (reach2 + std::max({outer_, inner_, half_}));
  bounded_ = std::isfinite(band_) && std::isfinite(length_squared(axis_));
}

BodyRow BodyRows::row(int iy, int iz) const {
  const RowPoints points{lattice_.count[0], lattice_.first[0], body_.spacing};
  const Span all{0, points.n - 1}, none{};
  if (body_.shape == BodyShape::kCube || body_.shape == BodyShape::kBox)
    return runs_of(all, all, none, none);
  if (!bounded_) return runs_of(all, none, none, none);
  const Vec3d d0 = lattice_offset(body_, lattice_, 0, iy, iz);
  const double dy = d0.y, dz = d0.z;
  Span sure = all, maybe = all, hole_sure, hole_maybe;
  auto below = [&](const Quadratic& q, double limit) {
    sure = meet(sure, where_below(q, limit - band_ / 2, band_, points));
    maybe = meet(maybe, where_below(q, limit + band_ / 2, band_, points));
  };
  switch (body_.shape) {
    case BodyShape::kCube:
    case BodyShape::kBox:
      break;
    case BodyShape::kSphere:
      below({dy * dy + dz * dz, 0, 1}, outer_);
      break;
    case BodyShape::kEllipsoid: {
      const double qy = dy / body_.radii.y, qz = dz / body_.radii.z;
      below({qy * qy + qz * qz, 0, 1 / (body_.radii.x * body_.radii.x)}, outer_);
      break;
    }
    case BodyShape::kRod:
    case BodyShape::kTube: {
      const Vec3d& a = axis_;
      // t(x) = t0 + a.x x along the axis; the offset from the axis p0 + v x.
      const double t0 = dy * a.y + dz * a.z;
      below({t0 * t0, t0 * a.x, a.x * a.x}, half_);
      const Vec3d p0 = Vec3d{0, dy, dz} - a * t0, v = Vec3d{1, 0, 0} - a * a.x;
      const Quadratic r2{length_squared(p0), dot(p0, v), length_squared(v)};
      below(r2, outer_);
      if (body_.shape == BodyShape::kTube) {
        hole_sure = where_below(r2, inner_ - band_ / 2, band_, points);
        hole_maybe = where_below(r2, inner_ + band_ / 2, band_, points);
      }
      break;
    }
  }
  return runs_of(maybe, sure, hole_sure, hole_maybe);
}

BodyIndexBox body_indices_near(const BodySpec& b, const BodyLattice& l, const Vec3d& lo,
                               const Vec3d& hi) {
  const std::array<double, 3> c{b.center.x, b.center.y, b.center.z}, from{lo.x, lo.y, lo.z},
      to{hi.x, hi.y, hi.z};
  BodyIndexBox box;
  for (int a = 0; a < 3; ++a) {
    const double n = l.count[a];
    const double i0 = std::floor(l.first[a] + (from[a] - c[a]) / b.spacing) - 2;
    const double i1 = std::ceil(l.first[a] + (to[a] - c[a]) / b.spacing) + 2;
    if (!(i0 <= i1)) {  // an empty box (lo > hi, or the infinities of a body without particles)
      box.lo[a] = 0;
      box.hi[a] = -1;
      continue;
    }
    box.lo[a] = static_cast<int>(std::clamp(i0, 0.0, n));  // clamped before the conversion
    box.hi[a] = static_cast<int>(std::clamp(i1, -1.0, n - 1));
  }
  return box;
}

namespace {

// The first (from_end false) or last inside ix of a row; -1 where there is none.
int end_point(const BodySpec& b, const BodyLattice& l, const BodyRow& row, int iy, int iz,
              bool from_end) {
  for (int k = 0; k < row.count; ++k) {
    const BodyRowRun& run = row.runs[from_end ? row.count - 1 - k : k];
    if (!run.test) return from_end ? run.end - 1 : run.begin;
    for (int j = 0; j < run.end - run.begin; ++j) {
      const int ix = from_end ? run.end - 1 - j : run.begin + j;
      if (inside_shape(b, lattice_offset(b, l, ix, iy, iz))) return ix;
    }
  }
  return -1;
}

}  // namespace

int lowest_layer(const BodySpec& b) {
  const BodyRows rows(b);
  const BodyLattice& l = rows.lattice();
  for (int iz = 0; iz < l.count[2]; ++iz)
    for (int iy = 0; iy < l.count[1]; ++iy)
      if (end_point(b, l, rows.row(iy, iz), iy, iz, false) >= 0) return iz;
  return l.count[2];
}

long long body_particle_count(const BodySpec& b) {
  if (b.shape == BodyShape::kCube) {
    const long long n = b.particles_per_side;
    return n * n * n;
  }
  const BodyRows rows(b);
  const BodyLattice& l = rows.lattice();
  long long n = 0;
  for (int iz = 0; iz < l.count[2]; ++iz)
    for (int iy = 0; iy < l.count[1]; ++iy) {
      const BodyRow row = rows.row(iy, iz);
      for (int r = 0; r < row.count; ++r) {
        const BodyRowRun& run = row.runs[r];
        if (!run.test) n += run.end - run.begin;
        for (int ix = run.begin; run.test && ix < run.end; ++ix)
          n += inside_shape(b, lattice_offset(b, l, ix, iy, iz)) ? 1 : 0;
      }
    }
  return n;
}

BodyExtent body_extent(const BodySpec& b) {
  const BodyRows rows(b);
  const BodyLattice& l = rows.lattice();
  if (b.shape == BodyShape::kCube || b.shape == BodyShape::kBox) {
    const Vec3d h{l.first[0] * b.spacing, l.first[1] * b.spacing, l.first[2] * b.spacing};
    return {b.center - h, b.center + h};
  }
  // Lattice indices of the lowest and highest particle per axis; the offsets are monotonic in them.
  std::array<int, 3> lo{l.count[0], l.count[1], l.count[2]}, hi{-1, -1, -1};
  for (int iz = 0; iz < l.count[2]; ++iz)
    for (int iy = 0; iy < l.count[1]; ++iy) {
      const BodyRow row = rows.row(iy, iz);
      const int first = end_point(b, l, row, iy, iz, false);
      if (first < 0) continue;
      const int last = end_point(b, l, row, iy, iz, true);
      lo = {std::min(lo[0], first), std::min(lo[1], iy), std::min(lo[2], iz)};
      hi = {std::max(hi[0], last), std::max(hi[1], iy), std::max(hi[2], iz)};
    }
  if (hi[0] < 0) {
    const double inf = std::numeric_limits<double>::infinity();
    return {b.center + Vec3d{inf, inf, inf}, b.center - Vec3d{inf, inf, inf}};
  }
  return {b.center + lattice_offset(b, l, lo[0], lo[1], lo[2]),
          b.center + lattice_offset(b, l, hi[0], hi[1], hi[2])};
}

}  // namespace gs
