// The thesis experiments (ch. 3.2, 3.3) at default settings. A minute each on two cores: run under
// the slow label (GLASSSIM_SLOW_TESTS=1), skipped visibly otherwise.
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

// Measured: the top layer is cooler than the bottom layer while the skin is still fluid (steps
// 2,000-9,000, by 7-28 degC): gravity compresses the lower layers, so fewer of them count as
// surface (rho <= 0.98 rho0) and lose heat to air, the thesis's explanation. Once the skin has
// frozen (~10,000 steps) the difference vanishes and reverses by a few degC (docs/physics.md).
TEST(ThesisScenes, CoolingCubeCoolsMonotonicallySurfaceFirstTopBeforeBottom) {
  SKIP_UNLESS_SLOW();
  const Scene sc = cooling_cube_scene();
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
  const Scene sc = pull_spike_scene();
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
  EXPECT_GT(shape.spike, 2.5 * sc.setup.body.spacing);
}

}  // namespace
}  // namespace gs
