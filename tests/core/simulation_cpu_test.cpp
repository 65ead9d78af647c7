#include "core/cpu/simulation_cpu.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "backends/backends.h"
#include "core/error.h"
#include "core/thesis_scenes.h"

namespace gs {
namespace {

// The benchmark scene at 8^3 particles, hot and on a short timeline: every module on, the burner
// heating and the tweezers gripping from step 20 and pulling.
Scene small_scene(Precision precision, int threads) {
  Scene sc = bench_scene(8);
  sc.setup.body.temperature = 1200;
  for (HeatPass& hp : sc.heat_passes) hp.duration = 0.01;
  ToolTrack& t = sc.tools.front();
  const Vec3d m = t.keyframes.front().position;
  t.keyframes = {{0.0, m, false}, {0.0004, m, true}, {0.004, m + Vec3d{0, 0, 5e-3}, true}};
  sc.setup.solver.precision = precision;
  sc.setup.solver.threads = threads;
  sc.setup.solver.backend = BackendKind::kCpu;
  return sc;
}

void run(Simulation& sim, const Scene& sc, int steps) {
  for (int s = 0; s < steps; ++s) sim.step(sc.commands_at(sim.time() + sc.setup.solver.dt));
}

void expect_bit_identical(const Snapshot& a, const Snapshot& b) {
  ASSERT_EQ(a.fields.size(), b.fields.size());
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.tool_state, b.tool_state);
  for (std::size_t k = 0; k < a.fields.size(); ++k) {
    const SnapshotField &fa = a.fields[k], &fb = b.fields[k];
    EXPECT_EQ(fa.name, fb.name);
    ASSERT_EQ(fa.f32.size(), fb.f32.size());
    ASSERT_EQ(fa.f64.size(), fb.f64.size());
    // memcmp of an empty vector's null data() is undefined (UBSan), even for 0 bytes.
    if (!fa.f32.empty()) {
      EXPECT_EQ(std::memcmp(fa.f32.data(), fb.f32.data(), fa.f32.size() * sizeof(float)), 0)
          << fa.name;
    }
    if (!fa.f64.empty()) {
      EXPECT_EQ(std::memcmp(fa.f64.data(), fb.f64.data(), fa.f64.size() * sizeof(double)), 0)
          << fa.name;
    }
    EXPECT_EQ(fa.u32, fb.u32) << fa.name;
  }
}

// Moved at all: a bit-identity test over a state that never changes would prove nothing.
void expect_moved(const Snapshot& s) {
  const SnapshotField* v = s.find("velocity");
  double vmax = 0;
  for (float x : v->f32) vmax = std::max(vmax, std::abs(double(x)));
  for (double x : v->f64) vmax = std::max(vmax, std::abs(x));
  EXPECT_GT(vmax, 1e-4);
  const SnapshotField* f = s.find("flags");
  EXPECT_GT(std::count_if(f->u32.begin(), f->u32.end(),
                          [](std::uint32_t x) { return x & flag::kGripped; }),
            0);
}

TEST(SimulationCpu, OneAndTwoThreadsAreBitIdentical) {
  for (Precision pr : {Precision::kFloat, Precision::kDouble}) {
    const Scene one = small_scene(pr, 1), two = small_scene(pr, 2);
    auto a = cpu::make_simulation(one.setup);
    auto b = cpu::make_simulation(two.setup);
    run(*a, one, 150);
    run(*b, two, 150);
    expect_moved(a->snapshot());
    expect_bit_identical(a->snapshot(), b->snapshot());
  }
}

TEST(SimulationCpu, SnapshotRestoreContinuesBitIdentically) {
  for (Precision pr : {Precision::kFloat, Precision::kDouble}) {
    const Scene sc = small_scene(pr, 1);
    auto whole = cpu::make_simulation(sc.setup);
    run(*whole, sc, 150);
    auto first = cpu::make_simulation(sc.setup);
    run(*first, sc, 90);
    auto second = cpu::make_simulation(sc.setup);
    second->restore(first->snapshot());
    run(*second, sc, 60);
    expect_moved(whole->snapshot());
    expect_bit_identical(whole->snapshot(), second->snapshot());
  }
}

// The first step computes density, pressure, colour and the surface flag from the initial
// positions (they move only at its end), so a fresh simulation's snapshot, dumped as frame 0, must
// already hold those values, and a VFT viscosity within the clamp range.
TEST(SimulationCpu, FrameZeroHoldsTheDerivedFields) {
  const Scene sc = small_scene(Precision::kFloat, 1);
  cpu::CpuSimulation<float> sim(sc.setup);
  const Snapshot zero = sim.snapshot();
  run(sim, sc, 1);
  const Snapshot one = sim.snapshot();
  for (const char* name : {"density", "pressure", "color"}) {
    const SnapshotField *a = zero.find(name), *b = one.find(name);
    ASSERT_TRUE(a && b) << name;
    ASSERT_EQ(a->f32.size(), b->f32.size());
    for (std::size_t i = 0; i < a->f32.size(); ++i)
      ASSERT_NEAR(a->f32[i], b->f32[i], 1e-5 * std::abs(b->f32[i])) << name << " particle " << i;
  }
  const SnapshotField* density = zero.find("density");
  EXPECT_GT(*std::min_element(density->f32.begin(), density->f32.end()), 0.0f);
  const std::uint32_t surface = flag::kSurface;
  int surface_count = 0;
  for (std::size_t i = 0; i < zero.find("flags")->u32.size(); ++i) {
    EXPECT_EQ(zero.find("flags")->u32[i] & surface, one.find("flags")->u32[i] & surface) << i;
    surface_count += (zero.find("flags")->u32[i] & surface) != 0;
  }
  EXPECT_GT(surface_count, 0);
  const SnapshotField* mu = zero.find("viscosity");
  ASSERT_TRUE(mu);
  for (float v : mu->f32) {
    EXPECT_GE(v, sc.setup.physics.viscosity_min);
    EXPECT_LE(v, sc.setup.physics.viscosity_max);
  }
}

// A constant viscosity keeps a body at 20 degC fluid (VFT would freeze all of it): no particle
// frozen or clamped, every one at the constant, and the free body falls.
TEST(SimulationCpu, AConstantViscosityKeepsColdGlassFluid) {
  SimulationSetup s;
  s.body.particles_per_side = 6;
  s.body.temperature = 20;
  s.body.holder.kind = HolderKind::kNone;
  s.physics.viscosity_constant = 20;
  s.solver.backend = BackendKind::kCpu;
  cpu::CpuSimulation<float> sim(s);
  const auto mean_z = [&] {
    const Snapshot snap = sim.snapshot();  // a reference into a temporary one would dangle
    const std::vector<float>& x = snap.find("position")->f32;
    double z = 0;
    for (std::size_t i = 2; i < x.size(); i += 3) z += x[i];
    return z / sim.count();
  };
  const double z0 = mean_z();
  for (int k = 0; k < 50; ++k) sim.step({});
  const StepStats stats = sim.stats();
  EXPECT_EQ(stats.frozen, 0);
  EXPECT_EQ(stats.clamped, 0);
  EXPECT_EQ(stats.min_viscosity, 20);
  EXPECT_EQ(stats.max_viscosity, 20);
  EXPECT_GT(stats.max_speed, 0.5 * 9.81 * 50 * s.solver.dt);
  EXPECT_LT(mean_z(), z0 - 0.25 * 9.81 * std::pow(50 * s.solver.dt, 2));
}

TEST(SimulationCpu, AllocatesOnlyWhatTheSceneRequires) {
  SimulationSetup s;
  s.physics.heat = false;
  s.physics.viscosity = false;
  s.physics.surface_tension = false;
  cpu::CpuSimulation<float> bare(s);
  const std::vector<std::string> fields = bare.allocated_fields();
  for (const char* absent : {"temperature", "temperature_next", "viscosity", "color"})
    EXPECT_EQ(std::count(fields.begin(), fields.end(), absent), 0) << absent;
  EXPECT_EQ(bare.snapshot().find("temperature"), nullptr);
  EXPECT_EQ(bare.snapshot().find("viscosity"), nullptr);

  s.physics.viscosity = true;  // viscosity needs a temperature, but no heat buffers
  cpu::CpuSimulation<float> vft(s);
  const std::vector<std::string> f2 = vft.allocated_fields();
  EXPECT_EQ(std::count(f2.begin(), f2.end(), "temperature"), 1);
  EXPECT_EQ(std::count(f2.begin(), f2.end(), "temperature_next"), 0);
  EXPECT_EQ(std::count(f2.begin(), f2.end(), "color"), 0);
  EXPECT_NE(vft.snapshot().find("viscosity"), nullptr);
}

TEST(SimulationCpu, RestoreRejectsAnotherSetup) {
  SimulationSetup s;
  cpu::CpuSimulation<float> sim(s);
  Snapshot snap = sim.snapshot();
  snap.count = 8;
  try {
    sim.restore(snap);
    FAIL() << "restore accepted a snapshot of 8 particles";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "snapshot has 8 particles; this setup has 4096");
  }
  cpu::CpuSimulation<double> dsim(s);
  try {
    dsim.restore(sim.snapshot());
    FAIL() << "restore accepted a float snapshot into a double run";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "snapshot precision is float; this simulation runs in double");
  }
}

