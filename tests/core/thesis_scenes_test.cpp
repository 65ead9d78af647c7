// The scene tests: the shipped scenes (core/thesis_scenes.h, glass as it is: GlassScenes.*) and the
// thesis's as shipped until session 8 (ThesisScenes.*). Minutes each: run under the slow label
// (GLASSSIM_SLOW_TESTS=1), skipped visibly otherwise.
#include "core/thesis_scenes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "backends/backends.h"
#include "core/particle_state.h"
#include "test_cloud.h"

namespace gs {
namespace {

bool slow_tests_enabled() {
  const char* v = std::getenv("GLASSSIM_SLOW_TESTS");
  return v && std::string(v) == "1";
}

#define SKIP_UNLESS_SLOW()                                           \
  if (!slow_tests_enabled())                                         \
  GTEST_SKIP() << "scene test: set GLASSSIM_SLOW_TESTS=1 (ctest -L " \
                  "slow)"

struct Layers {
  double mean = 0, surface = 0, interior = 0, top = 0, bottom = 0;
  double top_surface = 0, bottom_surface = 0;  // surface fraction of the two top / bottom layers
};

// Mean temperatures of the whole body, its surface and interior particles, and of the particles
// within one spacing of the body's current top and bottom.
Layers layers(const Snapshot& s, double spacing) {
  const auto& t = s.find("temperature")->f32;
  const auto& x = s.find("position")->f32;
  const auto& f = s.find("flags")->u32;
  double zmin = 1e9, zmax = -1e9;
  for (int i = 0; i < s.count; ++i) {
    zmin = std::min(zmin, double(x[3 * i + 2]));
    zmax = std::max(zmax, double(x[3 * i + 2]));
  }
  Layers l;
  int ns = 0, ni = 0, nt = 0, nb = 0, nt2 = 0, nb2 = 0;
  for (int i = 0; i < s.count; ++i) {
    l.mean += t[i] / s.count;
    if (f[i] & flag::kSurface) {
      l.surface += t[i];
      ++ns;
    } else {
      l.interior += t[i];
      ++ni;
    }
    const double z = x[3 * i + 2];
    const double surface = (f[i] & flag::kSurface) ? 1 : 0;
    if (z > zmax - spacing) l.top += t[i], ++nt;
    if (z < zmin + spacing) l.bottom += t[i], ++nb;
    if (z > zmax - 2 * spacing) l.top_surface += surface, ++nt2;
    if (z < zmin + 2 * spacing) l.bottom_surface += surface, ++nb2;
  }
  l.top_surface /= std::max(nt2, 1);
  l.bottom_surface /= std::max(nb2, 1);
  l.surface /= std::max(ns, 1);
  l.interior /= std::max(ni, 1);
  l.top /= std::max(nt, 1);
  l.bottom /= std::max(nb, 1);
  return l;
}

// The thesis's scenes (ThesisScenes.*) under issue 14's changes, and why they still pass:
// - surface tension: the thesis preset keeps the thesis's morris2000 CSF on density-flagged
//   particles (the default is now akinci2013 with offset detection). With akinci2013 and offset
//   detection pull-spike no longer splits: its surface keeps cooling and freezes before the pull
//   (measured before rigid pieces, docs/physics.md "The thesis scenes").
// - walls: the default floor is now no slip, but both bodies stand on the rod (lowest particle at
//   12.5 mm, pull-spike sags ~1.5 mm): no particle reaches the floor, the condition acts on none.
// - cold glass: frozen particles are rigid pieces now, no longer held in place: a piece joined to
//   the held rod (the frozen skin, which reaches it) does not move, as the thesis's held particles
//   did; one that is not moves as one body. Measured with rigid pieces (2026-12-24, pull-spike,
//   1 thread; the docs' figures from before them, 28 -> 24 -> 16 gripped, a split at ~0.66 s and
//   a ~2.8 mm spike, hold): frozen 1116 at step 2000 and 3328 at the end, gripped 28 from step
//   12000, 24 at 30000, 16 from 32000, split between steps 32000 and 34000 (0.64-0.68 s) into a
//   16-particle clump and the body (4080), spike 2.81 mm above the shoulder. CoolingCube with
//   rigid pieces (2026-12-24): 1500 -> 807 degC (796 before them), top cooler than bottom by
//   8-29 degC over steps 2,000-9,000.

// Measured: the top layer is cooler than the bottom layer while the skin is still fluid (steps
// 2,000-9,000, by 8-29 degC): gravity compresses the lower layers, so fewer of them count as
// surface (rho <= 0.98 rho0) and lose heat to air, the thesis's explanation. Once the skin has
// frozen (~11,000 steps) the difference reverses, by up to 25 degC (docs/physics.md).
TEST(ThesisScenes, CoolingCubeCoolsMonotonicallySurfaceFirstTopBeforeBottom) {
  SKIP_UNLESS_SLOW();
  const Scene sc = thesis_cooling_cube_scene();
  auto sim = make_simulation(sc.setup);
  double previous = sc.setup.body.temperature;
  const int chunk = 1000;
  for (long long s = 0; s < sc.setup.solver.steps; s += chunk) {
    for (int k = 0; k < chunk; ++k) sim->step(sc.commands_at(sim->time() + sc.setup.solver.dt));
    const Layers l = layers(sim->snapshot(), sc.setup.body.spacing);
    std::printf(
        "step %lld: mean %.1f surface %.1f interior %.1f top %.1f bottom %.1f degC; surface "
        "fraction of the two top/bottom layers %.3f/%.3f\n",
        sim->step_index(), l.mean, l.surface, l.interior, l.top, l.bottom, l.top_surface,
        l.bottom_surface);
    EXPECT_LT(l.mean, previous);
    EXPECT_LT(l.surface, l.interior);
    if (sim->step_index() >= 2000 && sim->step_index() <= 9000) {
      EXPECT_LT(l.top, l.bottom);
    }
    previous = l.mean;
  }
}

TEST(ThesisScenes, PullSpikeSplitsAndLeavesASpike) {
  SKIP_UNLESS_SLOW();
  const Scene sc = thesis_pull_spike_scene();
  auto sim = make_simulation(sc.setup);
  const double h = sc.setup.physics.smoothing_length_ratio * sc.setup.body.spacing;
  EXPECT_EQ(test::connected_pieces(sim->snapshot().find("position")->f32, h), 1);
  const int chunk = 2000;
  for (long long s = 0; s < sc.setup.solver.steps; s += chunk) {
    for (int k = 0; k < chunk; ++k) sim->step(sc.commands_at(sim->time() + sc.setup.solver.dt));
    const StepStats st = sim->stats();
    std::printf("step %lld: gripped %d frozen %d T %.0f..%.0f degC pieces %d\n", sim->step_index(),
                st.gripped, st.frozen, st.min_temperature, st.max_temperature,
                test::connected_pieces(sim->snapshot().find("position")->f32, h));
  }
  const Snapshot end = sim->snapshot();
  const test::SplitShape shape = test::measure_split(end.find("position")->f32, h);
  EXPECT_GE(shape.pieces, 2);
  std::printf("main piece %d of %d particles; spike %.2f mm above the shoulder\n",
              shape.main_piece_size, end.count, shape.spike * 1e3);
  EXPECT_GT(shape.spike, 2.5 * sc.setup.body.spacing);  // measured 2.81 mm (see above)
}

// Height and width of a snapshot's particles [m].
struct Extent {
  double height = 0, width = 0;
};
Extent extent(const Snapshot& s) {
  const auto& x = s.find("position")->f32;
  double lo[3] = {1e9, 1e9, 1e9}, hi[3] = {-1e9, -1e9, -1e9};
  for (int i = 0; i < s.count; ++i)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], double(x[3 * i + a]));
      hi[a] = std::max(hi[a], double(x[3 * i + a]));
    }
  return {hi[2] - lo[2], std::max(hi[0] - lo[0], hi[1] - lo[1])};
}

