#include "analysis/temperature_error.h"

#include <algorithm>
#include <cmath>

#include "analysis/point_grid.h"
#include "core/kernels_muller2003.h"

namespace gs::analysis {
namespace {

struct Interpolant {
  const BodyCloud& cloud;
  PointGrid grid;
  KernelCoeffs<double> k;

  explicit Interpolant(const BodyCloud& c)
      : cloud(c), grid(c.position, c.h), k(make_kernel_coeffs<double>(c.h)) {}

  // false where x is outside every particle's support.
  bool at(const Vec3d& x, double& t) const {
    double weight = 0, sum = 0;
    grid.within(x, [&](int j, double r2) {
      const double w = cloud.volume[j] * poly6(k, r2);
      weight += w;
      sum += w * cloud.temperature[j];
    });
    if (weight <= 0) return false;
    t = sum / weight;
    return true;
  }
};

}  // namespace

TemperatureError temperature_error(const BodyCloud& a, const BodyCloud& b) {
  TemperatureError e;
  if (a.temperature.empty() || b.temperature.empty()) return e;
  e.available = true;
  const Interpolant ta(a), tb(b);
  double sum = 0, sum2 = 0;
  for (const BodyCloud* points : {&a, &b})
    for (const Vec3d& x : points->position) {
      double va = 0, vb = 0;
      if (!ta.at(x, va) || !tb.at(x, vb)) {
        ++e.outside;
        continue;
      }
      const double d = vb - va;
      sum += d;
      sum2 += d * d;
      e.linf = std::max(e.linf, std::abs(d));
      ++e.compared;
    }
  if (e.compared > 0) {
    e.mean = sum / e.compared;
    e.l2 = std::sqrt(sum2 / e.compared);
  }
  return e;
}

}  // namespace gs::analysis
