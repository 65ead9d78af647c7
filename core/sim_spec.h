// What a simulation is built from: the body, the material, the physics modules and the solver, all
// in SI units (temperatures in degrees Celsius, as glass data and the VFT constants are given). io/
// fills this from a scenario; core/ never reads files. Host-side values in double; backends derive
// the per-step constants they need in their working precision.
#pragma once

#include <string>
#include <vector>

#include "core/vec3.h"

namespace gs {

enum class Precision { kFloat, kDouble };
enum class BackendKind { kAuto, kCpu, kCuda };

// How the body is held (lampworking glass sits on a rod).
enum class HolderKind {
  kNone,         // free body
  kBottomLayer,  // the lowest `layers` particle layers are fixed in place
  kRod,          // particles inside a vertical rod of `radius` below `height` are fixed
};

struct HolderSpec {
  HolderKind kind = HolderKind::kRod;
  int layers = 1;          // [-] fixed layers for kBottomLayer
  double radius = 3.0e-3;  // [m] rod radius for kRod
  double height = 4.0e-3;  // [m] rod tip height above the body's lowest particle, for kRod
};

// The shape a body's particles fill (core/body_shapes.h): the lattice points inside it.
enum class BodyShape {
  kCube,       // particles_per_side^3 particles
  kBox,        // sides `size`
  kSphere,     // `radius`
  kEllipsoid,  // semi-axes `radii`
  kRod,        // a solid cylinder of `radius` and `length` along `axis`
  kTube,       // a hollow cylinder: outer `radius`, `wall` thick, `length` along `axis`
};

struct BodySpec {
  BodyShape shape = BodyShape::kCube;
  int particles_per_side = 16;             // [-] cube of n^3 particles
  double spacing = 1.0e-3;                 // [m] lattice spacing
  Vec3d center = {0, 0, 0.02};             // [m] centre of the body
  Vec3d size = {0.016, 0.016, 0.016};      // [m] box: side lengths
  double radius = 8.0e-3;                  // [m] sphere; rod; tube (outer)
  Vec3d radii = {8.0e-3, 8.0e-3, 8.0e-3};  // [m] ellipsoid: semi-axes along x, y, z
  double length = 0.03;                    // [m] rod, tube: along the axis
  double wall = 2.0e-3;                    // [m] tube: wall thickness
  Vec3d axis = {0, 0, 1};                  // [-] rod, tube: direction (any non-zero length)
  double temperature = 1500.0;             // [degC] initial temperature of every particle
  HolderSpec holder;
};

struct MaterialSpec {
  std::string name = "borosilicate";  // preset it came from, for reports
  double density = 2230.0;            // [kg/m^3]
  double vft_a = -3.09;               // [log10(Pa s)] log10 mu = A + B / (T - T0)
  double vft_b = 7071.0;              // [degC]
  double vft_t0 = 91.0;               // [degC]
  double conductivity = 1.2;          // [W/(m K)]
  double heat_capacity = 1200.0;      // [J/(kg K)]
  double surface_tension = 0.3;       // [N/m]
  double emissivity = 0.0;            // [-] radiative heat loss of the surface; 0 = off
};

// The thesis gives heat increments per step (no dt); kSi turns its terms into rates with SI
// coefficients, kThesisPerStep applies the thesis's own constants once per step.
enum class HeatModel { kSi, kThesisPerStep };

// How the viscous term is integrated: the explicit force of Mueller 2003 (dt bounded by
// rho0 h^2 / (15 mu)) or the implicit solve of Weiler et al. 2018 (no viscous dt bound).
enum class ViscositySolver { kExplicit, kImplicit };

// The implicit solve's preconditioner: block Jacobi alone, or with the coarse level of
// piecewise-rigid aggregates (core/rigid_aggregates_vanek1996.h).
enum class ViscosityPreconditioner { kBlockJacobi, kTwoLevel };

// What a wall does to the tangential velocity of glass touching it (core/wall_contact_coulomb.h).
enum class WallCondition { kFreeSlip, kNoSlip, kFriction };

struct WallSpec {
  WallCondition condition = WallCondition::kFreeSlip;
  double coefficient = 0.5;  // [-] Coulomb friction coefficient mu, for kFriction
};

// The surface force: the colour-field CSF of Morris 2000 (the thesis's, 2.21-2.25) or the cohesion
// and curvature forces of Akinci et al. 2013, which act on a free surface with no outside phase.
enum class SurfaceTensionModel { kMorris2000, kAkinci2013 };

// Which particles touch air (air cooling, burner, radiation): the density deficit of the thesis
// (rho <= surface_density_ratio rho0), or the offset of the neighbourhood's centre of mass, which
// the tensile pressure does not remove (core/surface_particles.h).
enum class SurfaceDetection { kDensity, kOffset };

struct PhysicsSpec {
  bool gravity = true;
  Vec3d gravity_vector = {0, 0, -9.81};  // [m/s^2]