// Glass as it is, cooling in air (docs/physics.md, "Cooling cube"): the mean temperature falls
// monotonically, the surface particles are cooler than the interior, the first 0.05 s lose heat at
// the rate of the SI air term on the body's exposed area (the lumped balance
// M c dT/dt = -h A (T - T_air) with A = 0.928 x 6 L^2, the offset area of a 16^3 cube,
// SurfaceParticles.*), and at 8.3e3 Pa s the cube keeps its shape: height and width within 2 %.
TEST(GlassScenes, CoolingCubeCoolsFromItsSurfaceAndKeepsItsShape) {
  SKIP_UNLESS_SLOW();
  const Scene sc = cooling_cube_scene();
  const SimulationSetup& s = sc.setup;
  auto sim = make_simulation(s);
  const Extent start = extent(sim->snapshot());
  const double side = s.body.particles_per_side * s.body.spacing;
  const double expected_rate = s.physics.air_heat_transfer * 0.928 * 6 * side * side *
                               (s.body.temperature - s.physics.air_temperature) /
                               (std::pow(s.body.particles_per_side, 3) * s.material.density *
                                std::pow(s.body.spacing, 3) * s.material.heat_capacity);
  double previous = s.body.temperature;
  const int chunk = 250;  // 0.05 s
  for (long long k = 0; k < s.solver.steps; k += chunk) {
    for (int j = 0; j < chunk; ++j) sim->step(sc.commands_at(sim->time() + s.solver.dt));
    const Snapshot snap = sim->snapshot();
    const Layers l = layers(snap, s.body.spacing);
    const Extent e = extent(snap);
    std::printf(
        "t %.2f s: mean %.2f surface %.1f interior %.1f top %.1f bottom %.1f degC; height %.3f "
        "width %.3f mm; %d frozen\n",
        sim->time(), l.mean, l.surface, l.interior, l.top, l.bottom, e.height * 1e3, e.width * 1e3,
        sim->stats().frozen);
    if (k == 0) {
      const double rate = (s.body.temperature - l.mean) / sim->time();
      std::printf("first 0.05 s: %.2f K/s, lumped air cooling %.2f K/s\n", rate, expected_rate);
      EXPECT_NEAR(rate, expected_rate, 0.1 * expected_rate);
    }
    EXPECT_LT(l.mean, previous);
    EXPECT_LT(l.surface, l.interior);
    EXPECT_NEAR(e.height, start.height, 0.02 * start.height);
    EXPECT_NEAR(e.width, start.width, 0.02 * start.width);
    previous = l.mean;
  }
}

