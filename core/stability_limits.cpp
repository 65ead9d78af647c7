#include "core/stability_limits.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/body_shapes.h"
#include "core/error.h"
#include "core/initial_state.h"
#include "core/step_params.h"
#include "core/surface_particles.h"

namespace gs {
std::string limit_value(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

double damped_wave_limit(double dt0, double gamma) {
  const double q = 0.25 * gamma * dt0;
  return std::min(dt0 * (q + std::sqrt(q * q + 1)), kMaxWaveDamping * dt0);
}

double wave_damping_rate(const SimulationSetup& setup, double rho0, double mu) {
  const PhysicsSpec& ph = setup.physics;
  if (!ph.viscosity || ph.viscosity_solver != ViscositySolver::kImplicit) return 0;
  const double h = support_radius(setup);
  return kWaveDamping * mu / (rho0 * h * h);
}

std::vector<StabilityLimit> stability_limits(const SimulationSetup& setup, double rho0,
                                             double max_speed, double max_acceleration,
                                             double min_viscosity) {
  std::vector<StabilityLimit> out;
  GlassForces::add_limits(setup, rho0, max_speed, out);
  ToolForces::add_limits(setup, rho0, max_speed, out);
  const double gamma = wave_damping_rate(setup, rho0, min_viscosity);
  for (StabilityLimit& l : out) {
    if (!l.wave || !(gamma > 0)) continue;
    const double damped = std::min(damped_wave_limit(l.dt_max, gamma), l.advection);
    if (!(damped > l.dt_max)) continue;
    l.detail += ", lifted " + limit_value(damped / l.dt_max) +
                "x by the implicit viscosity's damping at mu >= " + limit_value(min_viscosity) +
                " Pa s";
    l.dt_max = damped;
  }
  const double body = GlassForces::body_acceleration(setup) + ToolForces::body_acceleration(setup);
  const double h = support_radius(setup);
  if (max_acceleration > body)
    out.push_back({"body force", 0.25 * std::sqrt(h / max_acceleration),
                   "0.25 sqrt(h / |a|) at the largest particle acceleration |a| = " +
                       limit_value(max_acceleration) + " m/s^2"});
  else if (body > 0)
    out.push_back(
        {"body force", 0.25 * std::sqrt(h / body),
         "0.25 sqrt(h / |a|) at |a| = " + limit_value(body) + " m/s^2 (gravity + attraction)"});
  return out;
}

namespace {

// "body." for a single body, "bodies.K." for body K of several (the scenario keys).
std::string body_key(const SimulationSetup& setup, int k) {
  return setup.more_bodies.empty() ? "body." : "bodies." + std::to_string(k) + ".";
}

// Bodies may differ in material where the SPH sums allow it: one particle mass (density) for the
// density sum, one conductivity for the symmetric conduction pair term (heat capacity may differ:
// each particle's change is its share of the same exchanged heat).
void check_materials(const SimulationSetup& setup) {
  const std::vector<MaterialSpec> all = setup_materials(setup);
  if (all.size() > static_cast<std::size_t>(kMaxMaterials))
    throw InputError("the bodies have " + std::to_string(all.size()) +
                     " different materials (allowed: at most " + std::to_string(kMaxMaterials) +
                     ")");
  for (int k = 1; k < body_count(setup); ++k) {
    const MaterialSpec& m = material_at(setup, k);
    if (m.density != setup.material.density)
      throw InputError(body_key(setup, k) + "material.density = " + limit_value(m.density) +
                       " kg/m^3 differs from the first body's " +
                       limit_value(setup.material.density) +
                       " kg/m^3 (allowed: one density: the SPH sums take one particle mass)");
    if (m.conductivity != setup.material.conductivity && setup.physics.heat_model == HeatModel::kSi)
      throw InputError(
          body_key(setup, k) + "material.conductivity = " + limit_value(m.conductivity) +
          " W/(m K) differs from the first body's " + limit_value(setup.material.conductivity) +
          " W/(m K) (allowed: one conductivity, which the pair term of conduction takes)");
  }
}

// Each material's heat terms (the one of a single body, or each of several).
void check_heat(const SimulationSetup& all, double rho0) {
  const StepParams<double> p = make_step_params<double>(all, rho0);
  const bool si = all.physics.heat_model == HeatModel::kSi;
  const double dt = all.solver.dt;
  for (int m = 0; m < static_cast<int>(setup_materials(all).size()); ++m) {
    const SimulationSetup setup = material_setup(all, m);
    const std::string of =
        all.more_bodies.empty() ? "" : " of material '" + setup.material.name + "'";
    auto fail = [&](const std::string& term, double factor, const std::string& knob) {
      std::string msg = "heat " + term + of + " changes T by " + limit_value(factor) +
                        " of the difference per step; more than 1 is unstable (" + knob + ")";
      if (si) msg += "; the largest stable solver.dt is " + limit_value(dt / factor) + " s";
      throw InputError(msg);
    };
    const double conduction =
        HeatConductionOda::per_step_fraction(p.conduction[m], p.kernel, rho0, double(p.mass));
    if (conduction > 1) fail(HeatConductionOda::kName, conduction, HeatConductionOda::knob(si));
    const SurfaceHeatTerms::Fraction surface = SurfaceHeatTerms::per_step_fraction(setup);
    // Offset detection: a particle's exposed area is up to kMaxExposedArea spacing^2.
    const bool offset = setup.physics.surface_detection == SurfaceDetection::kOffset;
    const double area = offset ? kMaxExposedArea : 1.0;
    if (surface.total * area > 1)
      fail(surface.names + (offset ? " (on an exposed area of 3 spacing^2)" : ""),
           surface.total * area, surface.knobs);
  }
}

void check_bodies(const SimulationSetup& setup) {
  const PhysicsSpec& ph = setup.physics;
  long long total = 0;
  for (int k = 0; k < body_count(setup); ++k) {
    const BodySpec& b = body_at(setup, k);
    const std::string key = body_key(setup, k);
    if (b.shape == BodyShape::kCube && (b.particles_per_side < kMinParticlesPerSide ||
                                        b.particles_per_side > kMaxParticlesPerSide))
      throw InputError(key + "particles_per_side = " + std::to_string(b.particles_per_side) +
                       " is outside [" + std::to_string(kMinParticlesPerSide) + ", " +
                       std::to_string(kMaxParticlesPerSide) + "]");
    if (!(b.spacing > 0))
      throw InputError(key + "spacing = " + limit_value(b.spacing) + " m must be > 0");
    if (b.spacing != setup.body.spacing)
      throw InputError(key + "spacing = " + limit_value(b.spacing) +
                       " m differs from the first body's " + limit_value(setup.body.spacing) +
                       " m (allowed: one lattice spacing for all bodies)");
    const BodyProblem problem = body_dimension_problem(b);
    if (!problem.key.empty()) throw InputError(key + problem.message);
    const BodyExtent e = body_extent(b);
    if (e.lo.x < ph.domain_min.x || e.lo.y < ph.domain_min.y || e.lo.z < ph.domain_min.z ||
        e.hi.x > ph.domain_max.x || e.hi.y > ph.domain_max.y || e.hi.z > ph.domain_max.z)
      throw InputError(
          "the body " + (setup.more_bodies.empty() ? "" : key.substr(0, key.size() - 1) + " ") +
          "(" + limit_value(e.lo.x) + ".." + limit_value(e.hi.x) + ", " + limit_value(e.lo.y) +
          ".." + limit_value(e.hi.y) + ", " + limit_value(e.lo.z) + ".." + limit_value(e.hi.z) +
          " m) does not fit inside physics.domain");
    total += body_particle_count(b);
  }
  if (total > kMaxParticles)
    throw InputError("the bodies hold " + std::to_string(total) + " particles (allowed: at most " +
                     std::to_string(kMaxParticles) + ")");
  const BodyOverlap overlap = first_body_overlap(setup);
  if (overlap.first >= 0)
    throw InputError(body_key(setup, overlap.second) + "center: " + overlap.message);
  check_materials(setup);
}

// solver.dt: auto: a dt range, heat rates that do not depend on the step, and room above dt_min
// for the limits at rest.
void check_adaptive_dt(const SimulationSetup& setup, double rho0) {
  const SolverSpec& sv = setup.solver;
  if (!(sv.dt_min > 0 && sv.dt_min <= sv.dt_max))
    throw InputError("solver.dt_min = " + limit_value(sv.dt_min) + " s, solver.dt_max = " +
                     limit_value(sv.dt_max) + " s (allowed: 0 < dt_min <= dt_max)");
  if (!(sv.dt_safety > 0 && sv.dt_safety <= 1))
    throw InputError("solver.dt_safety = " + limit_value(sv.dt_safety) +
                     " (allowed: 0 < dt_safety <= 1)");
  const PhysicsSpec& ph = setup.physics;
  if (ph.heat && ph.heat_model != HeatModel::kSi)
    throw InputError(
        "solver.dt: auto needs physics.heat.model: si (the thesis's heat constants act once per "
        "step, so a varying dt would change every heat rate); give a fixed solver.dt");
  std::vector<StabilityLimit> limits = stability_limits(setup, rho0, 0.0);
  limits.push_back({"heat", heat_dt_limit(setup, rho0), "the heat terms' factors at most 1"});
  for (const StabilityLimit& l : limits)
    if (sv.dt_safety * l.dt_max < sv.dt_min)
      throw InputError("solver.dt_min = " + limit_value(sv.dt_min) + " s is above what the " +
                       l.name + " limit allows at rest: dt_safety x " + limit_value(l.dt_max) +
                       " s (" + l.detail + "); the largest workable dt_min is " +
                       limit_value(sv.dt_safety * l.dt_max) + " s");
}

}  // namespace

double heat_dt_limit(const SimulationSetup& setup, double rho0) {
  const PhysicsSpec& ph = setup.physics;
  const double inf = std::numeric_limits<double>::infinity();
  if (!ph.heat || ph.heat_model != HeatModel::kSi) return inf;
  const StepParams<double> p = make_step_params<double>(setup, rho0);
  // As check_heat: offset detection gives a particle up to kMaxExposedArea spacing^2 of surface.
  const double area = ph.surface_detection == SurfaceDetection::kOffset ? kMaxExposedArea : 1.0;
  double largest = 0;  // over the materials of the bodies
  for (int m = 0; m < static_cast<int>(setup_materials(setup).size()); ++m) {
    const double conduction =
        HeatConductionOda::per_step_fraction(p.conduction[m], p.kernel, rho0, double(p.mass));
    const double surface =
        SurfaceHeatTerms::per_step_fraction(material_setup(setup, m)).total * area;
    largest = std::max({largest, conduction, surface});
  }
  return largest > 0 ? setup.solver.dt / largest : inf;
}

void check_setup(const SimulationSetup& setup, double rho0) {
  check_bodies(setup);
  if (!(setup.solver.dt > 0))
    throw InputError("solver.dt = " + limit_value(setup.solver.dt) + " s must be > 0");
  if (setup.solver.dt_auto) {
    check_adaptive_dt(setup, rho0);
    return;
  }
  for (const StabilityLimit& l : stability_limits(setup, rho0, 0.0))
    if (setup.solver.dt > l.dt_max)
      throw InputError("solver.dt = " + limit_value(setup.solver.dt) + " s exceeds the " + l.name +
                       " limit " + limit_value(l.dt_max) + " s (" + l.detail +
                       "); the largest stable dt is " + limit_value(l.dt_max) + " s");
  if (setup.physics.heat) check_heat(setup, rho0);
}

std::string likely_instability_cause(const SimulationSetup& setup, double rho0, double max_speed,
                                     double dt) {
  const std::vector<StabilityLimit> limits = stability_limits(setup, rho0, max_speed);
  const StabilityLimit* worst = &limits.front();
  for (const StabilityLimit& l : limits)
    if (l.dt_max < worst->dt_max) worst = &l;
  const std::string remedy =
      setup.solver.dt_auto
          ? "a lower solver.dt_safety (now " + limit_value(setup.solver.dt_safety) + ")"
          : "solver.dt below " + limit_value(0.5 * worst->dt_max) +
                " s, or solver.dt: auto, which follows the limits as the glass speeds up";
  return "dt = " + limit_value(dt) + " s against the " + worst->name + " limit " +
         limit_value(worst->dt_max) + " s (" + worst->detail + "); remedy: " + remedy;
}

}  // namespace gs

namespace gs {

// The tools' speed (issue 13, the extremes): gripped glass moves at the tweezers' speed from the
// step it is gripped in, before the state shows any speed.
void check_dt_at_tool_speed(const SimulationSetup& setup, double rho0, double tool_speed,
                            const std::string& tool) {
  const SolverSpec& sv = setup.solver;
  for (const StabilityLimit& l : stability_limits(setup, rho0, tool_speed)) {
    if (!sv.dt_auto && sv.dt > l.dt_max)
      throw InputError("solver.dt = " + limit_value(sv.dt) + " s exceeds the " + l.name +
                       " limit " + limit_value(l.dt_max) + " s at the speed of " + tool + " (" +
                       l.detail + "); the largest stable dt is " + limit_value(l.dt_max) + " s");
    if (sv.dt_auto && sv.dt_safety * l.dt_max < sv.dt_min)
      throw InputError("solver.dt_min = " + limit_value(sv.dt_min) + " s is above what the " +
                       l.name + " limit allows at the speed of " + tool + ": dt_safety x " +
                       limit_value(l.dt_max) + " s (" + l.detail +
                       "); the largest workable dt_min is " + limit_value(sv.dt_safety * l.dt_max) +
                       " s");
  }
}

void check_setup(const SimulationSetup& setup) {
  check_setup(setup, rest_density(setup));
}

}  // namespace gs
