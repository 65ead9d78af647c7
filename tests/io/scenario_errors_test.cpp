// Bad scenarios: each is reported once, at the exact file:line:column of the offending key or
// value, with what is wrong and what is allowed; several problems are all reported in one pass.
#include <gtest/gtest.h>

#include <cctype>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "io/scenario_yaml.h"

namespace gs {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The InputError text of loading `yaml` as "bad.yaml", or "" when it loads.
std::string problems_of(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  try {
    load_scenario_text(yaml, "bad.yaml", sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

struct BadCase {
  const char* label;
  const char* yaml;
  int line;             // 1-based line of the problem
  const char* marker;   // text that starts at the problem's column on that line
  const char* message;  // the key part of the message, right after "bad.yaml:L:C: "
};

// "bad.yaml:L:C: " with C where `marker` begins on line L of the YAML.
std::string location(const BadCase& c) {
  const std::string line = lines_of(c.yaml).at(c.line - 1);
  const std::size_t column = line.find(c.marker);
  EXPECT_NE(column, std::string::npos) << c.label << ": marker not on line " << c.line;
  return "bad.yaml:" + std::to_string(c.line) + ":" + std::to_string(column + 1) + ": ";
}

class BadScenario : public testing::TestWithParam<BadCase> {};

TEST_P(BadScenario, ReportsOneProblemAtItsLocation) {
  const BadCase& c = GetParam();
  const std::string text = problems_of(c.yaml);
  const std::vector<std::string> lines = lines_of(text);
  ASSERT_EQ(lines.size(), 1u) << c.label << " gave:\n" << text;
  EXPECT_EQ(lines[0].rfind(location(c) + c.message, 0), 0u)
      << c.label << "\n  got:      " << lines[0] << "\n  expected: " << location(c) << c.message;
}

const BadCase kBadCases[] = {
    {"unknown top-level key", "bdy:\n  spacing: 1.0e-3\n", 1, "bdy",
     "unknown key 'bdy' (did you mean 'body'?) (allowed: name, description, quality, body,"},
    {"unknown nested key", "body:\n  spacng: 1.0e-3\n", 2, "spacng",
     "unknown key 'body.spacng' (did you mean 'spacing'?) (allowed: shape, particles_per_side, "
     "spacing, center, size, radius, radii, length, wall, axis, temperature, holder)"},
    {"string where a number goes", "body:\n  spacing: abc\n", 2, "abc",
     "body.spacing: expected a number, got 'abc' (allowed: 0 < x <= 0.1)"},
    {"quoted number", "solver:\n  dt: \"1e-5\"\n", 2, "\"1e-5\"",
     "solver.dt: expected a number or auto, got the string \"1e-5\" (allowed: 0 < x <= 1, or "
     "auto)"},
    {"two elements for a vector", "body:\n  center: [0, 0]\n", 2, "[0, 0]",
     "body.center: expected a list of 3 numbers, got a list of 2 (allowed: [a, b, c], each any)"},
    {"integer out of range", "body:\n  particles_per_side: 900\n", 2, "900",
     "body.particles_per_side: 900 is out of range (allowed: 2..894)"},
    {"fraction for an integer", "solver:\n  steps: 2.5\n", 2, "2.5",
     "solver.steps: expected an integer, got '2.5' (allowed: 0..1e+12)"},
    {"unknown choice", "body:\n  holder: {kind: rodd}\n", 2, "rodd",
     "body.holder.kind: unknown choice 'rodd' (did you mean 'rod'?) (allowed: rod, bottom_layer, "
     "none)"},
    {"yes for a bool", "render:\n  enabled: yes\n", 2, "yes",
     "render.enabled: expected true or false, got 'yes' (allowed: true, false)"},
    {"below absolute zero", "body:\n  temperature: -300\n", 2, "-300",
     "body.temperature: -300 is out of range (allowed: -273.15..3000)"},
    {"vector component out of range", "light:\n  color: [1, 2e3, 1]\n", 2, "2e3",
     "light.color.1: 2e3 is out of range (allowed: 0..100)"},
    {"empty value", "solver:\n  dt:\n", 2, "dt",
     "solver.dt: expected a number or auto, got no value (allowed: 0 < x <= 1, or auto)"},
    {"steps and end_time together", "solver:\n  steps: 10\n  end_time: 0.1\n", 3, "0.1",
     "solver.end_time: contradicts solver.steps given at bad.yaml:2:10 (allowed: steps or "
     "end_time, not both)"},
    {"end_time under one step", "solver:\n  dt: 1.0e-3\n  end_time: 1.0e-5\n", 3, "1.0e-5",
     "solver.end_time: 1.0e-5 s gives 0 steps of solver.dt = 0.001 s (allowed: 1..1e12 steps)"},
    {"domain min not below max", "physics:\n  domain: {min: [0, -1, 0], max: [0, 1, 1]}\n", 2,
     "[0, 1, 1]", "physics.domain: min.x = 0 is not below max.x = 0 (allowed: min < max"},
    {"body outside the domain", "body:\n  center: [0, 0, 0.2]\n", 2, "[0, 0, 0.2]",
     "body: the particles span z = 0.1925..0.2075 m, outside physics.domain z = 0..0.1 m"},
    {"viscosity min above max", "physics:\n  viscosity: {min: 1e4, max: 1e3}\n", 2, "1e3",
     "physics.viscosity: min = 10000 is above max = 1000 (allowed: min <= max <= freeze_above; "
     "min = max: one viscosity for the fluid glass; physics.viscosity.constant: one viscosity "
     "for every particle)"},
    {"freeze below the clamp", "physics:\n  viscosity: {max: 1e3, freeze_above: 10}\n", 2, "10}",
     "physics.viscosity: freeze_above = 10 is below max = 1000"},
    {"misspelt tool kind", "tools:\n  - kind: twezers\n", 2, "twezers",
     "tools.0.kind: unknown choice 'twezers' (did you mean 'tweezers'?) (allowed: tweezers, "
     "burner)"},
    {"grip on a burner keyframe",
     "tools:\n  - kind: burner\n    keyframes:\n      - {t: 0, position: [0, 0, 0], grip: true}\n",
     4, "grip", "unknown key 'tools.0.keyframes.0.grip' (allowed: t, position, heat)"},
    {"temperature on tweezers",
     "tools:\n  - kind: tweezers\n    temperature: 1200\n    keyframes: [{position: [0, 0, 0]}]\n",
     3, "temperature",
     "unknown key 'tools.0.temperature' (allowed: kind, name, radius, keyframes)"},
    {"keyframes out of order",
     "tools:\n  - keyframes:\n      - {t: 0.1, position: [0, 0, 0]}\n"
     "      - {t: 0.1, position: [0, 0, 1]}\n",
     4, "0.1", "tools.0.keyframes.1.t: 0.1 is not after the previous keyframe's 0.1"},
    {"duplicate tool name",
     "tools:\n  - {name: left, keyframes: [{position: [0, 0, 0]}]}\n"
     "  - {name: left, keyframes: [{position: [0, 0, 0]}]}\n",
     3, "left", "tools.1.name: 'left' is already the name of tools.0 (allowed: unique names)"},
    {"tool without keyframes", "tools:\n  - kind: tweezers\n", 2, "kind",
     "tools.0.keyframes: missing (required: path and grip (entries below))"},
    {"keyframe without position", "tools:\n  - keyframes: [{t: 0}]\n", 2, "{t: 0}",
     "tools.0.keyframes.0.position: missing (required: tool position)"},
    {"empty keyframe list", "tools:\n  - keyframes: []\n", 2, "[]",
     "tools.0.keyframes: got 0 entries (allowed: at least 1 entry)"},
    {"tools not a list", "tools: {kind: burner}\n", 1, "{kind",
     "tools: expected a list, got a map (allowed: a list of maps)"},
    {"section not a map", "body: 5\n", 1, "5",
     "body: expected a map, got '5' (allowed keys: shape, particles_per_side, spacing, center,"},
    {"duplicate key", "body: {}\nbody: {}\n", 2, "body",
     "duplicate key 'body' (first given at bad.yaml:1:1)"},
    {"YAML syntax error", "body:\n  center: [0, 0\nsolver: {}\n", 3, ": {}", "YAML syntax error: "},
    {"unknown material preset", "material:\n  preset: pyrex\n", 2, "pyrex",
     "material.preset: unknown choice 'pyrex' (allowed: borosilicate, soda_lime)"},
    {"holder fixes every layer",
     "body:\n  particles_per_side: 4\n  holder: {kind: bottom_layer, layers: 4}\n", 3, "4}",
     "body.holder.layers: 4 would fix all 4 layers of the body (allowed: 1..3)"},
    {"sphere below one spacing", "body:\n  shape: sphere\n  radius: 0.5e-3\n", 3, "0.5e-3",
     "body.radius = 0.0005 m is below one spacing 0.001 m (allowed: at least body.spacing)"},
    {"tube wall as thick as the radius", "body:\n  shape: tube\n  radius: 3.0e-3\n  wall: 3.0e-3\n",
     4, "3.0e-3",
     "body.wall = 0.003 m is not thinner than the radius 0.003 m (allowed: wall < radius; a solid "
     "one is a rod)"},
    {"rod without a direction", "body:\n  shape: rod\n  axis: [0, 0, 0]\n", 3, "[0, 0, 0]",
     "body.axis = [0, 0, 0] has no direction (allowed: a vector of non-zero finite length)"},
    {"bodies overlapping",
     "bodies:\n  - {shape: sphere, radius: 3.0e-3, center: [0, 0, 0.02]}\n"
     "  - {shape: sphere, radius: 3.0e-3, center: [0, 0, 0.0245]}\n",
     3, "[0, 0, 0.0245]",
     "bodies.1.center: bodies 0 and 1 overlap: a particle of body 1 at (0, 0, 0.0215) m is 0.0005 "
     "m from one of body 0, closer than the spacing 0.001 m (allowed: bodies at least one spacing "
     "apart)"},
    {"bodies of two densities",
     "bodies:\n  - {shape: sphere, radius: 3.0e-3, center: [0, 0, 0.02]}\n"
     "  - {shape: sphere, radius: 3.0e-3, center: [0, 0, 0.03], material: {density: 2500}}\n",
     3, "2500",
     "bodies.1.material.density: 2500 kg/m^3 differs from the first body's 2230 kg/m^3 (allowed: "
     "one density for all bodies"},
    {"misspelt wall condition", "physics:\n  walls: {floor: {condition: noslip}}\n", 2, "noslip",
     "physics.walls.floor.condition: unknown choice 'noslip' (did you mean 'no_slip'?) (allowed: "
     "free_slip, no_slip, friction)"},
    {"frames without rendering", "render: {enabled: false}\noutputs: {frame_every: 10}\n", 2, "10",
     "outputs.frame_every: 10 asks for frames but render.enabled is false"},
    {"timed frames without rendering",
     "render: {enabled: false}\noutputs: {frame_interval: 0.01}\n", 2, "0.01",
     "outputs.frame_interval: 0.01 s asks for frames but render.enabled is false"},
    {"interval not a whole number of fixed steps",
     "solver: {dt: 2.0e-5}\noutputs:\n  dump_interval: 0.001033\n", 3, "0.001033",
     "outputs.dump_interval: 0.001033 s is not a whole number of steps of solver.dt = 2e-05 s "
     "(allowed: a multiple of solver.dt, e.g. 0.00104 s, or solver.dt: auto)"},
    {"same falcon button twice", "falcon:\n  grip_button: 1\n  mode_button: 1\n", 3, "1",
     "falcon.mode_button: 1 is also the grip_button (allowed: two different buttons)"},
    {"camera looking at itself",
     "camera:\n  keyframes: [{position: [0, 0, 1], target: [0, 0, 1]}]\n", 2, "[0, 0, 1]}",
     "camera.keyframes.0.target: equals the position"},
    {"heat pass without from", "heat_passes:\n  - {to: [0, 0, 0]}\n", 2, "{to",
     "heat_passes.0.from: missing (required: flame position at start)"},
    {"fov out of an open range", "camera:\n  fov: 180\n", 2, "180",
     "camera.fov: 180 is out of range (allowed: 0 < x < 180)"},
};

INSTANTIATE_TEST_SUITE_P(Scenario, BadScenario, testing::ValuesIn(kBadCases),
                         [](const testing::TestParamInfo<BadCase>& info) {
                           std::string name;
                           for (const char* c = info.param.label; *c != '\0'; ++c)
                             name += std::isalnum(static_cast<unsigned char>(*c)) ? *c : '_';
                           return name;
                         });

TEST(ScenarioErrors, AllProblemsAreReportedInFileOrder) {
  const std::string yaml =
      "body:\n"
      "  particles_per_side: 1\n"  // 2: out of range
      "  spacng: 1e-3\n"           // 3: unknown key
      "solver:\n"
      "  dt: fast\n"      // 5: not a number
      "  backend: gpu\n"  // 6: unknown choice
      "render:\n"
      "  background: [0, 0]\n"  // 8: two elements
      "tools:\n"
      "  - kind: burner\n"
      "    keyframes:\n"
      "      - {t: 0, position: [0, 0, 0], grip: true}\n";  // 12: tweezers key on a burner
  const std::vector<std::string> lines = lines_of(problems_of(yaml));
  ASSERT_EQ(lines.size(), 6u);
  EXPECT_EQ(lines[0].rfind("bad.yaml:2:23: body.particles_per_side: 1 is out of range", 0), 0u);
  EXPECT_EQ(lines[1].rfind("bad.yaml:3:3: unknown key 'body.spacng'", 0), 0u);
  EXPECT_EQ(lines[2].rfind("bad.yaml:5:7: solver.dt: expected a number or auto, got 'fast'", 0),
            0u);
  EXPECT_EQ(lines[3].rfind("bad.yaml:6:12: solver.backend: unknown choice 'gpu'", 0), 0u);
  EXPECT_EQ(lines[4].rfind("bad.yaml:8:15: render.background: expected a list of 3", 0), 0u);
  EXPECT_EQ(lines[5].rfind("bad.yaml:12:37: unknown key 'tools.0.keyframes.0.grip'", 0), 0u);
}

TEST(ScenarioErrors, MultiErrorFixtureNamesEveryProblem) {
  const std::string path = GS_TEST_DATA_DIR "/bad/many_errors.yaml";
  try {
    load_scenario(path);
    FAIL() << "many_errors.yaml loaded";
  } catch (const InputError& e) {
    const std::vector<std::string> lines = lines_of(e.what());
    ASSERT_EQ(lines.size(), 4u) << e.what();
    EXPECT_EQ(lines[0], path +
                            ":3:3: unknown key 'material.densty' (did you mean 'density'?) "
                            "(allowed: preset, density, vft, conductivity, heat_capacity, "
                            "surface_tension, emissivity)");
    EXPECT_EQ(lines[1], path +
                            ":5:9: material.vft.t0: 5000 is out of range "
                            "(allowed: -273.15..2000)");
    EXPECT_EQ(lines[2], path +
                            ":8:12: physics.heat.model: unknown choice 'sii' (did you mean "
                            "'si'?) (allowed: si, thesis)");
    EXPECT_EQ(lines[3], path + ":10:10: solver.steps: -5 is out of range (allowed: 0..1e+12)");
  }
}

TEST(ScenarioErrors, MissingFileIsAnInputErrorNamingIt) {
  const std::string path = GS_TEST_DATA_DIR "/bad/does_not_exist.yaml";
  try {
    load_scenario(path);
    FAIL() << "a missing file loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              path + ": cannot read scenario file: No such file or directory");
  }
}

}  // namespace
}  // namespace gs
