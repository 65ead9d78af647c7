// Convergence in resolution: a cube of glass of fixed side L at n particles per side (spacing
// L / n, h = smoothing_length_ratio * spacing, mass and conduction factor scaled with them as
// core/step_params.cpp does) holds the slowest conduction mode T = T0 + A cos(pi x / L), whose
// free faces carry no flux, so that it decays at D (pi / L)^2. The SPH rate of (2.18) on that
// lattice, projected onto the mode, approaches a limit at first order in 1 / n: a kernel support
// under each face misses the neighbours beyond it (a boundary layer of width h ~ L / n). The limit
// is the continuum's only when h spans enough lattice spacings: the (h^2 / 22) factor is the
// continuous kernel integral, and the lattice sum differs from it by a fixed fraction at a fixed
// ratio h / spacing, +5 % at the default 2 (docs/accuracy.md, "Convergence"). The measured orders
// are printed and recorded.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "backends/backends.h"
#include "core/density_sph.h"
#include "core/initial_state.h"
#include "test_cloud.h"
#include "test_terms.h"

namespace gs {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSide = 0.012;  // [m] the cube's side L: particles fill cells of spacing L / n

// The mode's decay rate the SPH conduction gives at n particles per side, over D (pi / L)^2.
double relative_mode_rate(int n, double ratio) {
  SimulationSetup s;
  s.body.spacing = kSide / n;
  s.physics.heat_model = HeatModel::kSi;
  s.physics.smoothing_length_ratio = ratio;
  const StepParams<double> sp = make_step_params<double>(s, rest_density(s));
  const double sp_s = s.body.spacing, lo = 0.01;
  std::vector<Vec3d> pos;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        pos.push_back({lo + (i + 0.5) * sp_s, lo + (j + 0.5) * sp_s, lo + (k + 0.5) * sp_s});
  test::TestCloud<double> cloud(pos, {0, 0, 0}, {2 * lo + kSide, 2 * lo + kSide, 2 * lo + kSide},
                                support_radius(s), 400);
  const ParticleView<double> p = cloud.view();
  std::vector<double> mode(p.n);
  for (int i = 0; i < p.n; ++i) {
    mode[i] = std::cos(kPi * (p.x[i] - lo) / kSide);
    p.temperature[i] = 1000 + 10 * mode[i];
  }
  // -<dT/dt, mode> / <T - T0, mode>: the rate of the mode's amplitude.
  double rate_dot = 0, amplitude_dot = 0;
  for (int i = 0; i < p.n; ++i) {
    rate_dot += test::conduction_change(cloud.neighbors(), p, sp, i) / s.solver.dt * mode[i];
    amplitude_dot += 10 * mode[i] * mode[i];
  }
  const double diffusivity =
      s.material.conductivity / (s.material.density * s.material.heat_capacity);
  return -rate_dot / amplitude_dot / (diffusivity * kPi * kPi / (kSide * kSide));
}

// The same mode in the whole simulation (backends' CPU step, double): conduction on, air cooling,
// gravity, viscosity, surface tension and tools off, the pressure so soft (c = 0.01 m/s) that no
// particle moves by more than 1e-3 spacings (checked); the mode's amplitude decays over 500 steps
// of 2 us and its rate, -ln(a(t) / a(0)) / t, over D (pi / L)^2. Conductivity raised to D = 4e-3
// m^2/s so that the mode decays by a quarter in 1 ms.
double simulated_relative_mode_rate(int n) {
  SimulationSetup s;
  s.body.particles_per_side = n;
  s.body.spacing = kSide / n;
  s.body.center = {0, 0, 0.02};
  s.body.holder.kind = HolderKind::kNone;
  s.physics.gravity = false;
  s.physics.viscosity = false;
  s.physics.surface_tension = false;
  s.physics.tweezers = false;
  s.physics.speed_of_sound = 0.01;
  s.physics.air_heat_transfer = 0;
  const double diffusivity = 4e-3;  // [m^2/s]
  s.material.conductivity = diffusivity * s.material.density * s.material.heat_capacity;
  s.solver.dt = 2e-6;
  s.solver.precision = Precision::kDouble;
  s.solver.backend = BackendKind::kCpu;
  s.solver.threads = 1;
  const std::unique_ptr<Simulation> sim = make_simulation(s);
  const double lo = s.body.center.x - 0.5 * kSide;
  // The mode's amplitude in a snapshot, by each particle's own place (the snapshot's order).
  auto amplitude = [&](const Snapshot& snap) {
    const std::vector<double>& x = snap.find("position")->f64;
    const std::vector<double>& t = snap.find("temperature")->f64;
    double dot = 0, norm = 0;
    for (int i = 0; i < snap.count; ++i) {
      const double c = std::cos(kPi * (x[3 * i] - lo) / kSide);
      dot += (t[i] - 1000) * c;
      norm += c * c;
    }
    return dot / norm;
  };
  Snapshot start = sim->snapshot();
  {
    const std::vector<double>& x = start.find("position")->f64;
    std::vector<double>* t = nullptr;
    for (SnapshotField& f : start.fields)
      if (f.name == "temperature") t = &f.f64;
    for (int i = 0; i < start.count; ++i)
      (*t)[i] = 1000 + 10 * std::cos(kPi * (x[3 * i] - lo) / kSide);
  }
  sim->restore(start);
  const int steps = 500;
  for (int k = 0; k < steps; ++k) sim->step({});
  // The soft pressure only accelerates from rest: the final speed bounds the distance moved.
  EXPECT_LT(sim->stats().max_speed * steps * s.solver.dt, 1e-3 * s.body.spacing);
  const double rate =
      -std::log(amplitude(sim->snapshot()) / amplitude(start)) / (steps * s.solver.dt);
  return rate / (diffusivity * kPi * kPi / (kSide * kSide));
}

// Observed order of errors e(n), e(2n).
double order(double coarse, double fine) {
  return std::log2(coarse / fine);
}

// At h = 4 spacings the lattice sum is within 0.5 % of the kernel integral: the error against the
// continuum falls at first order.
TEST(ResolutionConvergence, ConductionModeRateIsFirstOrderInParticlesPerSide) {
  const int sides[] = {12, 24, 48};
  double error[3];
  for (int k = 0; k < 3; ++k) error[k] = relative_mode_rate(sides[k], 4.0) - 1;
  for (int k = 0; k < 2; ++k) {
    const double p = order(error[k], error[k + 1]);
    std::printf(
        "h = 4 spacings: %d per side: mode rate error %+.4f; %d per side: %+.4f; order "
        "%.3f\n",
        sides[k], error[k], sides[k + 1], error[k + 1], p);
    RecordProperty("order_" + std::to_string(k), std::to_string(p));
    EXPECT_GT(p, 0.85);
    EXPECT_LT(p, 1.25);
  }
}

// Richardson extrapolation of errors at n, 2n, 4n particles per side: the order from the
// differences, the limit from the finest two. Prints and records both and checks first-order
// convergence to a limit 5 % above the continuum's.
void expect_first_order_to_five_percent_fast(const char* what, const int (&sides)[3],
                                             const double (&error)[3]) {
  const double p = order(error[0] - error[1], error[1] - error[2]);
  const double limit = error[2] + (error[2] - error[1]) / (std::pow(2.0, p) - 1);
  std::printf(
      "%s: %d, %d, %d per side: mode rate errors %+.4f, %+.4f, %+.4f; order %.3f, limit "
      "%+.4f\n",
      what, sides[0], sides[1], sides[2], error[0], error[1], error[2], p, limit);
  ::testing::Test::RecordProperty("order", std::to_string(p));
  ::testing::Test::RecordProperty("limit", std::to_string(limit));
  EXPECT_GT(p, 0.85);
  EXPECT_LT(p, 1.35);
  EXPECT_NEAR(limit, 0.05, 0.01);
}

// At the default h = 2 spacings the rate still converges at first order, but to a limit 5 % above
// the continuum's: the known non-convergence of fixed-ratio SPH.
TEST(ResolutionConvergence, AtTheDefaultSupportTheModeRateConvergesFivePercentFast) {
  const int sides[] = {8, 16, 32};
  double error[3];
  for (int k = 0; k < 3; ++k) error[k] = relative_mode_rate(sides[k], 2.0) - 1;
  expect_first_order_to_five_percent_fast("h = 2 spacings", sides, error);
}

// The step itself converges as its conduction term does: first order to the same limit.
TEST(ResolutionConvergence, TheSimulatedModeRateConvergesAtFirstOrderToo) {
  const int sides[] = {6, 12, 24};
  double error[3];
  for (int k = 0; k < 3; ++k) error[k] = simulated_relative_mode_rate(sides[k]) - 1;
  expect_first_order_to_five_percent_fast("simulated, h = 2 spacings", sides, error);
}

}  // namespace
}  // namespace gs
