// The adaptive dt (solver.dt: auto, core/time_step.h): each step's dt is dt_safety times the
// tightest stability limit at the motion the last step left; the CPU gives the same bits on 1 and 2
// threads and after a resume; a limit below dt_min stops the run naming it; validate refuses what
// cannot work.
#include "core/time_step.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "analysis/body_cloud.h"
#include "analysis/shape_error.h"
#include "core/cpu/simulation_cpu.h"
#include "core/error.h"
#include "core/initial_state.h"
#include "core/thesis_scenes.h"

namespace gs {
namespace {

// The bench scene at 12^3 (1,728 particles: two reduction chunks, loops above the executor's
// parallel threshold), hot, implicit viscosity over the VFT range, SI heat, burner and tweezers
// pulling.
Scene adaptive_scene(int threads) {
  Scene sc = bench_scene(12);
  sc.setup.body.temperature = 1200;
  sc.setup.physics.viscosity_solver = ViscositySolver::kImplicit;
  sc.setup.physics.viscosity_max = 1e4;
  sc.setup.physics.heat_model = HeatModel::kSi;  // the thesis's per-step constants need a fixed dt
  sc.setup.solver.dt_auto = true;
  sc.setup.solver.threads = threads;
  sc.setup.solver.backend = BackendKind::kCpu;
  return sc;
}

void run(Simulation& sim, const Scene& sc, int steps) {
  for (int s = 0; s < steps; ++s) sim.step(sc.commands_at(sim.time() + sim.next_dt()));
}

void expect_same_bits(const Snapshot& a, const Snapshot& b) {
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.max_acceleration, b.max_acceleration);
  ASSERT_EQ(a.fields.size(), b.fields.size());
  for (std::size_t k = 0; k < a.fields.size(); ++k) {
    const SnapshotField &fa = a.fields[k], &fb = b.fields[k];
    ASSERT_EQ(fa.f32.size(), fb.f32.size()) << fa.name;
    if (!fa.f32.empty()) {
      EXPECT_EQ(std::memcmp(fa.f32.data(), fb.f32.data(), fa.f32.size() * sizeof(float)), 0)
          << fa.name;
    }
    EXPECT_EQ(fa.u32, fb.u32) << fa.name;
  }
}

TEST(AdaptiveDt, OneAndTwoThreadsGiveTheSameBits) {
  const Scene one = adaptive_scene(1), two = adaptive_scene(2);
  cpu::CpuSimulation<float> a(one.setup), b(two.setup);
  run(a, one, 40);
  run(b, two, 40);
  expect_same_bits(a.snapshot(), b.snapshot());
  EXPECT_EQ(a.time_steps().sum_dt, b.time_steps().sum_dt);
  EXPECT_LT(a.time_steps().min_dt, a.time_steps().max_dt);  // the dt did adapt
  std::printf("  %s\n", a.time_steps().describe().c_str());
}

TEST(AdaptiveDt, AResumedRunContinuesBitIdentically) {
  const Scene sc = adaptive_scene(2);
  cpu::CpuSimulation<float> whole(sc.setup), first(sc.setup), resumed(sc.setup);
  run(whole, sc, 20);
  whole.mark_restart_point();  // a dump where `first` is snapshotted
  run(whole, sc, 20);
  run(first, sc, 20);
  const Snapshot middle = first.snapshot();
  EXPECT_GT(middle.max_acceleration, 0);
  resumed.restore(middle);
  run(resumed, sc, 20);
  expect_same_bits(whole.snapshot(), resumed.snapshot());
}

// A free body falls with nothing but pressure and gravity: the sound limit 0.4 h / (c + v_max)
// sets the first step at rest exactly; later ones take the tighter of it at the largest speed and
// the body force limit 0.25 sqrt(h / a_max) at the largest acceleration (the lattice's surface
// pulls inward at first). No viscosity: it would damp the sound limit (below).
SimulationSetup falling_body() {
  SimulationSetup s;
  s.body.particles_per_side = 6;
  s.body.holder.kind = HolderKind::kNone;
  s.physics.heat = false;
  s.physics.surface_tension = false;
  s.physics.viscosity = false;
  s.solver.dt_auto = true;
  s.solver.backend = BackendKind::kCpu;
  return s;
}

TEST(AdaptiveDt, TheLimitsAtTheLargestSpeedAndAccelerationSetTheStep) {
  const SimulationSetup s = falling_body();
  cpu::CpuSimulation<double> sim(s);
  const double h = support_radius(s), c = s.physics.speed_of_sound;
  EXPECT_EQ(sim.next_dt(), s.solver.dt_safety * 0.4 * h / c);
  for (int k = 0; k < 30; ++k) sim.step({});
  const double v = sim.stats().max_speed, a = sim.snapshot().max_acceleration;
  EXPECT_GT(v, 0.5 * 9.81 * sim.time());
  EXPECT_GT(a, 9.0);
  const double sound = 0.4 * h / (c + v), force = 0.25 * std::sqrt(h / std::max(a, 9.81));
  EXPECT_NEAR(sim.next_dt(), s.solver.dt_safety * std::min(sound, force), 1e-12);
  const TimeStepRecord& r = sim.time_steps();
  long long counted = 0;
  for (const auto& [name, steps] : r.governed) {
    EXPECT_TRUE(name == "sound (CFL)" || name == "body force") << name;
    counted += steps;
  }
  EXPECT_EQ(counted, 30);
  EXPECT_EQ(r.governed[0].first, "sound (CFL)");
  EXPECT_EQ(r.max_dt, s.solver.dt_safety * 0.4 * h / c);
  EXPECT_LT(r.min_dt, r.max_dt);
  EXPECT_NEAR(r.sum_dt, sim.time(), 1e-15);
}

TEST(AdaptiveDt, DtMaxCapsTheStep) {
  SimulationSetup s = falling_body();
  s.solver.dt_max = 1e-5;
  cpu::CpuSimulation<float> sim(s);
  for (int k = 0; k < 5; ++k) sim.step({});
  EXPECT_EQ(sim.time_steps().max_dt, 1e-5);
  EXPECT_EQ(sim.time_steps().governed[0].first, "dt_max");
}

// A landing time 2.5 steps ahead: one full step, then half of the remaining 1.5 steps (no sliver
// of 0.5 steps), then the step that ends on it, exactly. Steps of dt_max: the implicit viscosity
// keeps the body's motion smooth and lifts the sound limit above it.
TEST(AdaptiveDt, StepsLandOnTheLandingTimeExactly) {
  SimulationSetup s = falling_body();
  s.physics.viscosity = true;
  s.physics.viscosity_solver = ViscositySolver::kImplicit;
  s.solver.dt_max = s.solver.dt_safety * 0.4 * support_radius(s) / s.physics.speed_of_sound;
  cpu::CpuSimulation<double> sim(s);
  const double first = sim.next_dt(), landing = 2.5 * first;
  sim.set_landing(landing);
  while (sim.time() < landing) sim.step({});
  EXPECT_EQ(sim.time(), landing);
  EXPECT_EQ(sim.step_index(), 3);
  const TimeStepRecord& r = sim.time_steps();
  EXPECT_EQ(r.max_dt, first);
  EXPECT_GT(r.min_dt, 0.7 * first);  // both landing steps take about 0.75 of a step
  ASSERT_EQ(r.governed.size(), 2u);
  EXPECT_EQ(r.governed[1], (std::pair<std::string, long long>{"landing", 2}));
  // Past the landing time the limits alone set the step again.
  EXPECT_GT(sim.next_dt(), 0.9 * first);
}

TEST(AdaptiveDt, ALimitBelowDtMinStopsTheRunNamingItAndTheRemedy) {
  SimulationSetup s = falling_body();
  const double at_rest = s.solver.dt_safety * 0.4 * support_radius(s) / s.physics.speed_of_sound;
  s.solver.dt_min = 0.999 * at_rest;  // v_max > 0.001 c = 3 mm/s is too fast
  cpu::CpuSimulation<float> sim(s);
  std::string message;
  try {
    for (int k = 0; k < 100; ++k) sim.step({});
  } catch (const RunError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find(" limit needs dt = "), std::string::npos) << message;
  EXPECT_NE(message.find("below solver.dt_min"), std::string::npos) << message;
  EXPECT_NE(message.find("lower solver.dt_min"), std::string::npos) << message;
  EXPECT_EQ(message.rfind("step ", 0), 0u) << message;
}

// An 8^3 cube of glass on its rod at a constant viscosity, surface tension on, stepped for 0.1 s.
struct ViscousCube {
  double mean_dt = 0;  // [s] what it took
  double kinetic = 0;  // [J] at the end
  Snapshot end;
  SimulationSetup setup;
};

// At viscosity mu [Pa s] and a fixed dt [s]; dt 0: dt auto at dt_safety 1, the limits themselves.
ViscousCube step_viscous_cube(double mu, double dt) {
  ViscousCube r;
  SimulationSetup& s = r.setup;
  s.body.particles_per_side = 8;
  s.body.holder = {HolderKind::kRod, 1, 2.0e-3, 2.0e-3};
  s.physics.heat = false;
  s.physics.tweezers = false;
  s.physics.viscosity_solver = ViscositySolver::kImplicit;
  s.physics.viscosity_constant = mu;
  s.solver.backend = BackendKind::kCpu;
  s.solver.dt_auto = dt == 0;
  s.solver.dt_safety = 1;
  s.solver.dt = dt > 0 ? dt : s.solver.dt;
  cpu::CpuSimulation<double> sim(s);
  while (sim.time() < 0.1 - 1e-12) {
    if (s.solver.dt_auto) sim.set_landing(0.1);
    sim.step({});
  }
  r.mean_dt = sim.time() / double(sim.step_index());
  r.kinetic = sim.stats().kinetic_energy;
  r.end = sim.snapshot();
  return r;
}

// The implicit viscosity damps the waves that the sound and capillary limits guard against, so dt
// auto steps past them where the glass is viscous, and stays stable there: at 30 Pa s the sound
// limit is lifted 2.6 times (q = 1.1) and the cube's shape after 0.1 s at the limits themselves
// (dt_safety 1) is that of steps 4 times smaller. At 0.1 Pa s the lift is below 1 %: there the
// undamped limits are real (measured on a 10^3 cube, docs/physics.md: 2 sound limits per step
// hold, 3 blow it apart).
TEST(AdaptiveDt, TheViscositysDampingLiftsTheWaveLimitsAndTheStepsStayStable) {
  const SimulationSetup defaults;
  const double sound = 0.4 * support_radius(defaults) / defaults.physics.speed_of_sound;
  const ViscousCube lifted = step_viscous_cube(30, 0), reference = step_viscous_cube(30, sound / 4);
  std::printf(
      "  30 Pa s: mean dt %.3g s (%.2f sound limits), kinetic energy %.3g J (reference "
      "%.3g J)\n",
      lifted.mean_dt, lifted.mean_dt / sound, lifted.kinetic, reference.kinetic);
  EXPECT_GT(lifted.mean_dt, 2.2 * sound);
  const analysis::ShapeError shape =
      analysis::shape_error(analysis::body_cloud(lifted.end, lifted.setup),
                            analysis::body_cloud(reference.end, reference.setup));
  std::printf("  shape against dt / 4: Hausdorff %.3g m, mean outside %.3g m\n", shape.hausdorff,
              shape.mean_distance);
  EXPECT_LT(shape.hausdorff, 0.1 * defaults.body.spacing);
  EXPECT_LT(lifted.kinetic, 2 * reference.kinetic + 1e-9);

  const ViscousCube runny = step_viscous_cube(0.1, 0);
  std::printf("  0.1 Pa s: dt auto %.3g s (%.3f sound limits)\n", runny.mean_dt,
              runny.mean_dt / sound);
  EXPECT_LT(runny.mean_dt, 1.01 * sound);
}

std::string input_error(const SimulationSetup& s) {
  try {
    check_setup(s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(AdaptiveDt, ValidateRefusesWhatCannotWork) {
  SimulationSetup s = falling_body();
  EXPECT_EQ(input_error(s), "");
  s.solver.dt_min = 1e-3;  // the sound limit at rest is 0.5 x 2.67e-4 s
  EXPECT_EQ(input_error(s).rfind("solver.dt_min = 0.001 s is above what the sound (CFL) limit", 0),
            0u)
      << input_error(s);
  s = falling_body();
  s.physics.heat = true;
  s.physics.heat_model = HeatModel::kThesisPerStep;
  EXPECT_EQ(input_error(s).rfind("solver.dt: auto needs physics.heat.model: si", 0), 0u);
  s = falling_body();
  s.solver.dt = 1;  // a fixed dt would be refused; auto does not read it
  EXPECT_EQ(input_error(s), "");
}

}  // namespace
}  // namespace gs
