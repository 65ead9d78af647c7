#include "analysis/shape_error.h"

#include <algorithm>
#include <cmath>

#include "analysis/point_grid.h"
#include "core/error.h"
#include "core/kernels_muller2003.h"

namespace gs::analysis {
namespace {

Vec3d lowest(const std::vector<Vec3d>& p) {
  Vec3d lo = p.front();
  for (const Vec3d& x : p) lo = {std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)};
  return lo;
}
Vec3d highest(const std::vector<Vec3d>& p) {
  Vec3d hi = p.front();
  for (const Vec3d& x : p) hi = {std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z)};
  return hi;
}

// How far each point of `from` lies outside `body`: 0 where body's volume fraction there is at
// least 1/2, else the distance to body's nearest particle.
std::vector<double> distances_outside(const BodyCloud& from, const BodyCloud& body) {
  const PointGrid grid(body.position, body.h);
  const KernelCoeffs<double> k = make_kernel_coeffs<double>(body.h);
  std::vector<double> out(from.position.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    double phi = 0;
    grid.within(from.position[i], [&](int j, double r2) { phi += body.volume[j] * poly6(k, r2); });
    out[i] = phi >= 0.5 ? 0.0 : std::sqrt(grid.nearest2(from.position[i]));
  }
  return out;
}

}  // namespace

ShapeGrid common_grid(const BodyCloud& a, const BodyCloud& b) {
  if (a.position.empty() || b.position.empty())
    throw InputError("a body without particles has no shape to compare");
  ShapeGrid g;
  g.spacing = std::min(a.spacing, b.spacing) / 4;
  const Vec3d lo = lowest(a.position), hi = highest(a.position);
  const Vec3d lo_b = lowest(b.position), hi_b = highest(b.position);
  // One node spacing beyond the kernels' reach, so phi is 0 on the grid's faces.
  Vec3d lo_all{std::min(lo.x, lo_b.x), std::min(lo.y, lo_b.y), std::min(lo.z, lo_b.z)};
  Vec3d hi_all{std::max(hi.x, hi_b.x), std::max(hi.y, hi_b.y), std::max(hi.z, hi_b.z)};
  while (true) {
    const double pad = std::max(a.h, b.h) + 2 * g.spacing;
    g.lo = lo_all - Vec3d{pad, pad, pad};
    const Vec3d span = hi_all - lo_all + Vec3d{2 * pad, 2 * pad, 2 * pad};
    g.dims = {int(std::ceil(span.x / g.spacing)) + 1, int(std::ceil(span.y / g.spacing)) + 1,
              int(std::ceil(span.z / g.spacing)) + 1};
    if (static_cast<long long>(g.nodes()) <= kMaxShapeGridNodes) return g;
    g.spacing *= 1.25;
  }
}

std::vector<float> volume_fraction(const ShapeGrid& g, const BodyCloud& c) {
  std::vector<float> phi(g.nodes(), 0.0f);
  const KernelCoeffs<double> k = make_kernel_coeffs<double>(c.h);
  const int reach = int(std::ceil(c.h / g.spacing));
  for (std::size_t j = 0; j < c.position.size(); ++j) {
    const Vec3d u = (c.position[j] - g.lo) * (1.0 / g.spacing);
    const int cx = int(std::lround(u.x)), cy = int(std::lround(u.y)), cz = int(std::lround(u.z));
    for (int z = cz - reach; z <= cz + reach; ++z)
      for (int y = cy - reach; y <= cy + reach; ++y)
        for (int x = cx - reach; x <= cx + reach; ++x) {
          const Vec3d r = g.lo + Vec3d{double(x), double(y), double(z)} * g.spacing - c.position[j];
          const double w = poly6(k, r.x * r.x + r.y * r.y + r.z * r.z);
          if (w > 0) phi[g.index(x, y, z)] += float(c.volume[j] * w);
        }
  }
  return phi;
}

ShapeError shape_error(const BodyCloud& a, const BodyCloud& b) {
  const ShapeGrid g = common_grid(a, b);
  const std::vector<float> phi_a = volume_fraction(g, a), phi_b = volume_fraction(g, b);
  ShapeError e;
  e.grid_spacing = g.spacing;
  e.grid_nodes = g.dims;
  double sum2 = 0;
  std::size_t union_nodes = 0;
  for (std::size_t i = 0; i < phi_a.size(); ++i) {
    const double d = double(phi_a[i]) - phi_b[i];
    e.fraction_linf = std::max(e.fraction_linf, std::abs(d));
    if (std::max(phi_a[i], phi_b[i]) >= 0.5f) {
      sum2 += d * d;
      ++union_nodes;
    }
  }
  e.fraction_l2 = union_nodes ? std::sqrt(sum2 / double(union_nodes)) : 0.0;
  const std::vector<double> a_out = distances_outside(a, b), b_out = distances_outside(b, a);
  double sum = 0;
  for (const std::vector<double>* d : {&a_out, &b_out})
    for (double x : *d) {
      e.hausdorff = std::max(e.hausdorff, x);
      sum += x;
    }
  e.mean_distance = sum / double(a_out.size() + b_out.size());
  return e;
}

}  // namespace gs::analysis
