// The implicit viscosity in the CPU simulation (physics.viscosity.solver: implicit): a body at
// 1e6 Pa s keeps its shape for simulated seconds at a dt that the explicit solver is refused at
// (its limit is 6e-10 s there), while at 10 Pa s the same body slumps; 1 and 2 threads and a
// resumed run give the same bits; the solve statistics reach StepStats.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "core/cpu/simulation_cpu.h"
#include "core/error.h"
#include "core/thesis_scenes.h"

namespace gs {
namespace {

// The temperature at which the VFT curve of the default borosilicate gives mu.
double vft_temperature(const MaterialSpec& m, double mu) {
  return m.vft_t0 + m.vft_b / (std::log10(mu) - m.vft_a);
}

// A side^3 cube at mu on a holder (its bottom layer fixed), heat off, gravity on, implicit
// viscosity. (A free body resting on the floor sinks into it: the box's walls clamp positions after
// the solve, so the viscous body's weight is carried only by its lowest layer's clamp; contact
// inside the solve is future work.)
SimulationSetup resting_cube(double mu, int side, double dt) {
  SimulationSetup s;
  s.body.particles_per_side = side;
  s.body.holder.kind = HolderKind::kBottomLayer;
  s.body.temperature = vft_temperature(s.material, mu);
  s.body.center = {0, 0, 0.01};
  s.physics.domain_min = {-0.02, -0.02, 0};
  s.physics.domain_max = {0.02, 0.02, 0.04};
  s.physics.heat = false;
  s.physics.surface_tension = false;
  s.physics.tweezers = false;
  s.physics.viscosity_min = 1e-1;
  s.physics.viscosity_max = 1e12;
  s.physics.freeze_viscosity = 1e12;
  s.physics.viscosity_solver = ViscositySolver::kImplicit;
  s.solver.dt = dt;
  s.solver.backend = BackendKind::kCpu;
  s.solver.threads = 1;
  return s;
}

// Height and width of the body (extent of the positions along z and x).
struct Extent {
  double height = 0, width = 0;
};
Extent extent(const Snapshot& s) {
  const SnapshotField* x = s.find("position");
  const auto at = [&](std::size_t k) { return x->f32.empty() ? x->f64[k] : double(x->f32[k]); };
  double zlo = 1e9, zhi = -1e9, xlo = 1e9, xhi = -1e9;
  for (int i = 0; i < s.count; ++i) {
    const std::size_t k = 3 * static_cast<std::size_t>(i);
    xlo = std::min(xlo, at(k));
    xhi = std::max(xhi, at(k));
    zlo = std::min(zlo, at(k + 2));
    zhi = std::max(zhi, at(k + 2));
  }
  return {zhi - zlo, xhi - xlo};
}

void run(Simulation& sim, long long steps) {
  for (long long k = 0; k < steps; ++k) sim.step({});
}

constexpr double kDt = 2e-4;  // [s] near the sound limit 0.4 h / c = 2.7e-4 s

TEST(ImplicitViscosity, ExplicitSolverIsRefusedAtTheImplicitTimeStep) {
  SimulationSetup s = resting_cube(1e6, 6, kDt);
  s.physics.viscosity_solver = ViscositySolver::kExplicit;
  try {
    cpu::make_simulation(s);
    FAIL() << "the explicit solver accepted dt = " << kDt << " s at 1e6 Pa s";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("viscous"), std::string::npos) << e.what();
  }
}

// The holding test over `duration` simulated seconds: a 6^3 body at 1e6 Pa s keeps its height and
// width within 2% (the WCSPH compression under its weight is 0.5%), at 10 Pa s it sags by more
// than 10%.
void expect_holds_shape_at_a_million(double duration) {
  const long long steps = std::llround(duration / kDt);
  for (const double mu : {1e6, 1e1}) {
    std::unique_ptr<Simulation> sim = cpu::make_simulation(resting_cube(mu, 6, kDt));
    const Extent before = extent(sim->snapshot());
    run(*sim, steps);
    const Extent after = extent(sim->snapshot());
    const StepStats st = sim->stats();
    std::printf("  %.2f s at mu %.0e Pa s: height %.3f -> %.3f mm, width %.3f -> %.3f mm; %s\n",
                duration, mu, 1e3 * before.height, 1e3 * after.height, 1e3 * before.width,
                1e3 * after.width, describe(st.viscosity_solve).c_str());
    EXPECT_EQ(st.viscosity_solve.solves, steps);
    EXPECT_EQ(st.viscosity_solve.unconverged, 0);
    EXPECT_TRUE(std::isfinite(st.kinetic_energy));
    if (mu > 1e5) {
      EXPECT_NEAR(after.height, before.height, 0.02 * before.height);
      EXPECT_NEAR(after.width, before.width, 0.02 * before.width);
    } else {
      EXPECT_LT(after.height, 0.9 * before.height);  // 10 Pa s slumps: the test has teeth
    }
  }
}

TEST(ImplicitViscosity, BodyAtAMillionPascalSecondsHoldsItsShapeForATenthOfASecond) {
  expect_holds_shape_at_a_million(0.1);
}

// Simulated seconds: a minute on two cores, under the slow label (GLASSSIM_SLOW_TESTS=1).
TEST(ImplicitViscosity, BodyAtAMillionPascalSecondsHoldsItsShapeForASecond) {
  const char* slow = std::getenv("GLASSSIM_SLOW_TESTS");
  if (!slow || std::string(slow) != "1")
    GTEST_SKIP() << "scene test: set GLASSSIM_SLOW_TESTS=1 (ctest -L slow)";
  expect_holds_shape_at_a_million(1.0);
}

void expect_same_bits(const Snapshot& a, const Snapshot& b) {
  ASSERT_EQ(a.fields.size(), b.fields.size());
  for (std::size_t k = 0; k < a.fields.size(); ++k) {
    const SnapshotField &fa = a.fields[k], &fb = b.fields[k];
    ASSERT_EQ(fa.name, fb.name);
    ASSERT_EQ(fa.f32.size(), fb.f32.size());
    // An empty field has no data pointer, and memcmp may not be given a null one (UBSan).
    if (!fa.f32.empty()) {
      EXPECT_EQ(std::memcmp(fa.f32.data(), fb.f32.data(), fa.f32.size() * sizeof(float)), 0)
          << fa.name;
    }
    EXPECT_EQ(fa.u32, fb.u32) << fa.name;
  }
}

// The benchmark scene (every module on, burner and tweezers) at 11^3 particles with the implicit
// solver across the VFT range: two reduction chunks, loops above the parallel threshold.
Scene implicit_bench_scene(int threads) {
  Scene sc = bench_scene(11);
  sc.setup.body.temperature = 1500;  // 85 Pa s, above the explicit solver's clamp of 25
  sc.setup.physics.viscosity_solver = ViscositySolver::kImplicit;
  sc.setup.physics.viscosity_max = 1e8;
  sc.setup.physics.freeze_viscosity = 1e9;
  sc.setup.solver.threads = threads;
  sc.setup.solver.backend = BackendKind::kCpu;
  return sc;
}

void run_scene(Simulation& sim, const Scene& sc, long long steps) {
  for (long long k = 0; k < steps; ++k) sim.step(sc.commands_at(sim.time() + sc.setup.solver.dt));
}

TEST(ImplicitViscosity, OneAndTwoThreadsAndAResumedRunGiveTheSameBits) {
  const Scene one = implicit_bench_scene(1), two = implicit_bench_scene(2);
  std::unique_ptr<Simulation> a = cpu::make_simulation(one.setup);
  std::unique_ptr<Simulation> b = cpu::make_simulation(two.setup);
  // a passes a restart point (a dump) at step 15 where b is snapshotted and resumed.
  run_scene(*a, one, 15);
  a->mark_restart_point();
  run_scene(*a, one, 15);
  run_scene(*b, two, 15);
  // Resume b from its own snapshot (warm start included) in a fresh simulation.
  std::unique_ptr<Simulation> c = cpu::make_simulation(two.setup);
  c->restore(b->snapshot());
  run_scene(*c, two, 15);
  const Snapshot sa = a->snapshot(), sc = c->snapshot();
  ASSERT_NE(sa.find("viscosity_warm_start"), nullptr);
  expect_same_bits(sa, sc);
  EXPECT_GT(a->stats().viscosity_solve.iterations, 0);
  EXPECT_GT(a->stats().max_speed, 1e-4);  // it moved: the bit identity is not of a still state
}

}  // namespace
}  // namespace gs
