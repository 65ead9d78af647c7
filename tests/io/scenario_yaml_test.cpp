// Loading scenarios: defaults, presets, base: chains (merge, cycles, errors located in the base),
// --set overrides, end_time, and the resolved YAML reading back to the same scenario.
#include <gtest/gtest.h>

#include "core/error.h"
#include "io/material_presets.h"
#include "io/scenario_fields.h"
#include "io/scenario_yaml.h"
#include "tests/io/scratch_dir.h"

namespace gs {
namespace {

std::string problems_of(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  try {
    load_scenario_text(yaml, "s.yaml", sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// YAML 1.1 (PyYAML) takes "2e-05" for a string: an exponent needs a mantissa point there.
TEST(ScenarioYaml, NumbersAreWrittenAsYaml11FloatsThatReadBackExactly) {
  EXPECT_EQ(schema::format_number(2e-5), "2.0e-05");
  EXPECT_EQ(schema::format_number(1e20), "1.0e+20");
  EXPECT_EQ(schema::format_number(-3.5e-7), "-3.5e-07");
  EXPECT_EQ(schema::format_number(0.1), "0.1");
  EXPECT_EQ(schema::format_number(1300), "1300");
  for (const double v : {2e-5, 1e20, 0.1, 1.0 / 3.0, 6.02214076e23, -1e-300})
    EXPECT_EQ(std::stod(schema::format_number(v)), v) << schema::format_number(v);
}

TEST(ScenarioYaml, EmptyScenarioHasTheStructDefaultsAndTheFileStemAsName) {
  const Scenario s = load_scenario_text("", "runs/pull-spike.yaml");
  EXPECT_EQ(s.name, "pull-spike");
  EXPECT_EQ(s.source_path, "runs/pull-spike.yaml");
  EXPECT_EQ(s.body.particles_per_side, BodySpec{}.particles_per_side);
  EXPECT_EQ(s.solver.steps, SolverSpec{}.steps);
  EXPECT_EQ(s.material.density, MaterialSpec{}.density);
  EXPECT_EQ(s.physics.heat_model, HeatModel::kSi);
  EXPECT_EQ(s.camera.keyframes.size(), 1u);
  EXPECT_TRUE(s.tools.empty());
}

// One viscosity for the fluid glass is a scenario of its own: min = max is accepted.
TEST(ScenarioYaml, ViscosityMinEqualToMaxIsAccepted) {
  const Scenario s = load_scenario_text(
      "physics:\n  viscosity: {solver: implicit, min: 1.0e4, max: 1.0e4}\n", "one.yaml");
  EXPECT_EQ(s.physics.viscosity_min, 1e4);
  EXPECT_EQ(s.physics.viscosity_max, 1e4);
}

TEST(ScenarioYaml, DefaultMaterialIsTheThesisBorosilicate) {
  // Corning 7740 as io/material_presets.cpp cites it: the thesis's VFT (2.17) in Pa s.
  for (const MaterialSpec& m :
       {material_preset("borosilicate"), load_scenario_text("", "d.yaml").material}) {
    EXPECT_EQ(m.name, "borosilicate");
    EXPECT_EQ(m.density, 2230.0);
    EXPECT_EQ(m.vft_a, -3.09);
    EXPECT_EQ(m.vft_b, 7071.0);
    EXPECT_EQ(m.vft_t0, 91.0);
    EXPECT_EQ(m.conductivity, 1.2);
    EXPECT_EQ(m.heat_capacity, 1200.0);
    EXPECT_EQ(m.surface_tension, 0.3);
  }
}

TEST(ScenarioYaml, PresetSetsDefaultsAndExplicitKeysWin) {
  const Scenario s = load_scenario_text("material: {preset: soda_lime, density: 2400}\n", "s.yaml");
  EXPECT_EQ(s.material.name, "soda_lime");
  EXPECT_EQ(s.material.density, 2400.0);
  EXPECT_EQ(s.material.vft_a, material_preset("soda_lime").vft_a);
  EXPECT_EQ(s.material.vft_t0, material_preset("soda_lime").vft_t0);
  // Soda-lime is the stiffer glass at lampworking heat: 10^(A + B/(T - T0)) at 1000 degC.
  const auto log_mu = [](const MaterialSpec& m, double t) {
    return m.vft_a + m.vft_b / (t - m.vft_t0);
  };
  EXPECT_NEAR(log_mu(material_preset("soda_lime"), 1000), 3.14, 0.05);
  EXPECT_NEAR(log_mu(material_preset("borosilicate"), 1000), 4.69, 0.05);
}

TEST(ScenarioYaml, ReadsEveryKindOfValue) {
  const Scenario s = load_scenario_text(
      "name: pull\n"
      "body: {particles_per_side: 8, center: [0.001, -2e-3, 0.03], holder: {kind: none}}\n"
      "physics: {gravity: {enabled: false}, heat: {model: thesis}}\n"
      "solver: {dt: 1e-5, steps: 1e6, precision: double}\n"
      "tools:\n"
      "  - {kind: tweezers, name: left, keyframes: [{t: 0, position: [0, 0, 0.04], grip: true},\n"
      "                                             {t: 1, position: [0, 0, 0.05]}]}\n"
      "  - kind: burner\n"
      "    temperature: 1400\n"
      "    keyframes: [{position: [0.01, 0, 0.03], heat: true}]\n",
      "s.yaml");
  EXPECT_EQ(s.name, "pull");
  EXPECT_EQ(s.body.particles_per_side, 8);
  EXPECT_EQ(s.body.center.y, -2e-3);
  EXPECT_EQ(s.body.holder.kind, HolderKind::kNone);
  EXPECT_FALSE(s.physics.gravity);
  EXPECT_EQ(s.physics.heat_model, HeatModel::kThesisPerStep);
  EXPECT_EQ(s.solver.steps, 1000000);
  EXPECT_EQ(s.solver.precision, Precision::kDouble);
  ASSERT_EQ(s.tools.size(), 2u);
  EXPECT_EQ(s.tools[0].name, "left");
  ASSERT_EQ(s.tools[0].keyframes.size(), 2u);
  EXPECT_TRUE(s.tools[0].keyframes[0].active);
  EXPECT_FALSE(s.tools[0].keyframes[1].active);
  EXPECT_EQ(s.tools[0].keyframes[1].position.z, 0.05);
  EXPECT_EQ(s.tools[1].kind, ToolKind::kBurner);
  EXPECT_EQ(s.tools[1].name, "burner1");
  EXPECT_EQ(s.tools[1].temperature, 1400.0);
  EXPECT_TRUE(s.tools[1].keyframes[0].active);
}

TEST(ScenarioYaml, EndTimeGivesRoundedSteps) {
  EXPECT_EQ(load_scenario_text("solver: {dt: 2e-5, end_time: 0.02}\n", "s.yaml").solver.steps,
            1000);
  EXPECT_EQ(load_scenario_text("solver: {dt: 3e-5, end_time: 0.0001}\n", "s.yaml").solver.steps, 3);
}

TEST(ScenarioYaml, BaseChainMergesMapsAndThisFileWins) {
  const Scratch files("scenario-base");
  files.write("presets/glass.yaml",
              "name: glass\n"
              "body: {particles_per_side: 10, temperature: 1400}\n"
              "material: {preset: soda_lime}\n"
              "tools: [{kind: burner, keyframes: [{position: [0, 0, 0]}]}]\n");
  files.write("presets/thesis.yaml",
              "base: glass.yaml\n"
              "body: {spacing: 5.0e-4}\n"
              "solver: {steps: 50}\n");
  const std::string top = files.write("runs/pull.yaml",
                                      "base: ../presets/thesis.yaml\n"
                                      "body: {temperature: 1300}\n"
                                      "solver: {end_time: 0.001}\n"
                                      "tools: []\n");
  const Scenario s = load_scenario(top);
  EXPECT_EQ(s.name, "pull");  // never inherited
  EXPECT_EQ(s.body.particles_per_side, 10);
  EXPECT_EQ(s.body.spacing, 5.0e-4);
  EXPECT_EQ(s.body.temperature, 1300.0);
  EXPECT_EQ(s.material.name, "soda_lime");
  EXPECT_EQ(s.solver.steps, 50);  // end_time 0.001 / dt 2e-5 replaces the base's steps
  EXPECT_TRUE(s.tools.empty());   // lists replace, not append
}

TEST(ScenarioYaml, ErrorsInABaseNameTheBaseFile) {
  const std::string child = GS_TEST_DATA_DIR "/bad/base_child.yaml";
  const std::string parent = GS_TEST_DATA_DIR "/bad/base_parent.yaml";
  try {
    load_scenario(child);
    FAIL() << "loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              child + ":4:10: render.width: 0 is out of range (allowed: 1..16384)\n" + parent +
                  ":3:12: body.spacing: expected a number, got 'thin' (allowed: 0 < x <= 0.1)");
  }
}

TEST(ScenarioYaml, BaseCycleIsAnErrorAtTheBaseKey) {
  const std::string a = GS_TEST_DATA_DIR "/bad/cycle_a.yaml";
  const std::string b = GS_TEST_DATA_DIR "/bad/cycle_b.yaml";
  try {
    load_scenario(a);
    FAIL() << "loaded";
  } catch (const InputError& e) {
    const std::string text = e.what();
    EXPECT_EQ(text.rfind(b + ":2:7: base: 'cycle_a.yaml' makes a cycle: ", 0), 0u) << text;
    EXPECT_NE(text.find("cycle_a.yaml -> "), std::string::npos) << text;
    EXPECT_NE(text.find("(allowed: a chain of bases that never repeats a file)"),
              std::string::npos);
  }
}

TEST(ScenarioYaml, MissingBaseIsAnErrorAtTheBaseKey) {
  EXPECT_EQ(problems_of("body: {}\nbase: nowhere.yaml\n"),
            "s.yaml:2:7: base: cannot read 'nowhere.yaml': No such file or directory (allowed: "
            "a path relative to this file)");
}

TEST(ScenarioYaml, OverridesSetScalarsVectorsAndListEntries) {
  const std::string yaml =
      "solver: {steps: 10}\n"
      "tools: [{keyframes: [{position: [0, 0, 0]}]}]\n";
  const Scenario s =
      load_scenario_text(yaml, "s.yaml",
                         {"solver.dt=1e-5", "body.center=[0, 0, 0.03]", "tools.0.radius=2e-3",
                          "tools.0.keyframes.0.grip=true", "material.preset=soda_lime",
                          "solver.end_time=1e-3", "description=hot and thin"});
  EXPECT_EQ(s.solver.dt, 1e-5);
  EXPECT_EQ(s.body.center.z, 0.03);
  EXPECT_EQ(s.tools[0].radius, 2e-3);
  EXPECT_TRUE(s.tools[0].keyframes[0].active);
  EXPECT_EQ(s.material.density, 2500.0);
  EXPECT_EQ(s.solver.steps, 100);  // --set end_time replaces the file's steps
  EXPECT_EQ(s.description, "hot and thin");
}

// A cadence comes in steps (dump_every, frame_every) or in simulated seconds (dump_interval,
// frame_interval), and a positive interval replaces the step count: a --set of either must replace
// the file's value of the other, or `--set outputs.frame_every=0` leaves the file's frame_interval
// (the shipped scenes' cadence) making frames.
TEST(ScenarioYaml, OverrideOfACadenceReplacesTheFilesOtherCadence) {
  const std::string yaml =
      "render: {enabled: true}\n"
      "outputs: {dump_interval: 0.05, frame_interval: 0.05}\n";
  const Scenario off =
      load_scenario_text(yaml, "s.yaml", {"outputs.frame_every=0", "outputs.dump_every=7"});
  EXPECT_EQ(off.outputs.frame_every, 0);
  EXPECT_EQ(off.outputs.frame_interval, 0.0);
  EXPECT_EQ(off.outputs.dump_every, 7);
  EXPECT_EQ(off.outputs.dump_interval, 0.0);

  const std::string in_steps =
      "render: {enabled: true}\n"
      "outputs: {dump_every: 10, frame_every: 20}\n";
  const Scenario timed = load_scenario_text(
      in_steps, "s.yaml", {"outputs.frame_interval=0.1", "outputs.dump_interval=0"});
  EXPECT_EQ(timed.outputs.frame_interval, 0.1);
  EXPECT_EQ(timed.outputs.frame_every, OutputSpec{}.frame_every);
  EXPECT_EQ(timed.outputs.dump_interval, 0.0);
  EXPECT_EQ(timed.outputs.dump_every, OutputSpec{}.dump_every);  // not the file's 10

  // Without a --set of the pair, the file keeps both of its cadences.
  const Scenario kept = load_scenario_text(yaml, "s.yaml", {"outputs.report=false"});
  EXPECT_EQ(kept.outputs.frame_interval, 0.05);
  EXPECT_EQ(kept.outputs.dump_interval, 0.05);
}

// The same between a file and its base: the file's cadence in steps replaces the base's in seconds.
TEST(ScenarioYaml, ACadenceInAFileReplacesItsBasesOtherCadence) {
  const Scratch files("scenario-cadence");
  files.write("base.yaml",
              "render: {enabled: true}\n"
              "outputs: {dump_interval: 0.05, frame_interval: 0.05}\n");
  const Scenario s = load_scenario(files.write("top.yaml",
                                               "base: base.yaml\n"
                                               "outputs: {frame_every: 0}\n"));
  EXPECT_EQ(s.outputs.frame_every, 0);
  EXPECT_EQ(s.outputs.frame_interval, 0.0);
  EXPECT_EQ(s.outputs.dump_interval, 0.05);  // the other pair is the base's
}

TEST(ScenarioYaml, BadOverridesNameTheOverride) {
  EXPECT_EQ(problems_of("", {"solver.dt=abc"}),
            "--set solver.dt=abc: solver.dt: expected a number or auto, got 'abc' (allowed: 0 < x "
            "<= 1, or auto)");
  EXPECT_EQ(problems_of("", {"solver.dtt=1"}),
            "--set solver.dtt=1: unknown key 'solver.dtt' (did you mean 'dt'?) (allowed: dt, "
            "dt_safety, dt_min, dt_max, steps, end_time, backend, precision, threads)");
  EXPECT_EQ(problems_of("", {"solver.dt"}),
            "--set solver.dt: expected key.path=value (allowed: e.g. solver.dt=1e-5, "
            "body.center=[0,0,0.02])");
  EXPECT_EQ(problems_of("", {"tools.0.radius=1e-3"}),
            "--set tools.0.radius=1e-3: 'tools' has no entry 0 (allowed: indices into a list "
            "the scenario gives)");
  EXPECT_EQ(problems_of("tools: [{keyframes: [{position: [0, 0, 0]}]}]\n", {"tools.1.name=x"}),
            "--set tools.1.name=x: 'tools' has no entry 1 (allowed: 0..0)");
  EXPECT_EQ(problems_of("body: {spacing: 1e-3}\n", {"body.spacing.x=1"}),
            "--set body.spacing.x=1: 'body.spacing' is a single value, so 'body.spacing.x' does "
            "not exist");
  EXPECT_EQ(problems_of("", {"body.spacing.x=1"}),
            "--set body.spacing.x=1: body.spacing: expected a number, got a map (allowed: 0 < x "
            "<= 0.1)");
  EXPECT_EQ(problems_of("", {"body.center=[0, 0"}),
            "--set body.center=[0, 0: YAML syntax error: end of sequence flow not found");
  EXPECT_EQ(
      load_scenario_text("physics:\n", "s.yaml", {"physics.heat.model=thesis"}).physics.heat_model,
      HeatModel::kThesisPerStep);
}

TEST(ScenarioYaml, ProblemsOfFileAndOverridesComeTogether) {
  EXPECT_EQ(problems_of("render:\n  width: -1\n", {"render.height=0"}),
            "s.yaml:2:10: render.width: -1 is out of range (allowed: 1..16384)\n"
            "--set render.height=0: render.height: 0 is out of range (allowed: 1..16384)");
}

TEST(ScenarioYaml, ResolvedYamlReadsBackToTheSameScenario) {
  const Scratch files("scenario-roundtrip");
  files.write("base.yaml",
              "material: {preset: soda_lime, surface_tension: 0.25}\n"
              "body: {temperature: 1234.5678901234567, holder: {kind: bottom_layer, layers: 2}}\n");
  const std::string top = files.write(
      "top.yaml",
      "base: base.yaml\n"
      "description: \"a \\\"quoted\\\" true: thing\"\n"
      "physics: {heat: {model: thesis, thesis: {lambda: 3e-4}}, viscosity: {max: 500}}\n"
      "solver: {end_time: 0.01, backend: cpu, threads: 2}\n"
      "tools:\n"
      "  - {kind: tweezers, name: t, radius: 1e-3,\n"
      "     keyframes: [{t: 0, position: [0, 0, 0.03], grip: true}, {t: 0.5, position: [0, 0, "
      "0.04]}]}\n"
      "  - {kind: burner, name: b, temperature: 1450, keyframes: [{position: [0.01, 0, 0.02], "
      "heat: true}]}\n"
      "heat_passes: [{from: [0, 0, 0], to: [0.01, 0, 0], start: 0.1, duration: 0.2}]\n"
      "camera: {fov: 40, keyframes: [{t: 0, position: [0, -0.1, 0.02]}, {t: 1}]}\n"
      "light: {color: [1, 0.9, 0.8], keyframes: [{position: [0, 0, 1]}]}\n"
      "render: {glow: thesis, gl: osmesa, wavelengths_nm: [650, 530, 450]}\n"
      "outputs: {directory: \"out dir\", frame_every: 5, report: false}\n"
      "falcon: {rotation_deg: [90, 0, -45], grip_button: 2}\n");
  const Scenario a = load_scenario(top, {"render.width=320"});
  const Scenario b = load_scenario_text(a.resolved_yaml, "resolved.yaml");
  EXPECT_EQ(b.resolved_yaml, a.resolved_yaml);
  EXPECT_EQ(b.name, "top");
  EXPECT_EQ(b.description, "a \"quoted\" true: thing");
  EXPECT_EQ(b.body.temperature, 1234.5678901234567);
  EXPECT_EQ(b.body.holder.layers, 2);
  EXPECT_EQ(b.material.name, "soda_lime");
  EXPECT_EQ(b.material.surface_tension, 0.25);
  EXPECT_EQ(b.physics.thesis_lambda, 3e-4);
  EXPECT_EQ(b.solver.steps, 500);
  EXPECT_EQ(b.solver.backend, BackendKind::kCpu);
  ASSERT_EQ(b.tools.size(), 2u);
  EXPECT_EQ(b.tools[1].kind, ToolKind::kBurner);
  EXPECT_TRUE(b.tools[1].keyframes[0].active);
  EXPECT_EQ(b.tools[0].keyframes[1].time, 0.5);
  ASSERT_EQ(b.heat_passes.size(), 1u);
  EXPECT_EQ(b.heat_passes[0].duration, 0.2);
  EXPECT_EQ(b.camera.keyframes.size(), 2u);
  EXPECT_EQ(b.render.glow, GlowMode::kThesis);
  EXPECT_EQ(b.render.width, 320);
  EXPECT_EQ(b.outputs.directory, "out dir");
  EXPECT_EQ(b.falcon.rotation_deg[2], -45.0);
  EXPECT_EQ(a.resolved_yaml.find("base:"), std::string::npos);
  EXPECT_EQ(a.resolved_yaml.find("end_time"), std::string::npos);
}

TEST(ScenarioYaml, TheCliTestSceneLoads) {
  const Scenario s = load_scenario(GS_TEST_DATA_DIR "/../app/tiny.yaml");
  EXPECT_EQ(s.name, "tiny");
  EXPECT_EQ(s.body.particles_per_side, 6);
  ASSERT_EQ(s.tools.size(), 2u);
  EXPECT_EQ(s.tools[1].kind, ToolKind::kBurner);
}

}  // namespace
}  // namespace gs
