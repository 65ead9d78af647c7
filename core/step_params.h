// Per-step constants in working precision, derived on the host from SimulationSetup, plus this
// step's tool commands as fixed-size POD arrays so the whole struct copies to a device by value.
#pragma once

#include <vector>

#include "core/force_terms.h"
#include "core/heat_conduction_oda.h"
#include "core/kernels_muller2003.h"
#include "core/particle_state.h"
#include "core/particle_terms.h"
#include "core/simulation.h"
#include "core/surface_heat_terms.h"
#include "core/tool_command.h"

namespace gs {

inline constexpr int kMaxTweezers = 4;  // flag::kToolMask holds a tweezers index in two bits
inline constexpr int kMaxBurners = 4;

template <typename Real>
struct TweezersParams {
  Real mx = 0, my = 0, mz = 0;  // [m] operating point M this step
  // [m/s] velocity of M over this step, (M - M_prev) / dt; 0 on the step the grip closes (the
  // jaws close on the glass at M: the motion that brought them there does not drag it)
  Real vx = 0, vy = 0, vz = 0;
  Real sx = 0, sy = 0, sz = 0;  // [m] start point S, fixed while the pull lasts
  Real radius = 0;              // [m] grip radius M_r
  int active = 0;               // 1 while the grip is closed
  int started = 0;              // 1 on the step the grip closes: select the gripped particles
};

// The walls of the domain box in StepParams::wall, and their conditions (WallCondition).
enum WallIndex { kWallXMin, kWallXMax, kWallYMin, kWallYMax, kWallZMin, kWallZMax, kWallCount };
inline constexpr int kWallFreeSlip = 0, kWallNoSlip = 1, kWallFriction = 2;

template <typename Real>
struct WallParams {
  int condition = kWallFreeSlip;
  Real coefficient = 0;  // [-] Coulomb mu (kWallFriction)
  Real reach = 0;  // [m] kWallNoSlip: also holds particles this close (core/wall_contact_coulomb.h)
};

template <typename Real>
struct BurnerParams {
  Real x = 0, y = 0, z = 0;  // [m] flame centre
  Real radius = 0;           // [m] heating radius r_e
  Real temperature = 0;      // [degC] flame temperature T_b
  int active = 0;            // 1 while heating
};

// The terms' constants sit in their lists' Params (a term reads its own through the list), the
// constants every term shares beside them.
template <typename Real>
struct StepParams {
  KernelCoeffs<Real> kernel;     // h = smoothing_length_ratio * spacing
  Real dt = 0;                   // [s]
  Real mass = 0;                 // [kg] per particle, density * spacing^3
  Real rho0 = 0;                 // [kg/m^3] rest density of the initial lattice interior (2.15)
  Real surface_density = 0;      // [kg/m^3] surface_density_ratio * rho0 (surface_particles.h)
  int surface_offset = 0;        // surface particles by the neighbourhood offset instead
  Real surface_offset_flat = 0;  // [-] |o| of a flat face particle of the rest lattice
  Real lo_x = 0, lo_y = 0, lo_z = 0;  // [m] domain box
  Real hi_x = 0, hi_y = 0, hi_z = 0;  // [m]
  Real restitution = 0;               // [-] normal velocity kept on wall contact
  WallParams<Real> wall[kWallCount];  // boundary condition of each wall (wall_contact_coulomb.h)

  GlassForces::Params<Real> glass_forces;      // gravity, pressure, ... (core/force_terms.h)
  ToolForces::Params<Real> tool_forces;        // the tweezers' attraction
  ParticleTerms::Params<Real> particle_terms;  // VFT viscosity, grip (core/particle_terms.h)

  int viscosity_implicit = 0;  // Weiler 2018 solve (core/viscosity_weiler2018.h), no force
  Real weiler_scale = 10;      // [-] 2 (d + 2) of the implicit viscosity's Laplacian, or the
                               // rest lattice's value (weiler_lattice_scale)

  // Conduction and the surface heat terms on; their constants per material (flag::material_of),
  // each made from material_setup (core/initial_state.h).
  int heat = 0;
  HeatConductionOda::Params<Real> conduction[kMaxMaterials];   // (2.18)
  SurfaceHeatTerms::Params<Real> surface_heat[kMaxMaterials];  // air cooling, burner, ...

  int tweezers_count = 0;
  TweezersParams<Real> tool[kMaxTweezers];
  int burner_count = 0;
  BurnerParams<Real> burner[kMaxBurners];
};

// Fields the enabled modules need.
ParticleFields particle_fields(const PhysicsSpec& physics);

// Per-step constants for a setup whose initial lattice has rest density rho0.
template <typename Real>
StepParams<Real> make_step_params(const SimulationSetup& setup, double rho0);

// Sets the constants that scale with the step (dt, the heat terms' per-step factors) for a step
// of dt; make_step_params sets them for solver.dt.
template <typename Real>
void set_step_dt(StepParams<Real>& p, const SimulationSetup& setup, double rho0, double dt);

// What the tweezers remember between steps: whether each grip was closed, where its pull started
// and where M was last step. Saved in Snapshot::tool_state.
struct ToolState {
  struct Pull {
    bool gripping = false;
    Vec3d start;        // [m] S
    Vec3d previous;     // [m] M of the previous step
    bool seen = false;  // previous is valid
  };
  Pull pull[kMaxTweezers];

  std::vector<double> save() const;
  // Throws InputError when the vector is not one save() wrote.
  void load(const std::vector<double>& values);
};

// Copies this step's commands into params and advances the tool state. Throws InputError for more
// than kMaxTweezers tweezers or kMaxBurners burners.
template <typename Real>
void set_tool_params(StepParams<Real>& params, ToolState& state, const ToolCommands& tools);

}  // namespace gs
