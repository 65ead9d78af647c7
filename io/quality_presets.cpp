#include "io/quality_presets.h"

#include <algorithm>
#include <cmath>

#include "core/sim_spec.h"
#include "io/scenario.h"
#include "io/scenario_fields.h"

namespace gs {
namespace {

// The value of a key in the merged tree, or the default when the tree does not give it or gives
// something unreadable (the schema then reports it, once).
double number_at(const TreeNode& root, const std::string& path, double fallback) {
  const TreeNode* n = root.at_path(path);
  if (n == nullptr) return fallback;
  Problems ignored;
  double v = fallback;
  return schema::read_number(*n, path, schema::any(), v, ignored) ? v : fallback;
}

bool overridden(const std::vector<std::string>& overrides, const std::string& path) {
  return std::any_of(overrides.begin(), overrides.end(),
                     [&](const std::string& o) { return o.rfind(path + "=", 0) == 0; });
}

// solver.dt: auto, keeping what a fixed step counted in steps at the same simulated times: the run
// length (steps x dt becomes end_time) and the dump and frame cadences (every x dt becomes the
// interval), unless the tree gives them in time already or an override gives them in steps.
template <class Set>
void switch_to_adaptive_step(TreeNode& root, const std::vector<std::string>& overrides,
                             const Set& set) {
  set("solver.dt", "auto");
  const TreeNode* dt_node = root.at_path("solver.dt");
  if (dt_node != nullptr && dt_node->scalar == "auto") return;  // already adaptive
  const SolverSpec solver;
  const OutputSpec outputs;
  const double dt = number_at(root, "solver.dt", solver.dt);
  if (root.at_path("solver.end_time") == nullptr && !overridden(overrides, "solver.steps")) {
    const double steps = number_at(root, "solver.steps", static_cast<double>(solver.steps));
    if (TreeNode* s = root.find("solver")) s->erase("steps");
    set("solver.end_time", schema::format_number(steps * dt));
  }
  auto cadence = [&](const std::string& every, const std::string& interval, double fallback) {
    if (root.at_path("outputs." + interval) != nullptr || overridden(overrides, "outputs." + every))
      return;
    const double n = number_at(root, ("outputs." + every).c_str(), fallback);
    if (n > 0) set(("outputs." + interval).c_str(), schema::format_number(n * dt));
  };
  cadence("dump_every", "dump_interval", static_cast<double>(outputs.dump_every));
  cadence("frame_every", "frame_interval", static_cast<double>(outputs.frame_every));
}

}  // namespace

const std::vector<QualityPreset>& quality_presets() {
  // Chosen from the trade-off measurements of docs/tradeoff.md ("Quality presets").
  static const std::vector<QualityPreset> presets = {
      {"draft", 0.75, 0.9, "float", 1e-3, 64, 2.0},
      {"balanced", 1.0, 0.9, "float", 1e-4, 128, 1.0},
      {"reference", 1.25, 0.25, "double", 1e-6, 256, 0.5},
  };
  return presets;
}

void apply_quality(TreeNode& root, const std::vector<std::string>& overrides, Problems& problems) {
  // The quality the overrides leave, read where it was given.
  TreeNode probe = root;
  Problems ignored;
  for (const std::string& o : overrides) apply_override(probe, o, ignored);
  const TreeNode* q = probe.find("quality");
  if (q == nullptr) return;
  std::vector<std::string> names;
  for (const QualityPreset& p : quality_presets()) names.push_back(p.name);
  std::size_t index = 0;
  const bool known = schema::read_choice(*q, "quality", names, index, problems);
  const SourceLocation where = q->where;
  root.erase("quality");
  if (!known) return;
  const QualityPreset& p = quality_presets()[index];

  TreeNode knobs = schema::map_node();
  auto set = [&](const std::string& path, std::string text) {
    TreeNode v = schema::scalar_node(std::move(text));
    v.where = where;
    schema::insert_at_path(knobs, path, std::move(v));
  };
  // dt auto needs SI heat: the thesis's heat constants act once per step.
  const TreeNode* model = probe.at_path("physics.heat.model");
  const TreeNode* heat = probe.at_path("physics.heat.enabled");
  if (!overridden(overrides, "solver.dt") && model != nullptr && model->scalar == "thesis" &&
      !(heat != nullptr && heat->scalar == "false"))
    problems.add(where, "quality: " + p.name +
                            " sets solver.dt: auto, which needs physics.heat.model: si (the "
                            "thesis's heat constants act once per step); set physics.heat.model: "
                            "si, or keep a fixed step with --set solver.dt=...");
  else
    switch_to_adaptive_step(root, overrides, set);
  set("solver.dt_safety", schema::format_number(p.dt_safety));
  set("solver.precision", p.precision);
  set("physics.viscosity.tolerance", schema::format_number(p.tolerance));
  set("render.volume_resolution", std::to_string(p.volume_resolution));
  set("render.step", schema::format_number(p.ray_step));
  if (p.resolution != 1 && !overridden(overrides, "body.particles_per_side") &&
      !overridden(overrides, "body.spacing")) {
    // The same body (n spacings a side, the mass n^3 spacing^3 rho) at n' = factor n particles.
    const BodySpec defaults;
    const double n = number_at(root, "body.particles_per_side", defaults.particles_per_side);
    const double spacing = number_at(root, "body.spacing", defaults.spacing);
    const long long finer = std::max(2LL, std::llround(p.resolution * n));
    set("body.particles_per_side", std::to_string(finer));
    set("body.spacing", schema::format_number(spacing * n / static_cast<double>(finer)));
    if (const TreeNode* layers = root.at_path("body.holder.layers"); layers != nullptr) {
      const double given = number_at(root, "body.holder.layers", 1);
      set("body.holder.layers",
          std::to_string(std::max(1LL, std::llround(given * static_cast<double>(finer) / n))));
    }
  }
  merge_tree(root, knobs);
}

}  // namespace gs
