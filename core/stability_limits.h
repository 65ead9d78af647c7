// Explicit-step stability limits, checked before a run starts and named when a run blows up:
// - sound (CFL): dt <= 0.4 h / (c + v_max)
// - viscous: dt <= rho0 h^2 / (15 mu_max); 15 / h^2 = sum_j V_j lap W_visc bounds the explicit
//   viscosity operator (Gershgorin), so this keeps dt * nu * 2 * 15 / h^2 <= 2
// - body forces (gravity, attraction): dt <= 0.25 sqrt(h / |a|)
// - surface tension (capillary waves, Brackbill et al. 1992): dt <= 0.25 sqrt(rho0 h^3 / (2 pi
// sigma))
// - heat: the per-step factor of conduction (times sum_j W), and the surface heat terms' per-step
// fractions together, at most 1 (explicit decay).
#pragma once

#include <string>
#include <vector>

#include "core/simulation.h"

namespace gs {

struct StabilityLimit {
  std::string name;    // "viscous", "sound (CFL)", ...
  double dt_max = 0;   // [s] largest stable dt; for heat, the per-step factor's limit in dt terms
  std::string detail;  // what it depends on, with the setup's values
};

// The limits of a setup whose lattice has rest density rho0, at particle speed max_speed.
std::vector<StabilityLimit> stability_limits(const SimulationSetup& setup, double rho0,
                                             double max_speed);

// Throws InputError naming the first limit solver.dt exceeds, its value and the largest stable dt;
// also rejects a body that does not fit the domain and non-positive sizes.
void check_setup(const SimulationSetup& setup, double rho0);

// The limit closest to being exceeded at max_speed, as a sentence for a blow-up message.
std::string likely_instability_cause(const SimulationSetup& setup, double rho0, double max_speed);

}  // namespace gs
