#include "core/glass_viscosity_vft.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/initial_state.h"
#include "core/step_params.h"

namespace gs {
namespace {

struct One {
  float t = 0, mu = 0;
  std::uint32_t flags = 0;
  ParticleView<float> view() {
    ParticleView<float> p;
    p.n = 1;
    p.temperature = &t;
    p.viscosity = &mu;
    p.flags = &flags;
    return p;
  }
};

TEST(GlassViscosityVft, FollowsTheLawInsideTheWorkingRange) {
  SimulationSetup s;
  s.physics.viscosity_min = 1;
  s.physics.viscosity_max = 1e4;
  const StepParams<float> sp = make_step_params<float>(s, rest_density(s));
  One one;
  one.t = 1300;
  GlassViscosityVft::apply(sp.particle_terms, sp, one.view(), 0);
  const double expected =
      std::pow(10.0, s.material.vft_a + s.material.vft_b / (1300 - s.material.vft_t0));
  EXPECT_NEAR(one.mu, expected, 1e-4 * expected);
  EXPECT_EQ(one.flags & (flag::kClamped | flag::kFrozen), 0u);
}

TEST(GlassViscosityVft, ClampsAndFreezes) {
  SimulationSetup s;  // max 25 Pa s, freeze at 1e6 Pa s
  const StepParams<float> sp = make_step_params<float>(s, rest_density(s));
  const double t_freeze =
      s.material.vft_t0 +
      s.material.vft_b / (std::log10(s.physics.freeze_viscosity) - s.material.vft_a);
  EXPECT_NEAR(sp.particle_terms.freeze_temperature[0], t_freeze, 1e-3);
  One one;
  one.t = static_cast<float>(t_freeze + 5);  // above freeze, far above max: clamped, not frozen
  GlassViscosityVft::apply(sp.particle_terms, sp, one.view(), 0);
  EXPECT_EQ(one.mu, 25.0f);
  EXPECT_EQ(one.flags, flag::kClamped);
  for (float t : {static_cast<float>(t_freeze - 5), 91.0f, 40.0f, -300.0f}) {
    one.t = t;
    GlassViscosityVft::apply(sp.particle_terms, sp, one.view(), 0);
    EXPECT_TRUE(one.flags & flag::kFrozen) << t;
    EXPECT_EQ(one.mu, 25.0f);
  }
  one.t = 1e5f;  // VFT tends to 10^A, below the minimum
  GlassViscosityVft::apply(sp.particle_terms, sp, one.view(), 0);
  EXPECT_EQ(one.mu, 1.0f);
  EXPECT_EQ(one.flags, flag::kClamped);
}

TEST(GlassViscosityVft, AConstantViscosityHoldsAtEveryTemperatureAndNothingFreezes) {
  SimulationSetup s;  // clamp [1, 25] Pa s, freeze at 1e6 Pa s: none of it applies
  s.physics.viscosity_constant = 3e4;
  const StepParams<float> sp = make_step_params<float>(s, rest_density(s));
  One one;
  for (float t : {1e5f, 1500.0f, 1000.0f, 500.0f, 91.0f, 20.0f, -300.0f}) {
    one.t = t;
    one.flags = flag::kFrozen | flag::kClamped | flag::kSurface;
    GlassViscosityVft::apply(sp.particle_terms, sp, one.view(), 0);
    EXPECT_EQ(one.mu, 3e4f) << t;
    EXPECT_EQ(one.flags, flag::kSurface) << t;
  }
}

// min = max (accepted by the scenario checks) is one viscosity for the fluid glass: every particle
// above the freeze temperature has it, and the VFT law still decides which particles freeze.
TEST(GlassViscosityVft, MinEqualToMaxIsOneViscosityForTheFluidGlass) {
  SimulationSetup s;
  s.physics.viscosity_min = s.physics.viscosity_max = 1e4;
  const StepParams<float> sp = make_step_params<float>(s, rest_density(s));
  One one;
  for (float t :
       {1e5f, 1500.0f, 1000.0f, static_cast<float>(sp.particle_terms.freeze_temperature[0] + 5)}) {
    one.t = t;
    GlassViscosityVft::apply(sp.particle_terms, sp, one.view(), 0);
    EXPECT_EQ(one.mu, 1e4f) << t;
    EXPECT_FALSE(one.flags & flag::kFrozen) << t;
  }
  one.t = static_cast<float>(sp.particle_terms.freeze_temperature[0] - 5);
  GlassViscosityVft::apply(sp.particle_terms, sp, one.view(), 0);
  EXPECT_TRUE(one.flags & flag::kFrozen);
}

}  // namespace
}  // namespace gs
