// Explicit-step stability limits, checked before a run starts and named when a run blows up: the
// force terms' own (core/force_terms.h, add_limits: sound (CFL) of the pressure, viscous, surface
// tension), one for the body forces together (gravity and the tweezers' attraction:
// dt <= 0.25 sqrt(h / |a|) with |a| the sum of their body_acceleration), and for heat the
// per-step fraction of conduction and the surface heat terms' fractions together, each at most 1
// (explicit decay). The walls add no limit: each condition (free slip, no slip, Coulomb friction of
// any coefficient) only takes velocity away, at most all of it (core/wall_contact_coulomb.h;
// WallContactCoulomb.NoWallGainsKineticEnergy), so they are stable at any dt.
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

// v as the limit messages write numbers (3 significant digits).
std::string limit_value(double v);

// The limits of a setup whose lattice has rest density rho0, at particle speed max_speed; the body
// force limit takes the larger of the body forces' bound and max_acceleration (the largest
// particle acceleration of a step, for the adaptive dt).
std::vector<StabilityLimit> stability_limits(const SimulationSetup& setup, double rho0,
                                             double max_speed, double max_acceleration = 0);

// [s] The largest dt at which the SI heat terms change T by at most the whole difference per
// step (their factors scale with dt); infinite with heat off or the thesis's per-step model.
double heat_dt_limit(const SimulationSetup& setup, double rho0);

// Throws InputError naming the first limit solver.dt exceeds, its value and the largest stable dt;
// also rejects a body that does not fit the domain and non-positive sizes.
void check_setup(const SimulationSetup& setup, double rho0);

// The limits at the speed of a tool that drags gripped glass (`tool` says which and when, for the
// message): a fixed solver.dt must keep to them, and with solver.dt: auto dt_safety x each must
// stay above dt_min. Throws InputError naming the limit, the tool and the largest workable value.
void check_dt_at_tool_speed(const SimulationSetup& setup, double rho0, double tool_speed,
                            const std::string& tool);

// The limit closest to being exceeded at max_speed by a step of dt, and the remedy, as a sentence
// for a blow-up message.
std::string likely_instability_cause(const SimulationSetup& setup, double rho0, double max_speed,
                                     double dt);

}  // namespace gs
