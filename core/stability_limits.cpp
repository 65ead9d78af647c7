#include "core/stability_limits.h"

#include <cmath>
#include <sstream>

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

std::vector<StabilityLimit> stability_limits(const SimulationSetup& setup, double rho0,
                                             double max_speed) {
  std::vector<StabilityLimit> out;
  GlassForces::add_limits(setup, rho0, max_speed, out);
  ToolForces::add_limits(setup, rho0, max_speed, out);
  const double body = GlassForces::body_acceleration(setup) + ToolForces::body_acceleration(setup);
  if (body > 0)
    out.push_back(
        {"body force", 0.25 * std::sqrt(support_radius(setup) / body),
         "0.25 sqrt(h / |a|) at |a| = " + limit_value(body) + " m/s^2 (gravity + attraction)"});
  return out;
}

namespace {

void check_heat(const SimulationSetup& setup, double rho0) {
  const StepParams<double> p = make_step_params<double>(setup, rho0);
  const bool si = setup.physics.heat_model == HeatModel::kSi;
  const double dt = setup.solver.dt;
  auto fail = [&](const std::string& term, double factor, const std::string& knob) {
    std::string msg = "heat " + term + " changes T by " + limit_value(factor) +
                      " of the difference per step; more than 1 is unstable (" + knob + ")";
    if (si) msg += "; the largest stable solver.dt is " + limit_value(dt / factor) + " s";
    throw InputError(msg);
  };
  const double conduction =
      HeatConductionOda::per_step_fraction(p.conduction, p.kernel, rho0, double(p.mass));
  if (conduction > 1) fail(HeatConductionOda::kName, conduction, HeatConductionOda::knob(si));
  const SurfaceHeatTerms::Fraction surface = SurfaceHeatTerms::per_step_fraction(setup);
  // Offset detection: a particle's exposed area is up to kMaxExposedArea spacing^2.
  const bool offset = setup.physics.surface_detection == SurfaceDetection::kOffset;
  const double area = offset ? kMaxExposedArea : 1.0;
  if (surface.total * area > 1)
    fail(surface.names + (offset ? " (on an exposed area of 3 spacing^2)" : ""),
         surface.total * area, surface.knobs);
}

}  // namespace

void check_setup(const SimulationSetup& setup, double rho0) {
  const BodySpec& b = setup.body;
  if (b.particles_per_side < kMinParticlesPerSide || b.particles_per_side > kMaxParticlesPerSide)
    throw InputError("body.particles_per_side = " + std::to_string(b.particles_per_side) +
                     " is outside [" + std::to_string(kMinParticlesPerSide) + ", " +
                     std::to_string(kMaxParticlesPerSide) + "]");
  if (!(b.spacing > 0))
    throw InputError("body.spacing = " + limit_value(b.spacing) + " m must be > 0");
  if (!(setup.solver.dt > 0))
    throw InputError("solver.dt = " + limit_value(setup.solver.dt) + " s must be > 0");
  const double half = 0.5 * (b.particles_per_side - 1) * b.spacing;
  const PhysicsSpec& ph = setup.physics;
  const Vec3d lo = b.center - Vec3d{half, half, half}, hi = b.center + Vec3d{half, half, half};
  if (lo.x < ph.domain_min.x || lo.y < ph.domain_min.y || lo.z < ph.domain_min.z ||
      hi.x > ph.domain_max.x || hi.y > ph.domain_max.y || hi.z > ph.domain_max.z)
    throw InputError("the body (" + limit_value(lo.x) + ".." + limit_value(hi.x) + ", " +
                     limit_value(lo.y) + ".." + limit_value(hi.y) + ", " + limit_value(lo.z) +
                     ".." + limit_value(hi.z) + " m) does not fit inside physics.domain");
  for (const StabilityLimit& l : stability_limits(setup, rho0, 0.0))
    if (setup.solver.dt > l.dt_max)
      throw InputError("solver.dt = " + limit_value(setup.solver.dt) + " s exceeds the " + l.name +
                       " limit " + limit_value(l.dt_max) + " s (" + l.detail +
                       "); the largest stable dt is " + limit_value(l.dt_max) + " s");
  if (ph.heat) check_heat(setup, rho0);
}

std::string likely_instability_cause(const SimulationSetup& setup, double rho0, double max_speed) {
  const std::vector<StabilityLimit> limits = stability_limits(setup, rho0, max_speed);
  const StabilityLimit* worst = &limits.front();
  for (const StabilityLimit& l : limits)
    if (l.dt_max < worst->dt_max) worst = &l;
  return "dt = " + limit_value(setup.solver.dt) + " s against the " + worst->name + " limit " +
         limit_value(worst->dt_max) + " s (" + worst->detail + ")";
}

}  // namespace gs

namespace gs {

void check_setup(const SimulationSetup& setup) {
  check_setup(setup, rest_density(setup));
}

}  // namespace gs
