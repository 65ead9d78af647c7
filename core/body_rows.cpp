// The rows of a body's lattice (core/body_shapes.h BodyRows) and what is counted row by row: the
// particle count, the extent, the lowest layer. Along a row (offsets x = (i - first) s along one
// lattice axis, the other two indices fixed) each limit of inside_shape is a convex quadratic
// q(x) <= limit: |offset|^2 of a sphere, |offset / radii|^2 of an ellipsoid, the squared distance
// from a rod's or tube's axis and the squared axial coordinate. The points where q is more than
// band / 2 below every limit are inside and those more than band / 2 above one are outside,
// whatever the rounding (inside_shape's and ours are some 1e-15 of the scale, band is 1e-11 of
// it); the few between are tested with inside_shape itself, so that a count is exactly the count
// of the points for_each_body_point visited one by one before rows.
#include <algorithm>
#include <cmath>

#include "core/body_shapes.h"

namespace gs {
namespace {

// Indices along a row in [lo, hi]; empty where lo > hi.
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

// A row of n points at x = (i - first) s.
struct RowPoints {
  int n;
  double first, s;
};

// The indices of the row where q(x) <= limit, from the roots by the stable formula: q at a computed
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
  sure = meet(sure, maybe);
  const bool no_hole = hole_maybe.lo > hole_maybe.hi && hole_sure.lo > hole_sure.hi;
  if (no_hole && sure.lo <= sure.hi) {  // tested, sure, tested
    if (maybe.lo < sure.lo) row.runs[row.count++] = {maybe.lo, sure.lo, true};
    row.runs[row.count++] = {sure.lo, sure.hi + 1, false};
    if (sure.hi < maybe.hi) row.runs[row.count++] = {sure.hi + 1, maybe.hi + 1, true};
    return row;
  }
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

double& at(Vec3d& v, int a) {
  return a == 0 ? v.x : a == 1 ? v.y : v.z;
}

double at(const Vec3d& v, int a) {
  return a == 0 ? v.x : a == 1 ? v.y : v.z;
}

}  // namespace

BodyRows::BodyRows(const BodySpec& body, int along)
    : body_(body), lattice_(body_lattice(body)), along_(along) {
  const double slack = 1 + kBodySlack;
  const bool ellipsoid = body.shape == BodyShape::kEllipsoid;
  double reach2 = 0;  // the largest q of the box's points ([m^2]; ellipsoid: [-])
  for (int a = 0; a < 3; ++a)
    reach2 += squared(lattice_.first[a] * body.spacing / (ellipsoid ? at(body.radii, a) : 1.0));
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

BodyRow BodyRows::row(int j, int k) const {
  const int r = along_, u = (r + 1) % 3, w = (r + 2) % 3;
  const RowPoints points{lattice_.count[r], lattice_.first[r], body_.spacing};
  const Span all{0, points.n - 1}, none{};
  if (body_.shape == BodyShape::kCube || body_.shape == BodyShape::kBox)
    return runs_of(all, all, none, none);
  if (!bounded_) return runs_of(all, none, none, none);
  // d0: the row's point at offset 0 along it; du, dw its other coordinates.
  Vec3d d0{0, 0, 0};
  at(d0, u) = (j - lattice_.first[u]) * body_.spacing;
  at(d0, w) = (k - lattice_.first[w]) * body_.spacing;
  const double du = at(d0, u), dw = at(d0, w);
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
      below({du * du + dw * dw, 0, 1}, outer_);
      break;
    case BodyShape::kEllipsoid: {
      const double qu = du / at(body_.radii, u), qw = dw / at(body_.radii, w);
      below({qu * qu + qw * qw, 0, 1 / squared(at(body_.radii, r))}, outer_);
      break;
    }
    case BodyShape::kRod:
    case BodyShape::kTube: {
      const Vec3d& a = axis_;
      const double ar = at(a, r);
      // Along the row (offset x): the axial coordinate t0 + ar x, the offset from the axis p0 + v
      // x.
      const double t0 = dot(d0, a);
      below({t0 * t0, t0 * ar, ar * ar}, half_);
      if (maybe.lo > maybe.hi) return {};  // the row passes beyond an end
      Vec3d e{0, 0, 0};
      at(e, r) = 1;
      const Vec3d p0 = d0 - a * t0, v = e - a * ar;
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

// The lattice indices of point i of row (j, k) along axis r.
std::array<int, 3> point_of(int r, int i, int j, int k) {
  std::array<int, 3> p{};
  p[r] = i;
  p[(r + 1) % 3] = j;
  p[(r + 2) % 3] = k;
  return p;
}

bool inside_at(const BodySpec& b, const BodyLattice& l, const std::array<int, 3>& p) {
  return inside_shape(b, lattice_offset(b, l, p[0], p[1], p[2]));
}

// The first (from_end false) or last inside index of row (j, k) along r; -1 where there is none.
int end_point(const BodySpec& b, const BodyLattice& l, const BodyRow& row, int r, int j, int k,
              bool from_end) {
  for (int n = 0; n < row.count; ++n) {
    const BodyRowRun& run = row.runs[from_end ? row.count - 1 - n : n];
    if (!run.test) return from_end ? run.end - 1 : run.begin;
    for (int m = 0; m < run.end - run.begin; ++m) {
      const int i = from_end ? run.end - 1 - m : run.begin + m;
      if (inside_at(b, l, point_of(r, i, j, k))) return i;
    }
  }
  return -1;
}

// Rows along the lattice's longest axis: the fewest rows, the count and extent in O(rows).
int longest_axis(const BodyLattice& l) {
  return static_cast<int>(std::max_element(l.count.begin(), l.count.end()) - l.count.begin());
}

}  // namespace

int lowest_layer(const BodySpec& b) {
  const BodyRows rows(b);  // rows along x, layer by layer from the bottom
  const BodyLattice& l = rows.lattice();
  for (int iz = 0; iz < l.count[2]; ++iz)
    for (int iy = 0; iy < l.count[1]; ++iy)
      if (end_point(b, l, rows.row(iy, iz), 0, iy, iz, false) >= 0) return iz;
  return l.count[2];
}

long long body_particle_count(const BodySpec& b) {
  if (b.shape == BodyShape::kCube) {
    const long long n = b.particles_per_side;
    return n * n * n;
  }
  const BodyLattice l = body_lattice(b);
  const int r = longest_axis(l), u = (r + 1) % 3, w = (r + 2) % 3;
  const BodyRows rows(b, r);
  long long n = 0;
  for (int k = 0; k < l.count[w]; ++k)
    for (int j = 0; j < l.count[u]; ++j) {
      const BodyRow row = rows.row(j, k);
      for (int m = 0; m < row.count; ++m) {
        const BodyRowRun& run = row.runs[m];
        if (!run.test) n += run.end - run.begin;
        for (int i = run.begin; run.test && i < run.end; ++i)
          n += inside_at(b, l, point_of(r, i, j, k)) ? 1 : 0;
      }
    }
  return n;
}

BodyExtent body_extent(const BodySpec& b) {
  const BodyLattice l = body_lattice(b);
  if (b.shape == BodyShape::kCube || b.shape == BodyShape::kBox) {
    const Vec3d h{l.first[0] * b.spacing, l.first[1] * b.spacing, l.first[2] * b.spacing};
    return {b.center - h, b.center + h};
  }
  const int r = longest_axis(l), u = (r + 1) % 3, w = (r + 2) % 3;
  const BodyRows rows(b, r);
  // Lattice indices of the lowest and highest particle per axis; the offsets are monotonic in them.
  std::array<int, 3> lo = l.count, hi{-1, -1, -1};
  for (int k = 0; k < l.count[w]; ++k)
    for (int j = 0; j < l.count[u]; ++j) {
      const BodyRow row = rows.row(j, k);
      const int first = end_point(b, l, row, r, j, k, false);
      if (first < 0) continue;
      const int last = end_point(b, l, row, r, j, k, true);
      lo[r] = std::min(lo[r], first);
      hi[r] = std::max(hi[r], last);
      lo[u] = std::min(lo[u], j);
      hi[u] = std::max(hi[u], j);
      lo[w] = std::min(lo[w], k);
      hi[w] = std::max(hi[w], k);
    }
  if (hi[0] < 0) {
    return {};  // no particle: the empty box
  }
  return {b.center + lattice_offset(b, l, lo[0], lo[1], lo[2]),
          b.center + lattice_offset(b, l, hi[0], hi[1], hi[2])};
}

}  // namespace gs
