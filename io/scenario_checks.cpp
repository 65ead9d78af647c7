#include "io/scenario_checks.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <utility>

#include "core/body_shapes.h"
#include "core/error.h"
#include "core/initial_state.h"
#include "core/simulation.h"
#include "core/stability_limits.h"
#include "core/tool_path.h"
#include "io/file_name.h"
#include "io/input_file.h"
#include "io/scenario_fields.h"

namespace gs {
namespace {

using schema::format_short;

// The location of the deepest node of the tree on a dotted path (numeric parts index lists).
SourceLocation locate(const TreeNode& root, std::string_view path) {
  const TreeNode* node = &root;
  while (!path.empty()) {
    const std::size_t dot = path.find('.');
    const std::string_view part = path.substr(0, dot);
    const TreeNode* next = nullptr;
    if (node->kind == TreeNode::Kind::kMap) {
      next = node->find(part);
    } else if (node->kind == TreeNode::Kind::kSequence) {
      std::size_t index = 0;
      auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), index);
      if (ec == std::errc() && ptr == part.data() + part.size() && index < node->items.size())
        next = &node->items[index];
    }
    if (next == nullptr) break;
    node = next;
    path = dot == std::string_view::npos ? std::string_view() : path.substr(dot + 1);
  }
  return node->where;
}

// "body." for one body, "bodies.K." for body K of several.
std::string body_key(const Scenario& s, int k) {
  return s.more_bodies.empty() ? "body." : "bodies." + std::to_string(k) + ".";
}

double axis(const Vec3d& v, int a) {
  return a == 0 ? v.x : a == 1 ? v.y : v.z;
}
const char* axis_name(int a) {
  return a == 0 ? "x" : a == 1 ? "y" : "z";
}

void check_run_length(const TreeNode& root, Problems& p) {
  const TreeNode* steps = root.at_path("solver.steps");
  const TreeNode* end_time = root.at_path("solver.end_time");
  if (steps != nullptr && end_time != nullptr)
    p.add(end_time->where, "solver.end_time: contradicts solver.steps given at " +
                               steps->where.str() + " (allowed: steps or end_time, not both)");
}

void check_domain_and_body(const Scenario& s, const TreeNode& root, Problems& p) {
  const PhysicsSpec& ph = s.physics;
  bool domain_ok = true;
  for (int a = 0; a < 3; ++a) {
    if (axis(ph.domain_min, a) < axis(ph.domain_max, a)) continue;
    domain_ok = false;
    p.add(locate(root, "physics.domain.max"),
          std::string("physics.domain: min.") + axis_name(a) + " = " +
              format_short(axis(ph.domain_min, a)) + " is not below max." + axis_name(a) + " = " +
              format_short(axis(ph.domain_max, a)) + " (allowed: min < max on every axis)");
  }
  if (!domain_ok) return;
  if (root.find("body") != nullptr && root.find("bodies") != nullptr) {
    p.add(locate(root, "bodies"), "bodies: given with body at " + root.find("body")->where.str() +
                                      " (allowed: body for one body or bodies, not both)");
    return;
  }
  bool bodies_ok = true;
  for (int k = 0; k < body_count(s); ++k) {
    const BodySpec& b = body_at(s, k);
    const std::string key = body_key(s, k);
    if (k > 0 && b.spacing != s.body.spacing) {
      bodies_ok = false;
      p.add(locate(root, key + "spacing"),
            key + "spacing: " + format_short(b.spacing) + " m differs from the first body's " +
                format_short(s.body.spacing) + " m (allowed: one lattice spacing for all bodies)");
      continue;
    }
    const BodyProblem problem = body_dimension_problem(b);
    if (!problem.key.empty()) {
      bodies_ok = false;
      p.add(locate(root, key + problem.key), key + problem.message);
      continue;
    }
    const BodyExtent e = body_extent(b);
    for (int a = 0; a < 3; ++a) {
      const double lo = axis(e.lo, a), hi = axis(e.hi, a);
      if (lo >= axis(ph.domain_min, a) && hi <= axis(ph.domain_max, a)) continue;
      bodies_ok = false;
      p.add(locate(root, key + "center"),
            key.substr(0, key.size() - 1) + ": the particles span " + axis_name(a) + " = " +
                format_short(lo) + ".." + format_short(hi) + " m, outside physics.domain " +
                axis_name(a) + " = " + format_short(axis(ph.domain_min, a)) + ".." +
                format_short(axis(ph.domain_max, a)) +
                " m (allowed: a body inside the domain; move its center or widen the domain)");
    }
    const MaterialSpec& m = material_at(s, k);
    if (k > 0 && m.density != s.material.density)
      p.add(locate(root, key + "material.density"),
            key + "material.density: " + format_short(m.density) +
                " kg/m^3 differs from the first body's " + format_short(s.material.density) +
                " kg/m^3 (allowed: one density for all bodies: the SPH sums take one particle "
                "mass)");
    if (k > 0 && m.conductivity != s.material.conductivity &&
        s.physics.heat_model == HeatModel::kSi)
      p.add(locate(root, key + "material.conductivity"),
            key + "material.conductivity: " + format_short(m.conductivity) +
                " W/(m K) differs from the first body's " + format_short(s.material.conductivity) +
                " W/(m K) (allowed: one conductivity for all bodies, as conduction's pair term "
                "takes)");
  }
  if (!bodies_ok) return;
  if (static_cast<int>(setup_materials(s).size()) > kMaxMaterials)
    p.add(locate(root, "bodies"), "bodies: " + std::to_string(setup_materials(s).size()) +
                                      " different materials (allowed: at most " +
                                      std::to_string(kMaxMaterials) + ")");
  if (particle_count(s) > kMaxParticles)
    p.add(locate(root, s.more_bodies.empty() ? "body" : "bodies"),
          "the bodies hold " + std::to_string(particle_count(s)) + " particles (allowed: at most " +
              std::to_string(kMaxParticles) + ")");
  const BodyOverlap overlap = first_body_overlap(s);
  if (overlap.first >= 0)
    p.add(locate(root, body_key(s, overlap.second) + "center"),
          body_key(s, overlap.second) + "center: " + overlap.message);
}