// Glass as it is, pulled (docs/physics.md, "Pull spike"): the flame softens the top of a 1000 degC
// gather, the tweezers grip it at 0.4 s and pull 8 mm up in 0.6 s; the softened glass necks into a
// thread that separates when it is one particle thin (the resolution's limit), leaving a low spike.
TEST(GlassScenes, PullSpikeNecksSeparatesAndLeavesASpike) {
  SKIP_UNLESS_SLOW();
  const Scene sc = pull_spike_scene();
  auto sim = make_simulation(sc.setup);
  const double h = sc.setup.physics.smoothing_length_ratio * sc.setup.body.spacing;
  EXPECT_EQ(test::connected_pieces(sim->snapshot().find("position")->f32, h), 1);
  double split_time = 0;
  const int chunk = 125;  // 0.025 s
  for (long long s = 0; s < sc.setup.solver.steps; s += chunk) {
    for (int k = 0; k < chunk; ++k) sim->step(sc.commands_at(sim->time() + sc.setup.solver.dt));
    const StepStats st = sim->stats();
    const int pieces = test::connected_pieces(sim->snapshot().find("position")->f32, h);
    if (pieces > 1 && split_time == 0) split_time = sim->time();
    std::printf("t %.3f s: gripped %d frozen %d T %.0f..%.0f degC pieces %d\n", sim->time(),
                st.gripped, st.frozen, st.min_temperature, st.max_temperature, pieces);
  }
  const Snapshot end = sim->snapshot();
  const test::SplitShape shape = test::measure_split(end.find("position")->f32, h);
  std::printf(
      "separated at %.3f s; main piece %d of %d particles; spike %.2f mm above the "
      "shoulder\n",
      split_time, shape.main_piece_size, end.count, shape.spike * 1e3);
  // Measured (2026-12-24, docs/physics.md): separated between 0.975 and 1.000 s, at the end of
  // the pull, into the 36 gripped particles and the body (4060), spike 2.49 mm (fixed steps of
  // 1e-4 to 1e-3 s: 2.47-2.50 mm), nothing rigid. The glass preset's akinci2013 surface tension
  // cannot neck it in a second (capillary time mu R / sigma ~7 s at the softest): the pull does;
  // the floor is never reached (the body stands on the rod).
  EXPECT_GE(shape.pieces, 2);
  EXPECT_GT(split_time, 0.9);
  EXPECT_GT(shape.spike, 2 * sc.setup.body.spacing);
}

}  // namespace
}  // namespace gs
