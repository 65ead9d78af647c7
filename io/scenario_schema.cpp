// The top-level scenario table. Defaults are not repeated here: they are the member initialisers
// of core/sim_spec.h and io/scenario.h, read back through each field's accessor.
#include "io/scenario_schema.h"

#include <cmath>

#include "core/initial_state.h"
#include "io/input_file.h"
#include "io/quality_presets.h"

namespace gs::schema {
namespace {

using S = Scenario;

// quality: applied to the tree before the table is read (io/quality_presets.h); the resolved
// scenario holds the knobs it set, not the name.
Field<S> quality_field() {
  std::vector<std::string> names;
  for (const QualityPreset& q : quality_presets()) names.push_back(q.name);
  Field<S> f = make_field<S>(
      "quality", "choice", "-", join(names, ", "),
      "speed-accuracy preset (docs/tradeoff.md): sets solver.dt auto, dt_safety, precision, "
      "viscosity tolerance, resolution factor and render volume and step; --set wins");
  f.doc_default = "none";
  f.shape.kind = Shape::Kind::kChoice;
  f.shape.choices = names;
  f.read = [](S&, const TreeNode&, const std::string&, Problems&) {};  // apply_quality read it
  f.write = [](S&) { return std::optional<TreeNode>(); };
  return f;
}

// solver.dt: a number, or auto (each step's dt from the stability limits, core/time_step.h).
Field<S> dt_field() {
  const Range range = above_to(0, 1);
  Field<S> f = make_field<S>(
      "solver.dt", "number or auto", "s", range.text() + ", or auto",
      "time step; auto: each step's dt is dt_safety x the tightest stability limit at the current "
      "largest speed and acceleration, within [dt_min, dt_max]");
  f.read = [range](S& s, const TreeNode& n, const std::string& path, Problems& p) {
    if (n.kind == TreeNode::Kind::kScalar && !n.quoted && n.scalar == "auto") {
      s.solver.dt_auto = true;
      return;
    }
    // A word other than auto is neither choice: say both.
    Problems mine;
    double dt = 0;
    if (!read_number(n, path, range, dt, mine)) {
      const bool number = mine.text().find("expected a number") == std::string::npos;
      p.add(n.where, path + ": " +
                         (number ? excerpt(n.scalar) + " is out of range"
                                 : "expected a number or auto, got " + describe(n)) +
                         " (allowed: " + range.text() + ", or auto)");
      return;
    }
    s.solver.dt = dt;
    s.solver.dt_auto = false;
  };
  Shape number_shape, auto_shape;
  number_shape.kind = Shape::Kind::kNumber;
  number_shape.range = range;
  auto_shape.kind = Shape::Kind::kChoice;
  auto_shape.choices = {"auto"};
  f.shape.kind = Shape::Kind::kAnyOf;
  f.shape.alternatives = {number_shape, auto_shape};
  f.write = [](S& s) {
    return std::optional<TreeNode>(
        scalar_node(s.solver.dt_auto ? "auto" : format_number(s.solver.dt)));
  };
  return f;
}

// end_time is another way to give steps; it is read after solver.dt. With a fixed dt it becomes
// steps and is not written back; with dt auto the run ends on it (core/sim_spec.h) and it is
// written instead of steps.
Field<S> end_time_field() {
  const Range range = above(0);
  Field<S> f = make_field<S>(
      "solver.end_time", "number", "s", range.text(),
      "run length in simulated time: with a fixed dt, steps = round(end_time / dt); with dt auto "
      "the last step lands on it; give steps or end_time, not both");
  f.doc_default = "none";
  f.shape.kind = Shape::Kind::kNumber;
  f.shape.range = range;
  f.read = [range](S& s, const TreeNode& n, const std::string& path, Problems& p) {
    double end_time = 0;
    if (!read_number(n, path, range, end_time, p)) return;
    if (s.solver.dt_auto) {
      s.solver.end_time = end_time;
      s.solver.steps = kMaxRunSteps;  // the time ends the run
      return;
    }
    const double steps = std::round(end_time / s.solver.dt);
    if (steps < 1 || steps > 1e12) {
      p.add(n.where, path + ": " + n.scalar + " s gives " + format_short(steps) +
                         " steps of solver.dt = " + format_short(s.solver.dt) +
                         " s (allowed: 1..1e12 steps)");
      return;
    }
    s.solver.steps = static_cast<long long>(steps);
  };
  f.write = [](S& s) {
    if (s.solver.end_time <= 0) return std::optional<TreeNode>();
    return std::optional<TreeNode>(scalar_node(format_number(s.solver.end_time)));
  };
  return f;
}

// physics.walls.<name>.condition and .coefficient; wall(s) points at the wall's spec.
template <typename Wall>
void add_wall_fields(std::vector<Field<S>>& t, const std::string& name, const std::string& what,
                     Wall wall) {
  const std::string key = "physics.walls." + name + ".";
  t.push_back(choice<S, WallCondition>(
      key + "condition",
      "glass touching " + what +
          ": free_slip keeps its tangential velocity, no_slip stops it, friction slows it by "
          "Coulomb friction (core/wall_contact_coulomb.h)",
      {{"free_slip", WallCondition::kFreeSlip},
       {"no_slip", WallCondition::kNoSlip},
       {"friction", WallCondition::kFriction}},
      [wall](S& s) { return &wall(s)->condition; }));
  t.push_back(number<S>(key + "coefficient", "-", between(0, 100),
                        "Coulomb friction coefficient mu (friction): |v_t| loses mu times the "
                        "normal velocity the wall takes",
                        [wall](S& s) { return &wall(s)->coefficient; }));
}

std::vector<Field<S>> make_scenario_fields() {
  std::vector<Field<S>> t;
  t.push_back(may_change_on_resume(
      text<S>("name", "run name used in reports", [](S& s) { return &s.name; })));
  t.back().doc_default = "file stem";
  t.push_back(may_change_on_resume(
      text<S>("description", "free text", [](S& s) { return &s.description; })));
  t.push_back(quality_field());

  for (Field<S>& f : body_fields()) t.push_back(std::move(f));
  for (Field<S>& f : material_fields()) t.push_back(std::move(f));
  t.push_back(bodies_field());

  t.push_back(
      flag<S>("physics.gravity.enabled", "apply gravity", [](S& s) { return &s.physics.gravity; }));
  t.push_back(number<S>("physics.gravity.vector", "m/s^2", between(-1000, 1000),
                        "gravitational acceleration",
                        [](S& s) { return &s.physics.gravity_vector; }));
  t.push_back(number<S>("physics.kernel.support_ratio", "-", between(1.2, 4),
                        "kernel support h over the lattice spacing; 3 for surface-tension-driven "
                        "flows (akinci2013 then rounds a drop near its linear rate; ~2.7x the "
                        "cost of 2; its gamma follows the ratio, docs/physics.md)",
                        [](S& s) { return &s.physics.smoothing_length_ratio; }));
  t.push_back(number<S>("physics.pressure.speed_of_sound", "m/s", above_to(0, 1e4),
                        "WCSPH stiffness k_p = c^2 (2.15)",
                        [](S& s) { return &s.physics.speed_of_sound; }));
  t.push_back(
      flag<S>("physics.pressure.tensile",
              "true: p = k_p (rho - rho0) below rho0 too (2.15; the thesis's), which gives a "
              "free surface a tension of its own; false: p >= 0, surface tension from the "
              "surface_tension model alone (docs/physics.md)",
              [](S& s) { return &s.physics.pressure_tensile; }));
  t.push_back(flag<S>("physics.viscosity.enabled", "VFT viscosity (2.16, 2.17)",
                      [](S& s) { return &s.physics.viscosity; }));
  t.push_back(
      number<S>("physics.viscosity.min", "Pa s", above(0),
                "clamp below (hot end); min <= max (min = max: one viscosity for the fluid glass)",
                [](S& s) { return &s.physics.viscosity_min; }));
  t.push_back(number<S>("physics.viscosity.max", "Pa s", above(0),
                        "clamp above: the explicit step's working range; max <= freeze_above",
                        [](S& s) { return &s.physics.viscosity_max; }));
  t.push_back(number<S>("physics.viscosity.constant", "Pa s", between(0, 1e12),
                        "> 0: every particle has this viscosity at any temperature (no VFT, "
                        "clamp or freezing; validation cases); 0: the VFT law",
                        [](S& s) { return &s.physics.viscosity_constant; }));
  t.push_back(number<S>("physics.viscosity.freeze_above", "Pa s", above(0),
                        "particles whose VFT viscosity exceeds this are rigid",
                        [](S& s) { return &s.physics.freeze_viscosity; }));
  t.push_back(choice<S, ViscositySolver>(
      "physics.viscosity.solver",
      "explicit: the force of (2.16), dt <= rho0 h^2 / (15 max); implicit: the solve of Weiler "
      "et al. 2018 (docs/physics.md), no viscous dt limit",
      {{"explicit", ViscositySolver::kExplicit}, {"implicit", ViscositySolver::kImplicit}},
      [](S& s) { return &s.physics.viscosity_solver; }));
  t.push_back(
      number<S>("physics.viscosity.tolerance", "-", inside(0, 1),
                "implicit: CG stops at |b - A v| <= tolerance |v_ref|, v_ref the velocities before "
                "the solve (its velocity error is at most the residual)",
                [](S& s) { return &s.physics.viscosity_tolerance; }));
  t.push_back(number<S>("physics.viscosity.max_iterations", "-", between(1, 100000),
                        "implicit: CG iterations per step at most",
                        [](S& s) { return &s.physics.viscosity_max_iterations; }));
  t.push_back(flag<S>("physics.viscosity.warm_start",
                      "implicit: start CG from the previous step's change of velocity",
                      [](S& s) { return &s.physics.viscosity_warm_start; }));
  t.push_back(choice<S, ViscosityPreconditioner>(
      "physics.viscosity.preconditioner",
      "implicit: CG's preconditioner: two_level, block Jacobi with a coarse level of the rigid "
      "motions of 4-spacing aggregates (docs/physics.md; ~5x fewer iterations on glass), or "
      "block_jacobi alone",
      {{"two_level", ViscosityPreconditioner::kTwoLevel},
       {"block_jacobi", ViscosityPreconditioner::kBlockJacobi}},
      [](S& s) { return &s.physics.viscosity_preconditioner; }));
  t.push_back(number<S>("physics.viscosity.unconverged_limit", "-", between(0, 1e12),
                        "implicit: solves that may stop at max_iterations (each a counted "
                        "warning) before the run stops with exit 1",
                        [](S& s) { return &s.physics.viscosity_unconverged_limit; }));
  t.push_back(flag<S>("physics.heat.enabled", "conduction, air cooling, burner (2.18-2.20)",
                      [](S& s) { return &s.physics.heat; }));
  t.push_back(choice<S, HeatModel>(
      "physics.heat.model", "si: SI rates scaled by dt; thesis: the thesis's per-step increments",
      {{"si", HeatModel::kSi}, {"thesis", HeatModel::kThesisPerStep}},
      [](S& s) { return &s.physics.heat_model; }));
  t.push_back(number<S>("physics.heat.air_temperature", "degC", between(kAbsoluteZero, kHottest),
                        "air temperature T_r", [](S& s) { return &s.physics.air_temperature; }));
  t.push_back(number<S>("physics.heat.air_heat_transfer", "W/(m^2 K)", between(0, 1e6),
                        "surface-to-air coefficient (si)",
                        [](S& s) { return &s.physics.air_heat_transfer; }));
  t.push_back(number<S>("physics.heat.burner_heat_transfer", "W/(m^2 K)", between(0, 1e6),
                        "flame-to-surface coefficient (si)",
                        [](S& s) { return &s.physics.burner_heat_transfer; }));
  t.push_back(choice<S, SurfaceDetection>(
      "physics.heat.surface_detection",
      "which particles touch air (air cooling, burner, radiation): offset: the neighbourhood's "
      "centre of mass is off the particle, each with its exposed area (docs/physics.md); "
      "density: rho <= surface_density_ratio rho_0 (the thesis)",
      {{"offset", SurfaceDetection::kOffset}, {"density", SurfaceDetection::kDensity}},
      [](S& s) { return &s.physics.surface_detection; }));
  t.push_back(number<S>("physics.heat.surface_density_ratio", "-", above_to(0, 1),
                        "density detection: rho <= ratio * rho_0 marks a surface particle",
                        [](S& s) { return &s.physics.surface_density_ratio; }));
  t.push_back(number<S>("physics.heat.thesis.lambda", "1/step", between(0, 1),
                        "conduction constant (thesis)",
                        [](S& s) { return &s.physics.thesis_lambda; }));
  t.push_back(number<S>("physics.heat.thesis.alpha", "1/step", between(0, 1),
                        "air cooling constant (thesis)",
                        [](S& s) { return &s.physics.thesis_alpha; }));
  t.push_back(number<S>("physics.heat.thesis.alpha_b", "1/step", between(0, 1),
                        "burner heating constant (thesis)",
                        [](S& s) { return &s.physics.thesis_alpha_b; }));
  t.push_back(flag<S>("physics.surface_tension.enabled",
                      "surface tension of material.surface_tension",
                      [](S& s) { return &s.physics.surface_tension; }));
  t.push_back(choice<S, SurfaceTensionModel>(
      "physics.surface_tension.model",
      "morris2000: the thesis's colour-field CSF (2.21-2.25), absent on a settled free surface; "
      "akinci2013 (the default): cohesion and curvature forces (Akinci et al. 2013) that act on "
      "a free surface (docs/physics.md)",
      {{"morris2000", SurfaceTensionModel::kMorris2000},
       {"akinci2013", SurfaceTensionModel::kAkinci2013}},
      [](S& s) { return &s.physics.surface_tension_model; }));
  t.push_back(flag<S>("physics.tweezers.enabled", "constriction-corrected tweezers (2.39)",
                      [](S& s) { return &s.physics.tweezers; }));
  t.push_back(number<S>("physics.tweezers.attraction", "m/s^2", between(0, 1e4),
                        "attraction acceleration k_p of (2.39)",
                        [](S& s) { return &s.physics.attraction; }));
  t.push_back(number<S>("physics.tweezers.grip_temperature", "degC",
                        between(kAbsoluteZero, kHottest), "colder particles are not gripped",
                        [](S& s) { return &s.physics.grip_temperature; }));
  t.push_back(flag<S>("physics.tweezers.attract_gripped",
                      "the thesis's attraction of gripped particles toward S (2.6): they move at "
                      "M's velocity plus dt k_p toward S, a drift that depends on dt (the thesis "
                      "preset's; docs/physics.md)",
                      [](S& s) { return &s.physics.attract_gripped; }));
  t.push_back(number<S>("physics.domain.min", "m", between(-100, 100),
                        "lower corner of the bounding box; below max on every axis",
                        [](S& s) { return &s.physics.domain_min; }));
  t.push_back(number<S>("physics.domain.max", "m", between(-100, 100),
                        "upper corner; the body must fit inside the box",
                        [](S& s) { return &s.physics.domain_max; }));
  t.push_back(number<S>("physics.domain.restitution", "-", between(0, 1),
                        "share of the normal velocity kept on wall contact",
                        [](S& s) { return &s.physics.wall_restitution; }));
  add_wall_fields(t, "floor", "the floor (domain.min z)", [](S& s) { return &s.physics.floor; });
  add_wall_fields(t, "ceiling", "the ceiling (domain.max z)",
                  [](S& s) { return &s.physics.ceiling; });
  add_wall_fields(t, "sides", "the four side walls (domain.min and max in x and y)",
                  [](S& s) { return &s.physics.sides; });

  t.push_back(dt_field());
  t.push_back(number<S>("solver.dt_safety", "-", above_to(0, 1),
                        "dt auto: share of the tightest stability limit each step takes",
                        [](S& s) { return &s.solver.dt_safety; }));
  // It stops a run, never changes a step: lowering it to resume a stopped run is its remedy.
  t.push_back(may_change_on_resume(
      number<S>("solver.dt_min", "s", above_to(0, 1),
                "dt auto: a step whose limit needs less stops the run (exit 1)",
                [](S& s) { return &s.solver.dt_min; })));
  t.push_back(number<S>("solver.dt_max", "s", above_to(0, 1), "dt auto: the largest step",
                        [](S& s) { return &s.solver.dt_max; }));
  t.push_back(may_change_on_resume(number<S>("solver.steps", "-", between(0, kMaxRunSteps),
                                             "steps of the whole run",
                                             [](S& s) { return &s.solver.steps; })));
  {
    auto write_steps = t.back().write;
    t.back().write = [write_steps](S& s) {  // solver.end_time stands for it (dt auto)
      return s.solver.end_time > 0 ? std::optional<TreeNode>() : write_steps(s);
    };
  }
  t.push_back(may_change_on_resume(end_time_field()));
  t.push_back(may_change_on_resume(choice<S, BackendKind>(
      "solver.backend", "auto: CUDA when a device is usable, else the CPU",
      {{"auto", BackendKind::kAuto}, {"cpu", BackendKind::kCpu}, {"cuda", BackendKind::kCuda}},
      [](S& s) { return &s.solver.backend; })));
  t.push_back(choice<S, Precision>("solver.precision", "working precision of the particle state",
                                   {{"float", Precision::kFloat}, {"double", Precision::kDouble}},
                                   [](S& s) { return &s.solver.precision; }));
  t.push_back(may_change_on_resume(number<S>("solver.threads", "-", between(0, 4096),
                                             "CPU threads, 0 = all",
                                             [](S& s) { return &s.solver.threads; })));

  t.push_back(tools_field());
  t.push_back(list<S, HeatPass>("heat_passes", "straight burner passes (entries below)",
                                &heat_pass_fields, 0, [](S& s) { return &s.heat_passes; }));

  t.push_back(may_change_on_resume(number<S>("camera.up", "-", any(),
                                             "up direction; not along the view direction",
                                             [](S& s) { return &s.camera.up; })));
  t.push_back(
      may_change_on_resume(number<S>("camera.fov", "deg", inside(0, 180), "vertical field of view",
                                     [](S& s) { return &s.camera.fov_deg; })));
  t.push_back(may_change_on_resume(list<S, CameraKeyframe>(
      "camera.keyframes", "camera path (entries below)", &camera_keyframe_fields, 1,
      [](S& s) { return &s.camera.keyframes; })));
  t.push_back(
      may_change_on_resume(number<S>("light.color", "-", between(0, 100), "linear RGB intensity",
                                     [](S& s) { return &s.light.color; })));
  t.push_back(may_change_on_resume(number<S>("light.ambient", "-", between(0, 1), "ambient term",
                                             [](S& s) { return &s.light.ambient; })));
  t.push_back(may_change_on_resume(
      list<S, LightKeyframe>("light.keyframes", "light path (entries below)",
                             &light_keyframe_fields, 1, [](S& s) { return &s.light.keyframes; })));
  return t;
}

}  // namespace

const std::vector<Field<S>>& scenario_fields() {
  static const std::vector<Field<S>> table = [] {
    std::vector<Field<S>> t = make_scenario_fields();
    // How frames look, what is written and how a Falcon maps: never the trajectory.
    // Except the timed cadences: dt auto lands its steps on their times.
    for (Field<S>& f : render_output_falcon_fields())
      t.push_back(f.key == "outputs.dump_interval" || f.key == "outputs.frame_interval"
                      ? f
                      : may_change_on_resume(f));
    return t;
  }();
  return table;
}

}  // namespace gs::schema
