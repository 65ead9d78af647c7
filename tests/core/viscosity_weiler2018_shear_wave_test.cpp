// The implicit viscosity against an analytic flow: a shear wave u_x = U sin(k y) in a periodic box
// decays as exp(-nu k^2 t) (the unsteady Stokes solution; its advection term is zero). Particles
// sit on a lattice, periodic in x, y and z, and only the viscous update runs (positions fixed), so
// the measured rate is that of the Weiler et al. 2018 Laplacian and backward Euler alone.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "core/cpu/openmp_executor.h"
#include "core/viscosity_weiler2018.h"

namespace gs {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Pairs of a periodic lattice: fixed lists of (j, x_i - x_j) by the minimum image.
struct PeriodicPairs {
  const int* j = nullptr;          // (n * 26)
  const double* offset = nullptr;  // (n * 26 * 3)
  int per = 0;
  template <typename Fn>
  void operator()(int i, Fn&& fn) const {
    for (int k = i * per; k < (i + 1) * per; ++k) {
      const double dx = offset[3 * k], dy = offset[3 * k + 1], dz = offset[3 * k + 2];
      fn(j[k], dx, dy, dz, dx * dx + dy * dy + dz * dz);
    }
  }
};

struct WaveResult {
  double rate = 0;        // [1/s] measured decay rate of the sine amplitude
  double cross_flow = 0;  // [-] largest |u_y|, |u_z| over U at the end
};

// A 4 x ny x 4 lattice of spacing s (h = 2 s: the 26 nearest lattice neighbours), one wavelength
// over y, nu k^2 dt = 0.01, 100 steps; returns the fitted decay rate.
WaveResult shear_wave(int ny, bool lattice_scale) {
  const int nx = 4, nz = 4, n = nx * ny * nz;
  const double s = 1e-3, rho = 2230, mu = 1e3, nu = mu / rho, k = 2 * kPi / (ny * s);
  StepParams<double> sp;
  sp.kernel = make_kernel_coeffs<double>(2 * s);
  sp.mass = rho * s * s * s;
  sp.dt = 0.01 / (nu * k * k);
  sp.lo_x = sp.lo_y = sp.lo_z = -1;  // [m] no walls: the box is periodic
  sp.hi_x = sp.hi_y = sp.hi_z = 1;
  const auto index = [&](int a, int b, int c) {
    return ((a + nx) % nx * ny + (b + ny) % ny) * nz + (c + nz) % nz;
  };
  std::vector<int> js;
  std::vector<double> offsets;
  for (int a = 0; a < nx; ++a)
    for (int b = 0; b < ny; ++b)
      for (int c = 0; c < nz; ++c)
        for (int da = -1; da <= 1; ++da)
          for (int db = -1; db <= 1; ++db)
            for (int dc = -1; dc <= 1; ++dc) {
              if (da == 0 && db == 0 && dc == 0) continue;
              js.push_back(index(a + da, b + db, c + dc));
              offsets.insert(offsets.end(), {-da * s, -db * s, -dc * s});
            }
  const PeriodicPairs pairs{js.data(), offsets.data(), 26};
  // Fields: lattice positions, SPH densities (the same on every site), the wave.
  std::vector<double> store(11 * static_cast<std::size_t>(n), 0.0);
  std::vector<std::uint32_t> flags(n, 0);
  ParticleView<double> p;
  p.n = n;
  double* f = store.data();
  for (double** field :
       {&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.density, &p.viscosity, &p.ax, &p.ay, &p.az}) {
    *field = f;
    f += n;
  }
  p.flags = flags.data();
  double rho_sph = sp.mass * poly6(sp.kernel, 0.0);
  pairs(0,
        [&](int, double, double, double, double r2) { rho_sph += sp.mass * poly6(sp.kernel, r2); });
  sp.rho0 = rho_sph;
  if (lattice_scale) sp.weiler_scale = weiler_lattice_scale(sp, s);
  std::vector<double> sine(n);
  for (int a = 0; a < nx; ++a)
    for (int b = 0; b < ny; ++b)
      for (int c = 0; c < nz; ++c) {
        const int i = index(a, b, c);
        p.y[i] = b * s;
        sine[i] = std::sin(k * p.y[i]);
        p.vx[i] = sine[i];  // U = 1 m/s
        p.density[i] = rho_sph;
        p.viscosity[i] = mu;
      }
  std::vector<double> scratch(18 * static_cast<std::size_t>(n));
  std::vector<Sym3> block(n);
  WeilerBuffers w;
  double* next = scratch.data();
  for (Vec3Field<double>* v : {&w.cg.x, &w.cg.b, &w.cg.r, &w.cg.z, &w.cg.d, &w.cg.q}) {
    *v = {next, next + n, next + 2 * n};
    next += 3 * n;
  }
  w.block = block.data();
  WeilerScalars scalars;
  w.scalars = &scalars;
  std::vector<std::uint8_t> fixed(n);
  w.fixed = fixed.data();
  std::vector<double> coeffs(static_cast<std::size_t>(n) * kNeighborCapacity);
  w.pairs = {coeffs.data(), kNeighborCapacity, kNeighborCapacity, 1};
  cpu::OpenMpExecutor exec(1);
  const int steps = 100;
  for (int step = 0; step < steps; ++step) {
    for (int i = 0; i < n; ++i) p.ax[i] = p.ay[i] = p.az[i] = 0;
    const CgResult r =
        viscosity_weiler2018(exec, pairs, p, sp, w, Vec3Field<double>{}, CgSettings{1e-12, 200});
    EXPECT_TRUE(r.converged);
    for (int i = 0; i < n; ++i) {
      p.vx[i] += sp.dt * p.ax[i];
      p.vy[i] += sp.dt * p.ay[i];
      p.vz[i] += sp.dt * p.az[i];
    }
  }
  double projection = 0, norm = 0;
  WaveResult result;
  for (int i = 0; i < n; ++i) {
    projection += p.vx[i] * sine[i];
    norm += sine[i] * sine[i];
    result.cross_flow =
        std::fmax(result.cross_flow, std::fmax(std::fabs(p.vy[i]), std::fabs(p.vz[i])));
  }
  result.rate = -std::log(projection / norm) / (steps * sp.dt);
  return result;
}

// Backward Euler's own decay over the run is ln(1 + nu k^2 dt) / dt = 0.995 nu k^2 (-0.5%); the
// rest of the error is the Laplacian's. Measured with the rest-lattice scale: -1.76% at 16 sites
// per wavelength (k h = 0.79), -0.81% at 32, -0.58% at 64, tending to the time step's -0.5%; with
// the continuum factor 10 the wave decays 36% too slowly at every resolution (26 neighbours).
TEST(ViscosityWeiler2018ShearWave, DecaysAtTheAnalyticViscousRate) {
  for (const bool lattice_scale : {false, true})
    for (const int ny : {16, 32, 64}) {
      const double s = 1e-3, nu = 1e3 / 2230, k = 2 * kPi / (ny * s);
      const double analytic = nu * k * k;
      const WaveResult r = shear_wave(ny, lattice_scale);
      const double error = r.rate / analytic - 1;
      std::printf(
          "  %s, %d sites per wavelength (k h = %.3f): rate %.5g 1/s, analytic %.5g, "
          "error %+.2f%%\n",
          lattice_scale ? "lattice scale" : "factor 10", ny, k * 2 * s, r.rate, analytic,
          100 * error);
      EXPECT_LT(r.cross_flow, 1e-9);
      if (lattice_scale) {
        EXPECT_LT(std::fabs(error), ny == 16 ? 0.025 : 0.01) << ny;
      }
    }
}

}  // namespace
}  // namespace gs