TEST(SimulationCpu, NonFiniteStateStopsTheRunNamingTheParticle) {
  SimulationSetup s;
  s.body.particles_per_side = 4;
  s.body.holder.kind = HolderKind::kNone;
  cpu::CpuSimulation<float> sim(s);
  Snapshot snap = sim.snapshot();
  for (SnapshotField& f : snap.fields)
    if (f.name == "position") f.f32[3 * 37 + 2] = std::numeric_limits<float>::quiet_NaN();
  sim.restore(snap);
  try {
    sim.step({});
    FAIL() << "a NaN position ran on";
  } catch (const RunError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("non-finite state at step 1: particle 37, field position (position ", 0),
              0u)
        << msg;
    EXPECT_NE(msg.find("likely cause: dt = 2e-05 s against the "), std::string::npos) << msg;
    EXPECT_NE(msg.find("; remedy: solver.dt below "), std::string::npos) << msg;
  }
}

TEST(SimulationCpu, CudaWithoutCudaBuiltIsARunError) {
  if (cuda_built()) GTEST_SKIP() << "this build has the CUDA backend";
  SimulationSetup s;
  s.solver.backend = BackendKind::kCuda;
  try {
    make_simulation(s);
    FAIL() << "kCuda built a simulation without CUDA";
  } catch (const RunError& e) {
    EXPECT_STREQ(
        e.what(),
        "this glasssim was built without the CUDA backend (configure with GLASSSIM_CUDA=ON)");
  }
  EXPECT_EQ(cuda_device_name(), "");
  s.solver.backend = BackendKind::kAuto;
  EXPECT_EQ(make_simulation(s)->backend_name().rfind("cpu (", 0), 0u);
}

}  // namespace
}  // namespace gs
