#include "core/stability_limits.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include "core/error.h"
#include "core/initial_state.h"
#include "core/kernels_muller2003.h"
#include "core/step_params.h"

namespace gs {
namespace {

std::string num(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

}  // namespace

std::vector<StabilityLimit> stability_limits(const SimulationSetup& setup, double rho0,
                                             double max_speed) {
  const PhysicsSpec& ph = setup.physics;
  const double h = support_radius(setup);
  std::vector<StabilityLimit> out;
  const double c = ph.speed_of_sound + max_speed;
  out.push_back({"sound (CFL)", 0.4 * h / c,
                 "0.4 h / (c + v_max) with h = " + num(h) + " m, c = " + num(ph.speed_of_sound) +
                     " m/s, v_max = " + num(max_speed) + " m/s"});
  if (ph.viscosity && ph.viscosity_solver == ViscositySolver::kExplicit) {
    const bool constant = ph.viscosity_constant > 0;
    const double mu = constant ? ph.viscosity_constant : ph.viscosity_max;
    out.push_back({"viscous", rho0 * h * h / (15.0 * mu),
                   "rho0 h^2 / (15 mu) at mu = physics.viscosity." +
                       std::string(constant ? "constant" : "max") + " = " + num(mu) + " Pa s"});
  }
  const double g = ph.gravity ? length(ph.gravity_vector) : 0.0;
  const double body = g + (ph.tweezers ? 2.0 * ph.attraction : 0.0);
  if (body > 0)
    out.push_back({"body force", 0.25 * std::sqrt(h / body),
                   "0.25 sqrt(h / |a|) at |a| = " + num(body) + " m/s^2 (gravity + attraction)"});
  if (ph.surface_tension && setup.material.surface_tension > 0)
    out.push_back({"surface tension",
                   0.25 * std::sqrt(rho0 * h * h * h /
                                    (2 * std::numbers::pi * setup.material.surface_tension)),
                   "0.25 sqrt(rho0 h^3 / (2 pi sigma)) at sigma = " +
                       num(setup.material.surface_tension) + " N/m"});
  return out;
}

namespace {

void check_heat(const SimulationSetup& setup, double rho0) {
  const StepParams<double> p = make_step_params<double>(setup, rho0);
  const double weight = rho0 / p.mass - poly6(p.kernel, 0.0);  // sum_j W_ij without the particle
  const bool si = setup.physics.heat_model == HeatModel::kSi;
  const double dt = setup.solver.dt;
  auto fail = [&](const std::string& term, double factor, const std::string& knob) {
    std::string msg = "heat " + term + " changes T by " + num(factor) +
                      " of the difference per step; more than 1 is unstable (" + knob + ")";
    if (si) msg += "; the largest stable solver.dt is " + num(dt / factor) + " s";
    throw InputError(msg);
  };
  if (p.conduction * weight > 1)
    fail("conduction", p.conduction * weight,
         si ? "material.conductivity / (density heat_capacity)" : "physics.heat.thesis.lambda");
  const SurfaceHeatTerms::Fraction surface = SurfaceHeatTerms::per_step_fraction(setup);
  if (surface.total > 1) fail(surface.names, surface.total, surface.knobs);
}

}  // namespace

void check_setup(const SimulationSetup& setup, double rho0) {
  const BodySpec& b = setup.body;
  if (b.particles_per_side < kMinParticlesPerSide || b.particles_per_side > kMaxParticlesPerSide)
    throw InputError("body.particles_per_side = " + std::to_string(b.particles_per_side) +
                     " is outside [" + std::to_string(kMinParticlesPerSide) + ", " +
                     std::to_string(kMaxParticlesPerSide) + "]");
  if (!(b.spacing > 0)) throw InputError("body.spacing = " + num(b.spacing) + " m must be > 0");
  if (!(setup.solver.dt > 0))
    throw InputError("solver.dt = " + num(setup.solver.dt) + " s must be > 0");
  const double half = 0.5 * (b.particles_per_side - 1) * b.spacing;
  const PhysicsSpec& ph = setup.physics;
  const Vec3d lo = b.center - Vec3d{half, half, half}, hi = b.center + Vec3d{half, half, half};
  if (lo.x < ph.domain_min.x || lo.y < ph.domain_min.y || lo.z < ph.domain_min.z ||
      hi.x > ph.domain_max.x || hi.y > ph.domain_max.y || hi.z > ph.domain_max.z)
    throw InputError("the body (" + num(lo.x) + ".." + num(hi.x) + ", " + num(lo.y) + ".." +
                     num(hi.y) + ", " + num(lo.z) + ".." + num(hi.z) +
                     " m) does not fit inside physics.domain");
  for (const StabilityLimit& l : stability_limits(setup, rho0, 0.0))
    if (setup.solver.dt > l.dt_max)
      throw InputError("solver.dt = " + num(setup.solver.dt) + " s exceeds the " + l.name +
                       " limit " + num(l.dt_max) + " s (" + l.detail +
                       "); the largest stable dt is " + num(l.dt_max) + " s");
  if (ph.heat) check_heat(setup, rho0);
}

std::string likely_instability_cause(const SimulationSetup& setup, double rho0, double max_speed) {
  const std::vector<StabilityLimit> limits = stability_limits(setup, rho0, max_speed);
  const StabilityLimit* worst = &limits.front();
  for (const StabilityLimit& l : limits)
    if (l.dt_max < worst->dt_max) worst = &l;
  return "dt = " + num(setup.solver.dt) + " s against the " + worst->name + " limit " +
         num(worst->dt_max) + " s (" + worst->detail + ")";
}

}  // namespace gs

namespace gs {

void check_setup(const SimulationSetup& setup) {
  check_setup(setup, rest_density(setup));
}

}  // namespace gs
