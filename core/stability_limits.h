// Explicit-step stability limits, checked before a run starts and named when a run blows up: the
// force terms' own (core/force_terms.h, add_limits: sound (CFL) of the pressure, viscous, surface
// tension), one for the body forces together (gravity and the tweezers' attraction:
// dt <= 0.25 sqrt(h / |a|) with |a| the sum of their body_acceleration), and for heat the
// per-step fraction of conduction and the surface heat terms' fractions together, each at most 1
// (explicit decay). The walls add no limit: each condition (free slip, no slip, Coulomb friction of
// any coefficient) only takes velocity away, at most all of it (core/wall_contact_coulomb.h;
// WallContactCoulomb.NoWallGainsKineticEnergy), so they are stable at any dt.
//
// The waves' limits (sound, capillary waves) are those of undamped waves. The implicit viscosity
// damps them, and solver.dt: auto, which measures the lowest viscosity of each step, lifts them
// by the damping (damped_wave_limit, docs/physics.md "Stability limits"); a fixed dt keeps them,
// since the lowest viscosity a run reaches is known only as it runs.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "core/simulation.h"

namespace gs {

struct StabilityLimit {
  std::string name;    // "viscous", "sound (CFL)", ...
  double dt_max = 0;   // [s] largest stable dt; for heat, the per-step factor's limit in dt terms
  std::string detail;  // what it depends on, with the setup's values
  // A wave's limit, which the implicit viscosity's damping lifts, to `advection` at most: the
  // step in which the fastest particle moves 0.4 h (sound's share of v_max), which damping leaves.
  bool wave = false;
  double advection = std::numeric_limits<double>::infinity();  // [s]
};

// [s] The limit of an explicit wave step whose undamped limit is dt0, under implicit (backward
// Euler) damping at rate gamma [1/s]: symplectic Euler with the damping implicit keeps a mode of
// frequency omega stable while dt^2 omega^2 < 4 + 2 gamma dt; with omega = 2 / dt0 that is
// dt <= dt0 (q + sqrt(q^2 + 1)), q = gamma dt0 / 4. At most kMaxWaveDamping dt0 (measured).
inline constexpr double kMaxWaveDamping = 30;
double damped_wave_limit(double dt0, double gamma);

// [1/s] The implicit viscosity's damping rate of the particle-scale waves at viscosity mu:
// kWaveDamping mu / (rho0 h^2) (kWaveDamping measured, docs/physics.md); 0 unless the viscosity
// solver is implicit.
inline constexpr double kWaveDamping = 5;
double wave_damping_rate(const SimulationSetup& setup, double rho0, double mu);

// v as the limit messages write numbers (3 significant digits).
std::string limit_value(double v);

// The limits of a setup whose lattice has rest density rho0, at particle speed max_speed; the body
// force limit takes the larger of the body forces' bound and max_acceleration (the largest
// particle acceleration of a step, for the adaptive dt); the waves' limits are damped at
// min_viscosity (the lowest of a step, for the adaptive dt; 0: undamped).
std::vector<StabilityLimit> stability_limits(const SimulationSetup& setup, double rho0,
                                             double max_speed, double max_acceleration = 0,
                                             double min_viscosity = 0);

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
