// Stability at the extremes (issue 13, item 4), on the tiny scene (a hot 6^3 cube on a rod, heated,
// gripped and pulled; 40 steps) with the implicit viscosity solver: each case either runs to the
// end with a finite, bounded kinetic energy, or is refused by validate with exit 2 and a message
// that gives the largest value that works. The bound is M (c + v_tool)^2 / 2, every particle
// moving at the speed of sound relative to the fastest tool, past which weakly compressible SPH
// means nothing. States a scenario cannot describe (coincident particles, the body at one point,
// particles outside the box) are in extremes_state_test.cpp, 262,144 particles in
// extremes_slow_test.cpp (label slow); the table is in docs/physics.md ("Stability at the
// extremes").
#include <gtest/gtest.h>

#include "tests/app/extremes_case.h"

namespace gs::test {
namespace {

class Extremes : public testing::TestWithParam<ExtremeCase> {};

TEST_P(Extremes, RunsBoundedOrIsRefusedWithTheLargestWorkableValue) {
  expect_extreme_case(GetParam());
}

// Tweezers gripping from the start and pulling up from z = 12.5 mm to z_end within 1 ms, at
// (z_end - 12.5 mm) / 1 ms (the run lasts 0.8 ms at the default dt).
#define GS_PULL_TO(z_end)                                                                \
  " --set 'tools.0.keyframes=[{t: 0, position: [0, 0, 0.0125], grip: true}, {t: 0.001, " \
  "position: [0, 0, " z_end "], grip: true}]'"

const ExtremeCase kCases[] = {
    {"viscosity_1e-2", "--set physics.viscosity.constant=1e-2", 0, ""},
    {"viscosity_1", "--set physics.viscosity.constant=1", 0, ""},
    {"viscosity_1e4", "--set physics.viscosity.constant=1e4", 0, ""},
    {"viscosity_1e6", "--set physics.viscosity.constant=1e6", 0, ""},
    {"viscosity_1e12_no_tools", "--set physics.viscosity.constant=1e12 --set tools=[]", 0, ""},
    {"explicit_viscosity_1e4",
     "--set physics.viscosity.constant=1e4 --set physics.viscosity.solver=explicit", 2,
     "exceeds the viscous limit 6e-08 s (rho0 h^2 / (15 mu) at mu = physics.viscosity.constant = "
     "1e+04 Pa s); the largest stable dt is 6e-08 s"},
    {"dt_1e-9", "--set solver.dt=1e-9", 0, ""},
    {"dt_1e-7", "--set solver.dt=1e-7", 0, ""},
    {"dt_1e-5", "--set solver.dt=1e-5", 0, ""},
    {"dt_1e-3", "--set solver.dt=1e-3", 2,
     "solver.dt = 0.001 s exceeds the sound (CFL) limit 0.000267 s (0.4 h / (c + v_max) with h = "
     "0.002 m, c = 3 m/s, v_max = 0 m/s); the largest stable dt is 0.000267 s"},
    {"dt_1e-1", "--set solver.dt=1e-1", 2, "the largest stable dt is 0.000267 s"},
    {"dt_auto", "--set solver.dt=auto", 0, ""},
    {"dt_auto_min_too_high", "--set solver.dt=auto --set solver.dt_min=1e-3", 2,
     "solver.dt_min = 0.001 s is above what the sound (CFL) limit allows at rest"},
    {"temperature_20", "--set body.temperature=20 --set solver.dt=auto", 0, ""},
    {"temperature_91", "--set body.temperature=91 --set solver.dt=auto", 0, ""},
    {"temperature_92", "--set body.temperature=92 --set solver.dt=auto", 0, ""},
    {"temperature_3000", "--set body.temperature=3000 --set solver.dt=auto", 0, ""},
    {"gravity_0", "--set solver.dt=auto --set physics.gravity.vector=[0,0,0]", 0, ""},
    {"gravity_1000", "--set solver.dt=auto --set physics.gravity.vector=[0,0,-1000]", 0, ""},
    {"gravity_1000_fixed_dt", "--set physics.gravity.vector=[0,0,-1000]", 0, ""},
    // The VFT law unclamped up to freeze_above (1e6 Pa s): 500 and 800 degC freeze, 1000 degC is
    // 4.9e4 Pa s, 1500 degC 85 Pa s.
    {"temperature_500", "--set body.temperature=500 --set physics.viscosity.max=1e6", 0, ""},
    {"temperature_800", "--set body.temperature=800 --set physics.viscosity.max=1e6", 0, ""},
    {"temperature_1000", "--set body.temperature=1000 --set physics.viscosity.max=1e6", 0, ""},
    {"temperature_1000_dt_auto",
     "--set body.temperature=1000 --set physics.viscosity.max=1e6 --set solver.dt=auto", 0, ""},
    {"temperature_1500", "--set body.temperature=1500 --set physics.viscosity.max=1e6", 0, ""},
    {"temperature_1500_dt_auto",
     "--set body.temperature=1500 --set physics.viscosity.max=1e6 --set solver.dt=auto", 0, ""},
    // One particle has no neighbour to make a density of: not a body.
    {"particles_1", "--set body.particles_per_side=1", 2,
     "body.particles_per_side: 1 is out of range (allowed: 2..894)"},
    {"particles_8", "--set body.particles_per_side=2", 0, ""},
    {"particles_8_dt_auto", "--set body.particles_per_side=2 --set solver.dt=auto", 0, ""},
    {"particles_4096", "--set body.particles_per_side=16", 0, ""},
    {"tool_speed_1", GS_PULL_TO("0.0135"), 0, "", 1},
    {"tool_speed_3", GS_PULL_TO("0.0155"), 0, "", 3},
    {"tool_speed_10", GS_PULL_TO("0.0225"), 0, "", 10},
    {"tool_speed_10_dt_auto", GS_PULL_TO("0.0225") " --set solver.dt=auto", 0, "", 10},
    // Gripped glass moves at the tool's speed: the sound limit holds at it.
    {"tool_speed_50", GS_PULL_TO("0.0625"), 2,
     "solver.dt = 2e-05 s exceeds the sound (CFL) limit 1.51e-05 s at the speed of tweezers "
     "'tweezers' (50 m/s from t = 0 to 0.001 s) (0.4 h / (c + v_max) with h = 0.002 m, c = 3 m/s, "
     "v_max = 50 m/s); the largest stable dt is 1.51e-05 s"},
    {"tool_speed_10_dt_min_5e-5",
     GS_PULL_TO("0.0225") " --set solver.dt=auto --set solver.dt_min=5e-5", 2,
     "the largest workable dt_min is 3.08e-05 s"},
    // A body of (almost) no size: 6^3 particles within 5 nm.
    {"body_at_one_point_1e-9", "--set body.spacing=1e-9", 2,
     "exceeds the sound (CFL) limit 2.67e-10 s (0.4 h / (c + v_max) with h = 2e-09 m, c = 3 m/s, "
     "v_max = 0 m/s); the largest stable dt is 2.67e-10 s"},
    {"body_at_one_point_1e-9_dt_auto", "--set body.spacing=1e-9 --set solver.dt=auto", 2,
     "the largest workable dt_min is 1.33e-10 s"},
    {"body_outside_the_box", "--set body.center=[0,0,0.2]", 2,
     "body: the particles span z = 0.1975..0.2025 m, outside physics.domain z = 0..0.1 m"},
};
#undef GS_PULL_TO

INSTANTIATE_TEST_SUITE_P(Cases, Extremes, testing::ValuesIn(kCases), extreme_case_name);

}  // namespace
}  // namespace gs::test