void check_viscosity_and_holder(const Scenario& s, const TreeNode& root, Problems& p) {
  const PhysicsSpec& ph = s.physics;
  // min == max is a constant viscosity for the fluid glass, with the VFT law still deciding
  // what freezes (physics.viscosity.constant is one viscosity for every particle, none frozen).
  if (!(ph.viscosity_min <= ph.viscosity_max))
    p.add(locate(root, "physics.viscosity.max"),
          "physics.viscosity: min = " + format_short(ph.viscosity_min) +
              " is above max = " + format_short(ph.viscosity_max) +
              " (allowed: min <= max <= freeze_above; min = max: one viscosity for the fluid "
              "glass; physics.viscosity.constant: one viscosity for every particle)");
  if (!(ph.viscosity_max <= ph.freeze_viscosity))
    p.add(locate(root, "physics.viscosity.freeze_above"),
          "physics.viscosity: freeze_above = " + format_short(ph.freeze_viscosity) +
              " is below max = " + format_short(ph.viscosity_max) +
              " (allowed: min <= max <= freeze_above)");
  for (int k = 0; k < body_count(s); ++k) {
    const BodySpec& b = body_at(s, k);
    const HolderSpec& holder = b.holder;
    if (holder.kind != HolderKind::kBottomLayer || body_dimension_problem(b).key.size() > 0)
      continue;
    const int layers = body_lattice(b).count[2] - 2 * lowest_layer(b);
    if (holder.layers < layers) continue;
    const std::string key = body_key(s, k) + "holder.layers";
    p.add(locate(root, key), key + ": " + std::to_string(holder.layers) + " would fix all " +
                                 std::to_string(layers) + " layers of the body (allowed: 1.." +
                                 std::to_string(layers - 1) + ")");
  }
}

// Keyframe times of one list, strictly increasing.
template <typename Keyframe>
void check_times(const std::vector<Keyframe>& keys, const std::string& path, const TreeNode& root,
                 Problems& p) {
  for (std::size_t k = 1; k < keys.size(); ++k) {
    if (keys[k].time > keys[k - 1].time) continue;
    const std::string here = path + "." + std::to_string(k) + ".t";
    p.add(locate(root, here),
          here + ": " + format_short(keys[k].time) + " is not after the previous keyframe's " +
              format_short(keys[k - 1].time) + " (allowed: strictly increasing times)");
  }
}

void check_tools(const Scenario& s, const TreeNode& root, Problems& p) {
  for (std::size_t i = 0; i < s.tools.size(); ++i) {
    const std::string path = "tools." + std::to_string(i);
    for (std::size_t j = 0; j < i; ++j) {
      if (s.tools[j].name != s.tools[i].name) continue;
      p.add(locate(root, path + ".name"), path + ".name: '" + excerpt(s.tools[i].name) +
                                              "' is already the name of tools." +
                                              std::to_string(j) + " (allowed: unique names)");
      break;
    }
    check_times(s.tools[i].keyframes, path + ".keyframes", root, p);
  }
}

