// Radiative heat loss (core/radiation_stefan_boltzmann.h) against the Stefan-Boltzmann law.
#include "core/radiation_stefan_boltzmann.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

#include "core/cpu/simulation_cpu.h"
#include "core/error.h"

namespace gs {
namespace {

// A 6^3 body held still (every layer fixed, so the surface stays the surface) with radiation as its
// only heat exchange: no conduction, no air cooling, no burner.
SimulationSetup radiating_body(double emissivity, double air_temperature) {
  SimulationSetup s;
  s.body.particles_per_side = 6;
  s.body.temperature = 1500;
  s.body.holder.kind = HolderKind::kBottomLayer;
  s.body.holder.layers = 6;
  s.material.emissivity = emissivity;
  s.material.conductivity = 0;
  s.physics.gravity = s.physics.viscosity = s.physics.surface_tension = false;
  s.physics.tweezers = false;
  // Every surface particle exposes A = spacing^2 (the offset detection's exposed areas are
  // tested in surface_particles_test.cpp).
  s.physics.surface_detection = SurfaceDetection::kDensity;
  s.physics.air_heat_transfer = 0;
  s.physics.air_temperature = air_temperature;
  return s;
}

// Temperature [degC] of particle `id` in a snapshot.
double temperature_of(const Snapshot& snap, int id) {
  return snap.find("temperature")->f64[static_cast<std::size_t>(id)];
}

// Into surroundings at 0 K a surface particle follows dT/dt = -K T^4, K = eps sigma_SB A / (m c_p)
// with A = spacing^2: T(t) = (T0^-3 + 3 K t)^(-1/3). The explicit step's error over 5,000 steps is
// about 2 K T^3 dt = 4e-6 of the drop; the tolerance is 1e-4 of the drop.
TEST(RadiationStefanBoltzmann, ACornerParticleCoolsByTheStefanBoltzmannLaw) {
  const SimulationSetup s = radiating_body(0.9, -273.15);
  cpu::CpuSimulation<double> sim(s);
  const int steps = 5000;
  for (int k = 0; k < steps; ++k) sim.step({});
  const double a = s.body.spacing, m = s.material.density * a * a * a;
  const double K = 0.9 * 5.670374419e-8 * a * a / (m * s.material.heat_capacity);
  const double t0 = 1500 + 273.15, t = steps * s.solver.dt;
  const double exact = std::pow(std::pow(t0, -3) + 3 * K * t, -1.0 / 3) - 273.15;
  const Snapshot snap = sim.snapshot();
  const double corner = temperature_of(snap, 0);  // id 0: lattice corner (0, 0, 0)
  EXPECT_GT(1500 - exact, 10.0);                  // a drop worth measuring
  EXPECT_NEAR(corner, exact, 1e-4 * (1500 - exact));
  // Interior particles have no exposed area: they keep their temperature.
  const int centre = (2 * 6 + 2) * 6 + 2;
  EXPECT_EQ(temperature_of(snap, centre), 1500.0);
}

// Emissivity 0 (the default) radiates nothing; a body at the air temperature loses nothing.
TEST(RadiationStefanBoltzmann, NoLossWhenOffOrInEquilibrium) {
  EXPECT_EQ(MaterialSpec{}.emissivity, 0.0);
  for (const auto& [eps, air] : {std::pair{0.0, 40.0}, std::pair{1.0, 1500.0}}) {
    cpu::CpuSimulation<double> sim(radiating_body(eps, air));
    for (int k = 0; k < 20; ++k) sim.step({});
    const Snapshot snap = sim.snapshot();
    EXPECT_EQ(temperature_of(snap, 0), 1500.0) << "emissivity " << eps << ", air " << air;
  }
}

// The term is registered: its fraction joins the explicit surface terms' stability check.
TEST(RadiationStefanBoltzmann, JoinsTheSurfaceHeatStabilityCheck) {
  SimulationSetup s;
  s.material.emissivity = 1;
  s.physics.heat_model = HeatModel::kThesisPerStep;
  s.physics.surface_detection = SurfaceDetection::kDensity;  // A = spacing^2
  s.physics.thesis_alpha = 0.7;
  s.physics.thesis_alpha_b = 0.5;
  try {
    cpu::CpuSimulation<float> sim(s);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "heat air cooling + burner + radiation changes T by 1.2 of the difference per step; "
              "more than 1 is unstable (physics.heat.thesis.alpha, alpha_b, material.emissivity)");
  }
}

}  // namespace
}  // namespace gs
