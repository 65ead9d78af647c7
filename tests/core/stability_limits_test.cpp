#include "core/stability_limits.h"

#include <gtest/gtest.h>

#include "core/cpu/simulation_cpu.h"
#include "core/error.h"
#include "core/initial_state.h"

namespace gs {
namespace {

std::string input_error(const SimulationSetup& s) {
  try {
    cpu::CpuSimulation<float> sim(s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(StabilityLimits, DefaultsAreStable) {
  EXPECT_EQ(input_error(SimulationSetup{}), "");
}

TEST(StabilityLimits, ViscousLimitNamesValueAndLargestStableDt) {
  SimulationSetup s;
  s.physics.viscosity_max = 1000;
  // rho0 h^2 / (15 mu) with h = 2 mm, rho0 = rest density of the lattice.
  const double limit = rest_density(s) * 4e-6 / (15 * 1000);
  EXPECT_NEAR(limit, 6.0e-7, 0.1e-7);
  EXPECT_EQ(input_error(s),
            "solver.dt = 2e-05 s exceeds the viscous limit 6e-07 s (rho0 h^2 / (15 mu) at mu = "
            "physics.viscosity.max = 1e+03 Pa s); the largest stable dt is 6e-07 s");
}

TEST(StabilityLimits, AConstantViscositySetsTheViscousLimit) {
  SimulationSetup s;  // viscosity.max = 25 Pa s would allow dt = 2e-5 s
  s.physics.viscosity_constant = 1000;
  EXPECT_EQ(input_error(s),
            "solver.dt = 2e-05 s exceeds the viscous limit 6e-07 s (rho0 h^2 / (15 mu) at mu = "
            "physics.viscosity.constant = 1e+03 Pa s); the largest stable dt is 6e-07 s");
  s.physics.viscosity_solver = ViscositySolver::kImplicit;
  EXPECT_EQ(input_error(s), "");
}

TEST(StabilityLimits, SoundLimit) {
  SimulationSetup s;
  s.physics.speed_of_sound = 100;
  EXPECT_EQ(input_error(s),
            "solver.dt = 2e-05 s exceeds the sound (CFL) limit 8e-06 s (0.4 h / (c + v_max) with h "
            "= 0.002 m, c = 100 m/s, v_max = 0 m/s); the largest stable dt is 8e-06 s");
}

TEST(StabilityLimits, ThesisHeatFactorAboveOne) {
  SimulationSetup s;
  s.physics.heat_model = HeatModel::kThesisPerStep;
  s.physics.surface_detection = SurfaceDetection::kDensity;  // the thesis's: A = spacing^2
  s.physics.thesis_alpha = 0.7;
  s.physics.thesis_alpha_b = 0.5;
  EXPECT_EQ(input_error(s),
            "heat air cooling + burner changes T by 1.2 of the difference per step; more than 1 is "
            "unstable (physics.heat.thesis.alpha, alpha_b)");
}

// Offset detection: a corner particle exposes up to 3 spacing^2, so the check counts 3 of them.
TEST(StabilityLimits, SurfaceHeatCountsTheLargestExposedArea) {
  SimulationSetup s;
  s.physics.heat_model = HeatModel::kThesisPerStep;
  s.physics.thesis_alpha = 0.2;
  s.physics.thesis_alpha_b = 0.2;
  EXPECT_EQ(input_error(s),
            "heat air cooling + burner (on an exposed area of 3 spacing^2) changes T by 1.2 of the "
            "difference per step; more than 1 is unstable (physics.heat.thesis.alpha, alpha_b)");
  s.physics.surface_detection = SurfaceDetection::kDensity;
  EXPECT_EQ(input_error(s), "");
}

TEST(StabilityLimits, BodyOutsideDomain) {
  SimulationSetup s;
  s.body.center = {0, 0, 0.005};
  EXPECT_EQ(input_error(s),
            "the body (-0.0075..0.0075, -0.0075..0.0075, -0.0025..0.0125 m) does not fit inside "
            "physics.domain");
}

}  // namespace
}  // namespace gs