void check_camera_light_outputs(const Scenario& s, const TreeNode& root, Problems& p) {
  check_times(s.camera.keyframes, "camera.keyframes", root, p);
  check_times(s.light.keyframes, "light.keyframes", root, p);
  for (std::size_t k = 0; k < s.camera.keyframes.size(); ++k) {
    const CameraKeyframe& key = s.camera.keyframes[k];
    const Vec3d view = key.target - key.position;
    const std::string path = "camera.keyframes." + std::to_string(k);
    if (length_squared(view) == 0) {
      p.add(locate(root, path + ".target"),
            path + ".target: equals the position (allowed: a target away from the eye)");
    } else if (!std::isfinite(length_squared(view))) {
      p.add(locate(root, path + ".position"),
            path + ".position: so far from the target that the view distance overflows " +
                "(allowed: |target - position| below 1e150 m)");
    } else if (length_squared(cross(view, s.camera.up)) <=
               1e-12 * length_squared(view) * length_squared(s.camera.up)) {
      p.add(locate(root, "camera.up"), "camera.up: is zero or along the view direction of " + path +
                                           " (allowed: a direction across the view)");
    }
  }
  if (s.outputs.frame_every > 0 && !s.render.enabled)
    p.add(locate(root, "outputs.frame_every"),
          "outputs.frame_every: " + std::to_string(s.outputs.frame_every) +
              " asks for frames but render.enabled is false (allowed: 0 when rendering is off)");
  if (s.outputs.frame_interval > 0 && !s.render.enabled)
    p.add(locate(root, "outputs.frame_interval"),
          "outputs.frame_interval: " + format_short(s.outputs.frame_interval) +
              " s asks for frames but render.enabled is false (allowed: 0 when rendering is off)");
  // A fixed dt cannot land on an output time: the interval must be a whole number of steps.
  for (const auto& [name, interval] :
       {std::pair{"outputs.dump_interval", s.outputs.dump_interval},
        std::pair{"outputs.frame_interval", s.outputs.frame_interval}}) {
    if (interval <= 0 || s.solver.dt_auto) continue;
    const double steps = std::round(interval / s.solver.dt);
    if (steps < 1 || std::abs(steps * s.solver.dt - interval) > 1e-9 * interval)
      p.add(locate(root, name),
            std::string(name) + ": " + format_short(interval) +
                " s is not a whole number of steps of solver.dt = " + format_short(s.solver.dt) +
                " s (allowed: a multiple of solver.dt, e.g. " +
                format_short(std::max(steps, 1.0) * s.solver.dt) + " s, or solver.dt: auto)");
  }
  if (s.falcon.grip_button == s.falcon.mode_button)
    p.add(locate(root, "falcon.mode_button"),
          "falcon.mode_button: " + std::to_string(s.falcon.mode_button) +
              " is also the grip_button (allowed: two different buttons)");
}

// Names that become files and folders stay inside the output and working directories.
void check_output_names(const Scenario& s, const TreeNode& root, Problems& p) {
  const std::string name = file_name_problem(s.name);
  if (!name.empty())
    p.add(locate(root, "name"),
          std::string("name") + (root.find("name") ? "" : " (the file's stem)") + ": " + name);
  const std::string directory = output_directory_problem(s.outputs.directory);
  if (!directory.empty())
    p.add(locate(root, "outputs.directory"), "outputs.directory: " + directory);
}

}  // namespace

std::vector<std::pair<std::string, std::string>> setup_origins(const TreeNode& root) {
  std::vector<std::pair<std::string, std::string>> origins;
  for (const char* key : {"solver.dt", "body.particles_per_side", "body.spacing", "body.center"})
    origins.emplace_back(key, locate(root, key).str());
  return origins;
}

void check_setup_located(const Scenario& s) {
  try {
    check_setup(s);
    const ToolMotion tool = fastest_tweezers_motion(s.tools);
    if (tool.speed > 0)
      check_dt_at_tool_speed(s, rest_density(s), tool.speed,
                             "tweezers '" + tool.name + "' (" + format_short(tool.speed) +
                                 " m/s from t = " + format_short(tool.from) + " to " +
                                 format_short(tool.to) + " s)");
  } catch (const InputError& e) {
    const std::string message = e.what();
    // "solver.dt = ...", "body.spacing = ...", or "the body (...) does not fit the domain".
    const std::string key =
        message.rfind("the body", 0) == 0 ? "body.center" : message.substr(0, message.find(' '));
    for (const auto& [name, where] : s.setup_origins)
      if (name == key && !where.empty()) throw InputError(where + ": " + message);
    throw;
  }
}

void check_scenario(const Scenario& s, const TreeNode& root, Problems& problems) {
  check_output_names(s, root, problems);
  check_run_length(root, problems);
  check_domain_and_body(s, root, problems);
  check_viscosity_and_holder(s, root, problems);
  check_tools(s, root, problems);
  check_camera_light_outputs(s, root, problems);
}

}  // namespace gs
