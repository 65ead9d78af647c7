#include "core/step_params.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.h"
#include "core/initial_state.h"
#include "core/surface_particles.h"
#include "core/viscosity_weiler2018.h"

namespace gs {

ParticleFields particle_fields(const PhysicsSpec& physics) {
  ParticleFields f;
  f.temperature = physics.heat || physics.viscosity;
  f.viscosity = physics.viscosity;
  f.color =
      physics.surface_tension && physics.surface_tension_model == SurfaceTensionModel::kMorris2000;
  f.normal =
      physics.surface_tension && physics.surface_tension_model == SurfaceTensionModel::kAkinci2013;
  return f;
}

namespace {

// Each material's heat terms (their constants take setup.solver.dt).
template <typename Real>
void set_heat_params(StepParams<Real>& p, const SimulationSetup& setup, double rho0) {
  const int materials = static_cast<int>(setup_materials(setup).size());
  for (int m = 0; m < materials && m < kMaxMaterials; ++m) {
    const SimulationSetup one = material_setup(setup, m);
    p.conduction[m] = HeatConductionOda::make<Real>(one, rho0);
    p.surface_heat[m] = SurfaceHeatTerms::make<Real>(one);
  }
}

}  // namespace

template <typename Real>
StepParams<Real> make_step_params(const SimulationSetup& setup, double rho0) {
  const PhysicsSpec& ph = setup.physics;
  const double s = setup.body.spacing;
  auto r = [](double v) { return static_cast<Real>(v); };

  StepParams<Real> p;
  p.kernel = make_kernel_coeffs<Real>(support_radius(setup));
  p.dt = r(setup.solver.dt);
  p.mass = r(setup.material.density * s * s * s);
  p.rho0 = r(rho0);
  p.surface_density = r(ph.surface_density_ratio * rho0);
  p.surface_offset = ph.surface_detection == SurfaceDetection::kOffset ? 1 : 0;
  p.surface_offset_flat = r(lattice_face_offset(support_radius(setup), s));
  p.lo_x = r(ph.domain_min.x);
  p.lo_y = r(ph.domain_min.y);
  p.lo_z = r(ph.domain_min.z);
  p.hi_x = r(ph.domain_max.x);
  p.hi_y = r(ph.domain_max.y);
  p.hi_z = r(ph.domain_max.z);
  p.restitution = r(ph.wall_restitution);
  auto wall = [&](const WallSpec& w) {
    const int c = w.condition == WallCondition::kNoSlip     ? kWallNoSlip
                  : w.condition == WallCondition::kFriction ? kWallFriction
                                                            : kWallFreeSlip;
    return WallParams<Real>{c, r(w.coefficient), r(0.5 * s)};
  };
  p.wall[kWallXMin] = p.wall[kWallXMax] = p.wall[kWallYMin] = p.wall[kWallYMax] = wall(ph.sides);
  p.wall[kWallZMin] = wall(ph.floor);
  p.wall[kWallZMax] = wall(ph.ceiling);

  p.glass_forces = GlassForces::make<Real>(setup);
  p.tool_forces = ToolForces::make<Real>(setup);
  p.particle_terms = ParticleTerms::make<Real>(setup);

  p.viscosity_implicit = ph.viscosity && ph.viscosity_solver == ViscositySolver::kImplicit ? 1 : 0;
  p.weiler_scale = r(weiler_lattice_scale(p, s));

  p.heat = ph.heat ? 1 : 0;
  set_heat_params(p, setup, rho0);
  return p;
}

template <typename Real>
void set_step_dt(StepParams<Real>& p, const SimulationSetup& setup, double rho0, double dt) {
  SimulationSetup at = setup;  // the heat terms take dt from the setup
  at.solver.dt = dt;
  p.dt = static_cast<Real>(dt);
  set_heat_params(p, at, rho0);
}

namespace {

constexpr double kToolStateVersion = 1;
constexpr int kValuesPerPull = 8;

}  // namespace

std::vector<double> ToolState::save() const {
  std::vector<double> v = {kToolStateVersion};
  for (const Pull& p : pull) {
    v.insert(v.end(), {p.gripping ? 1.0 : 0.0, p.seen ? 1.0 : 0.0, p.start.x, p.start.y, p.start.z,
                       p.previous.x, p.previous.y, p.previous.z});
  }
  return v;
}

void ToolState::load(const std::vector<double>& v) {
  const std::size_t expected = 1 + kMaxTweezers * kValuesPerPull;
  if (v.size() != expected)
    throw InputError("snapshot tool_state: expected " + std::to_string(expected) + " values, got " +
                     std::to_string(v.size()));
  if (v[0] != kToolStateVersion) {
    char version[32];
    std::snprintf(version, sizeof version, "%g", v[0]);
    throw InputError(std::string("snapshot tool_state: version ") + version +
                     " is not supported (allowed: 1)");
  }
  for (int t = 0; t < kMaxTweezers; ++t) {
    const double* q = v.data() + 1 + t * kValuesPerPull;
    pull[t].gripping = q[0] != 0;
    pull[t].seen = q[1] != 0;
    pull[t].start = {q[2], q[3], q[4]};
    pull[t].previous = {q[5], q[6], q[7]};
  }
}

template <typename Real>
void set_tool_params(StepParams<Real>& params, ToolState& state, const ToolCommands& tools) {
  if (tools.tweezers.size() > static_cast<std::size_t>(kMaxTweezers))
    throw InputError(std::to_string(tools.tweezers.size()) + " tweezers given; at most " +
                     std::to_string(kMaxTweezers) + " are supported");
  if (tools.burners.size() > static_cast<std::size_t>(kMaxBurners))
    throw InputError(std::to_string(tools.burners.size()) + " burners given; at most " +
                     std::to_string(kMaxBurners) + " are supported");
  const double dt = static_cast<double>(params.dt);
  params.tweezers_count = 0;
  for (int t = 0; t < kMaxTweezers; ++t) {
    ToolState::Pull& s = state.pull[t];
    const bool present = t < static_cast<int>(tools.tweezers.size());
    TweezersParams<Real>& tp = params.tool[t];
    tp = TweezersParams<Real>{};
    if (!present) {
      // A tweezers that disappeared while gripping lets go (its grip stays open: active = 0).
      if (s.gripping) params.tweezers_count = t + 1;
      s = ToolState::Pull{};
      continue;
    }
    params.tweezers_count = t + 1;
    const TweezersCommand& c = tools.tweezers[t];
    tp.started = c.grip && !s.gripping ? 1 : 0;
    tp.active = c.grip ? 1 : 0;
    if (tp.started) s.start = c.position;
    const Vec3d v = s.seen && !tp.started ? (c.position - s.previous) * (1.0 / dt) : Vec3d{};
    s.previous = c.position;
    s.seen = true;
    s.gripping = c.grip;
    tp.mx = static_cast<Real>(c.position.x);
    tp.my = static_cast<Real>(c.position.y);
    tp.mz = static_cast<Real>(c.position.z);
    tp.vx = static_cast<Real>(v.x);
    tp.vy = static_cast<Real>(v.y);
    tp.vz = static_cast<Real>(v.z);
    tp.sx = static_cast<Real>(s.start.x);
    tp.sy = static_cast<Real>(s.start.y);
    tp.sz = static_cast<Real>(s.start.z);
    tp.radius = static_cast<Real>(c.radius);
  }
  params.burner_count = static_cast<int>(tools.burners.size());
  for (int b = 0; b < params.burner_count; ++b) {
    const BurnerCommand& c = tools.burners[b];
    BurnerParams<Real>& bp = params.burner[b];
    bp.x = static_cast<Real>(c.position.x);
    bp.y = static_cast<Real>(c.position.y);
    bp.z = static_cast<Real>(c.position.z);
    bp.radius = static_cast<Real>(c.radius);
    bp.temperature = static_cast<Real>(c.temperature);
    bp.active = c.heat ? 1 : 0;
  }
}

template void set_step_dt<float>(StepParams<float>&, const SimulationSetup&, double, double);
template void set_step_dt<double>(StepParams<double>&, const SimulationSetup&, double, double);
template StepParams<float> make_step_params<float>(const SimulationSetup&, double);
template StepParams<double> make_step_params<double>(const SimulationSetup&, double);
template void set_tool_params<float>(StepParams<float>&, ToolState&, const ToolCommands&);
template void set_tool_params<double>(StepParams<double>&, ToolState&, const ToolCommands&);

}  // namespace gs
