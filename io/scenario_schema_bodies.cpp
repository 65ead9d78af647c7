// The body and material keys: `body:` and `material:` for one body, the entries of `bodies:` for
// several (each a body with its own `material:`, which defaults to the scene's `material:`).
#include "core/body_shapes.h"
#include "core/initial_state.h"
#include "io/material_presets.h"
#include "io/scenario_schema.h"

namespace gs::schema {
namespace {

// The body keys under `prefix`; body(t) points at the body of t.
template <typename T, typename Body>
std::vector<Field<T>> body_fields_at(const std::string& prefix, Body body) {
  std::vector<Field<T>> t;
  t.push_back(choice<T, BodyShape>(
      prefix + "shape",
      "the particles of spacing inside: cube (particles_per_side), box (size), sphere (radius), "
      "ellipsoid (radii), rod (radius, length, axis), tube (radius, wall, length, axis)",
      {{"cube", BodyShape::kCube},
       {"box", BodyShape::kBox},
       {"sphere", BodyShape::kSphere},
       {"ellipsoid", BodyShape::kEllipsoid},
       {"rod", BodyShape::kRod},
       {"tube", BodyShape::kTube}},
      [body](T& s) { return &body(s)->shape; }));
  t.push_back(number<T>(prefix + "particles_per_side", "-",
                        between(kMinParticlesPerSide, kMaxParticlesPerSide), "cube: n^3 particles",
                        [body](T& s) { return &body(s)->particles_per_side; }));
  t.push_back(number<T>(prefix + "spacing", "m", above_to(0, 0.1),
                        "lattice spacing; the same for every body",
                        [body](T& s) { return &body(s)->spacing; }));
  t.push_back(number<T>(prefix + "center", "m", any(), "centre of the body",
                        [body](T& s) { return &body(s)->center; }));
  t.push_back(number<T>(prefix + "size", "m", above_to(0, 10),
                        "box: side lengths along x, y, z; round(side / spacing) particles each",
                        [body](T& s) { return &body(s)->size; }));
  t.push_back(number<T>(prefix + "radius", "m", above_to(0, 10),
                        "sphere radius; rod radius; tube outer radius",
                        [body](T& s) { return &body(s)->radius; }));
  t.push_back(number<T>(prefix + "radii", "m", above_to(0, 10),
                        "ellipsoid: semi-axes along x, y, z",
                        [body](T& s) { return &body(s)->radii; }));
  t.push_back(number<T>(prefix + "length", "m", above_to(0, 10), "rod, tube: length along the axis",
                        [body](T& s) { return &body(s)->length; }));
  t.push_back(number<T>(prefix + "wall", "m", above_to(0, 10),
                        "tube: wall thickness; at least one spacing, below radius",
                        [body](T& s) { return &body(s)->wall; }));
  t.push_back(number<T>(prefix + "axis", "-", between(-1e6, 1e6),
                        "rod, tube: direction of the axis; any non-zero length",
                        [body](T& s) { return &body(s)->axis; }));
  t.push_back(number<T>(prefix + "temperature", "degC", between(kAbsoluteZero, kHottest),
                        "initial temperature of every particle",
                        [body](T& s) { return &body(s)->temperature; }));
  t.push_back(choice<T, HolderKind>(
      prefix + "holder.kind",
      "rod: particles in a vertical rod through the centre are fixed; bottom_layer: the lowest "
      "layers are fixed",
      {{"rod", HolderKind::kRod},
       {"bottom_layer", HolderKind::kBottomLayer},
       {"none", HolderKind::kNone}},
      [body](T& s) { return &body(s)->holder.kind; }));
  t.push_back(number<T>(prefix + "holder.layers", "-", between(1, kMaxParticlesPerSide - 1),
                        "fixed layers (bottom_layer); fewer than the body has",
                        [body](T& s) { return &body(s)->holder.layers; }));
  t.push_back(number<T>(prefix + "holder.radius", "m", above_to(0, 0.1), "rod radius (rod)",
                        [body](T& s) { return &body(s)->holder.radius; }));
  t.push_back(number<T>(prefix + "holder.height", "m", between(0, 0.1),
                        "rod tip height above the lowest particle (rod)",
                        [body](T& s) { return &body(s)->holder.height; }));
  return t;
}

// The material keys under `prefix`; material(t) points at the material of t.
template <typename T, typename Material>
std::vector<Field<T>> material_fields_at(const std::string& prefix, Material material) {
  std::vector<Field<T>> t;
  Field<T> preset = make_field<T>(
      prefix + "preset", "choice", "-", join(material_preset_names(), ", "),
      "glass the other material keys default to (see io/material_presets.cpp); keys given "
      "explicitly win");
  preset.shape.kind = Shape::Kind::kChoice;
  preset.shape.choices = material_preset_names();
  preset.read = [material](T& s, const TreeNode& n, const std::string& path, Problems& p) {
    std::size_t index = 0;
    if (read_choice(n, path, material_preset_names(), index, p))
      *material(s) = material_preset(material_preset_names()[index]);
  };
  preset.write = [material](T& s) {
    return std::optional<TreeNode>(scalar_node(material(s)->name));
  };
  t.push_back(preset);
  t.push_back(number<T>(prefix + "density", "kg/m^3", between(100, 30000),
                        "rest density rho_0; the same for every body",
                        [material](T& s) { return &material(s)->density; }));
  t.push_back(number<T>(prefix + "vft.a", "log10(Pa s)", between(-20, 20),
                        "VFT: log10 mu = a + b / (T - t0), mu in Pa s (2.17)",
                        [material](T& s) { return &material(s)->vft_a; }));
  t.push_back(number<T>(prefix + "vft.b", "degC", above_to(0, 1e5), "VFT b",
                        [material](T& s) { return &material(s)->vft_b; }));
  t.push_back(number<T>(prefix + "vft.t0", "degC", between(kAbsoluteZero, 2000), "VFT t0",
                        [material](T& s) { return &material(s)->vft_t0; }));
  t.push_back(number<T>(prefix + "conductivity", "W/(m K)", above_to(0, 1000),
                        "thermal conductivity; the same for every body (heat model si)",
                        [material](T& s) { return &material(s)->conductivity; }));
  t.push_back(number<T>(prefix + "heat_capacity", "J/(kg K)", above_to(0, 1e5),
                        "specific heat capacity",
                        [material](T& s) { return &material(s)->heat_capacity; }));
  t.push_back(number<T>(prefix + "surface_tension", "N/m", between(0, 10),
                        "surface tension sigma (2.25)",
                        [material](T& s) { return &material(s)->surface_tension; }));
  t.push_back(
      number<T>(prefix + "emissivity", "-", between(0, 1),
                "radiative heat loss eps sigma_SB (T^4 - T_r^4) of surface particles; 0 = off",
                [material](T& s) { return &material(s)->emissivity; }));
  return t;
}

}  // namespace

std::vector<Field<Scenario>> body_fields() {
  std::vector<Field<Scenario>> t =
      body_fields_at<Scenario>("body.", [](Scenario& s) { return &s.body; });
  // Several bodies are written as `bodies:`, never as `body:` as well.
  for (Field<Scenario>& f : t)
    f.write = [write = f.write](Scenario& s) {
      return s.more_bodies.empty() ? write(s) : std::optional<TreeNode>();
    };
  return t;
}

std::vector<Field<Scenario>> material_fields() {
  return material_fields_at<Scenario>("material.", [](Scenario& s) { return &s.material; });
}

const std::vector<Field<MoreBody>>& body_entry_fields() {
  static const std::vector<Field<MoreBody>> table = [] {
    std::vector<Field<MoreBody>> t =
        body_fields_at<MoreBody>("", [](MoreBody& b) { return &b.body; });
    for (Field<MoreBody>& f :
         material_fields_at<MoreBody>("material.", [](MoreBody& b) { return &b.material; }))
      t.push_back(f);
    t[2].doc = "lattice spacing: the first entry's for all (an entry may repeat it)";
    return t;
  }();
  return table;
}

Field<Scenario> bodies_field() {
  Field<Scenario> f = make_field<Scenario>(
      "bodies", "list", "-", "at least 1 entry",
      "several bodies, each with the keys of body and its own material (entries below); "
      "instead of body");
  f.doc_default = "none: one body, `body`";
  f.shape.kind = Shape::Kind::kList;
  f.shape.min_items = 1;
  f.shape.entries = [] { return std::vector<EntryTable>{{"", shapes_of(body_entry_fields())}}; };
  f.read = [](Scenario& s, const TreeNode& n, const std::string& path, Problems& p) {
    if (n.kind != TreeNode::Kind::kSequence || n.items.empty()) {
      p.add(n.where, path + ": expected a list of at least 1 entry, got " + describe(n) +
                         " (allowed: a list of maps)");
      return;
    }
    std::vector<MoreBody> bodies;
    for (std::size_t i = 0; i < n.items.size(); ++i) {
      MoreBody b;
      b.material = s.material;  // the scene's material, unless the entry gives its own
      if (i > 0) b.body.spacing = bodies[0].body.spacing;
      read_table(body_entry_fields(), n.items[i], path + "." + std::to_string(i) + ".", b, p);
      bodies.push_back(std::move(b));
    }
    s.body = bodies[0].body;
    s.material = bodies[0].material;
    s.more_bodies.assign(bodies.begin() + 1, bodies.end());
  };
  f.write = [](Scenario& s) -> std::optional<TreeNode> {
    if (s.more_bodies.empty()) return std::nullopt;
    TreeNode seq;
    seq.kind = TreeNode::Kind::kSequence;
    MoreBody first{s.body, s.material};
    seq.items.push_back(write_table(body_entry_fields(), first));
    for (MoreBody& b : s.more_bodies) seq.items.push_back(write_table(body_entry_fields(), b));
    return seq;
  };
  return f;
}

}  // namespace gs::schema
