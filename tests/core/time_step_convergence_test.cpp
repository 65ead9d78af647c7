// Symplectic Euler (core/integrate_symplectic_euler.h) is first order in time: at a fixed end
// time, the velocity error against a run at a 32 times smaller step halves with the step. A small
// hot body sagging under gravity with every force on (pressure, viscosity, surface tension) and no
// tools, whose grip and switching would not be smooth in time; heat in SI rates (the thesis's
// per-step increments change the physics with dt). Double precision, so rounding stays far below
// the error. The measured orders are printed and recorded (docs/accuracy.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "backends/backends.h"
#include "core/thesis_scenes.h"

namespace gs {
namespace {

constexpr double kEndTime = 4e-3;  // [s]

std::vector<double> velocity_at_end(double dt) {
  Scene sc = bench_scene(6);
  sc.tools.clear();
  sc.heat_passes.clear();
  // The thesis preset's heat increments are per step: only the SI rates are the same physics at
  // every dt.
  sc.setup.physics.heat_model = HeatModel::kSi;
  sc.setup.solver.dt = dt;
  sc.setup.solver.precision = Precision::kDouble;
  sc.setup.solver.backend = BackendKind::kCpu;
  sc.setup.solver.threads = 1;
  const std::unique_ptr<Simulation> sim = make_simulation(sc.setup);
  const long long steps = std::llround(kEndTime / dt);
  for (long long s = 0; s < steps; ++s) sim->step(sc.commands_at(sim->time() + dt));
  return sim->snapshot().find("velocity")->f64;
}

double rms_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum / double(a.size() / 3));
}

TEST(TimeStepConvergence, SymplecticEulerVelocityErrorIsFirstOrder) {
  const double dt = bench_scene(6).setup.solver.dt;
  const std::vector<double> reference = velocity_at_end(dt / 32);
  const double factors[] = {1.0, 0.5, 0.25};
  std::vector<double> error;
  for (double f : factors) error.push_back(rms_difference(velocity_at_end(dt * f), reference));
  for (std::size_t k = 0; k + 1 < error.size(); ++k) {
    // Against a reference at dt/32 rather than the exact answer, an exactly first-order error
    // e ~ (f - 1/32) dt reads as order log2((1 - 1/32) / (1/2 - 1/32)) = 1.05 for dt and dt/2,
    // and 1.10 for dt/2 and dt/4.
    const double expected = std::log2((factors[k] - 1.0 / 32) / (factors[k + 1] - 1.0 / 32));
    const double order = std::log2(error[k] / error[k + 1]);
    std::printf(
        "dt %.3g s: velocity error %.4g m/s; dt %.3g s: %.4g m/s; order %.3f (first "
        "order reads %.3f)\n",
        dt * factors[k], error[k], dt * factors[k + 1], error[k + 1], order, expected);
    RecordProperty("order_" + std::to_string(k), std::to_string(order));
    EXPECT_NEAR(order, expected, 0.1);
  }
}

}  // namespace
}  // namespace gs