  double smoothing_length_ratio = 2.0;  // [-] kernel support h over lattice spacing
  double speed_of_sound = 3.0;          // [m/s] WCSPH stiffness k_p = c^2 (2.15)
  bool pressure_tensile = true;         // false: p = max(0, k_p (rho - rho0)) (no tension)

  bool viscosity = true;            // VFT viscosity (2.16, 2.17)
  double viscosity_min = 1.0;       // [Pa s] clamp below (hot end)
  double viscosity_max = 25.0;      // [Pa s] clamp above: explicit step's working range; the
                                    // viscous limit rho0 h^2/(15 mu) is 3.0e-5 s at 25 Pa s
  double freeze_viscosity = 1.0e6;  // [Pa s] particles above this VFT viscosity are rigid
  double viscosity_constant = 0.0;  // [Pa s] > 0: every particle has this viscosity at any
                                    // temperature (no VFT, clamp or freezing); 0: VFT
  ViscositySolver viscosity_solver = ViscositySolver::kExplicit;
  double viscosity_tolerance = 1.0e-4;  // [-] implicit: CG stops at |r| <= tolerance |v_ref|
  int viscosity_max_iterations = 500;   // [-] implicit: CG iteration cap per step
  bool viscosity_warm_start = true;     // implicit: start from the previous step's change
  ViscosityPreconditioner viscosity_preconditioner = ViscosityPreconditioner::kTwoLevel;
  long long viscosity_unconverged_limit = 100;  // [-] implicit: capped solves before exit 1

  bool heat = true;  // conduction + air cooling + burner (2.18-2.20)
  HeatModel heat_model = HeatModel::kSi;
  double air_temperature = 40.0;         // [degC] T_r
  double air_heat_transfer = 150.0;      // [W/(m^2 K)] surface-to-air coefficient (kSi)
  double burner_heat_transfer = 2000.0;  // [W/(m^2 K)] flame-to-surface coefficient (kSi)
  double surface_density_ratio = 0.98;   // [-] rho <= ratio * rho0 marks a surface particle
  SurfaceDetection surface_detection = SurfaceDetection::kOffset;
  double thesis_lambda = 0.0002;  // [-/step] conduction (kThesisPerStep)
  double thesis_alpha = 0.0001;   // [-/step] air cooling (kThesisPerStep)
  double thesis_alpha_b = 0.001;  // [-/step] burner (kThesisPerStep)

  bool surface_tension = true;
  SurfaceTensionModel surface_tension_model = SurfaceTensionModel::kAkinci2013;

  bool tweezers = true;             // constriction-corrected tweezers (2.39)
  double attraction = 2.0;          // [m/s^2] attraction acceleration k_p of (2.39)
  double grip_temperature = 900.0;  // [degC] particles colder than this are not gripped
  // The thesis's rule that gripped particles are attracted to S (2.6): with their velocity set to
  // M's it acts as a drift dt k_p toward S, a per-step rule (the thesis preset keeps it).
  bool attract_gripped = false;

  Vec3d domain_min = {-0.05, -0.05, 0.0};          // [m] bounded box
  Vec3d domain_max = {0.05, 0.05, 0.1};            // [m]
  double wall_restitution = 0.0;                   // [-] normal velocity kept on wall contact
  WallSpec floor = {WallCondition::kNoSlip, 0.5};  // the wall at domain_min.z
  WallSpec ceiling;                                // at domain_max.z
  WallSpec sides;                                  // at domain_min and domain_max in x and y
};

// [-] The most steps a run may take (solver.steps; dt auto with solver.end_time runs up to it).
constexpr long long kMaxRunSteps = 1000000000000;

struct SolverSpec {
  double dt = 2.0e-5;      // [s] the fixed step (dt_auto off)
  bool dt_auto = false;    // each step's dt from the stability limits (core/time_step.h)
  double dt_safety = 0.5;  // [-] auto: share of the tightest limit a step takes
  double dt_min = 1.0e-8;  // [s] auto: a step that needs less stops the run (exit 1)
  double dt_max = 1.0e-3;  // [s] auto: the largest step
  long long steps = 1000;  // [-] length of the whole run
  // [s] dt auto: the run ends at this simulated time (its last step lands on it); 0: at `steps`.
  // With a fixed dt, solver.end_time becomes steps when the scenario is read.
  double end_time = 0;
  BackendKind backend = BackendKind::kAuto;
  Precision precision = Precision::kFloat;
  int threads = 0;  // [-] CPU threads, 0 = all
};

}  // namespace gs
