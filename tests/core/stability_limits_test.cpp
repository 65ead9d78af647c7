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

// The damped wave limit: undamped dt0 without damping, dt0 (q + sqrt(q^2 + 1)) at q = gamma dt0 / 4
// (q = 0.75: twice dt0), at most kMaxWaveDamping dt0.
TEST(StabilityLimits, DampingLiftsAWaveLimitByTheFormulaUpToItsCap) {
  const double dt0 = 2.5e-4;
  EXPECT_EQ(damped_wave_limit(dt0, 0), dt0);
  EXPECT_NEAR(damped_wave_limit(dt0, 4 * 0.75 / dt0), 2 * dt0, 1e-15);
  EXPECT_EQ(damped_wave_limit(dt0, 1e12), kMaxWaveDamping * dt0);
}

// With the implicit solver the sound and capillary limits are lifted at a given lowest viscosity,
// the sound limit to 0.4 h / v_max at most; the other limits and the explicit solver's are not.
TEST(StabilityLimits, TheImplicitViscosityLiftsOnlyTheWaveLimits) {
  SimulationSetup s;
  s.physics.viscosity_solver = ViscositySolver::kImplicit;
  const double rho0 = rest_density(s), h = support_radius(s), c = s.physics.speed_of_sound;
  auto find = [](const std::vector<StabilityLimit>& limits, const std::string& name) {
    for (const StabilityLimit& l : limits)
      if (l.name == name) return l;
    ADD_FAILURE() << name;
    return StabilityLimit{};
  };
  const double v = 0.01, mu = 30;  // [m/s], [Pa s]
  const std::vector<StabilityLimit> rest = stability_limits(s, rho0, v);
  const std::vector<StabilityLimit> damped = stability_limits(s, rho0, v, 0, mu);
  const double gamma = kWaveDamping * mu / (rho0 * h * h);
  EXPECT_EQ(wave_damping_rate(s, rho0, mu), gamma);
  const double sound = 0.4 * h / (c + v);
  EXPECT_EQ(find(rest, "sound (CFL)").dt_max, sound);
  EXPECT_EQ(find(damped, "sound (CFL)").dt_max, damped_wave_limit(sound, gamma));
  EXPECT_GT(find(damped, "sound (CFL)").dt_max, 2.5 * sound);  // q = 1.1: 2.6
  EXPECT_NE(find(damped, "sound (CFL)").detail.find("lifted 2.6"), std::string::npos)
      << find(damped, "sound (CFL)").detail;
  EXPECT_GT(find(damped, "surface tension").dt_max, find(rest, "surface tension").dt_max);
  EXPECT_EQ(find(damped, "body force").dt_max, find(rest, "body force").dt_max);
  // At a glass viscosity the cap or the advection share 0.4 h / v_max bounds the sound limit.
  EXPECT_EQ(find(stability_limits(s, rho0, v, 0, 1e5), "sound (CFL)").dt_max,
            kMaxWaveDamping * sound);
  EXPECT_EQ(find(stability_limits(s, rho0, 1.0, 0, 1e5), "sound (CFL)").dt_max, 0.4 * h / 1.0);
  s.physics.viscosity_solver = ViscositySolver::kExplicit;
  EXPECT_EQ(find(stability_limits(s, rho0, v, 0, mu), "sound (CFL)").dt_max, sound);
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
