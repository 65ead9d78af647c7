// Scenario presets `quality: draft | balanced | reference` (io/quality_presets.h): the knobs each
// sets, the body kept the same size at another resolution, the run length and output cadences kept
// in simulated time when the step turns adaptive, the precedence (defaults < bases < the file <
// quality < --set), errors at FILE:LINE:COLUMN, and the resolved YAML reading back the same.
#include <gtest/gtest.h>

#include "core/error.h"
#include "core/initial_state.h"
#include "io/quality_presets.h"
#include "io/scenario_yaml.h"
#include "tests/io/scratch_dir.h"

namespace gs {
namespace {

// A scene of 16 particles a side 1 mm apart, a fixed step, its run and outputs counted in steps.
const char* kScene =
    "body: {particles_per_side: 16, spacing: 1.0e-3}\n"
    "solver: {dt: 2.0e-5, steps: 500, precision: double}\n"
    "outputs: {dump_every: 100, frame_every: 50}\n";

std::string problems_of(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  try {
    load_scenario_text(yaml, "s.yaml", sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(QualityPresets, DraftSetsEveryKnobAndKeepsTheBodyAndTheRunInTime) {
  const Scenario s = load_scenario_text(std::string(kScene) + "quality: draft\n", "s.yaml");
  EXPECT_EQ(s.body.particles_per_side, 12);                               // 0.75 x 16
  EXPECT_NEAR(s.body.particles_per_side * s.body.spacing, 16e-3, 1e-15);  // the same cube
  EXPECT_TRUE(s.solver.dt_auto);
  EXPECT_EQ(s.solver.dt_safety, 0.9);
  EXPECT_EQ(s.solver.precision, Precision::kFloat);  // the file's double loses to the preset
  EXPECT_EQ(s.physics.viscosity_tolerance, 1e-3);
  EXPECT_EQ(s.render.volume_resolution, 64);
  EXPECT_EQ(s.render.step, 2.0);
  // 500 steps of 2e-5 s, dumps every 100 and frames every 50 steps: the same simulated times.
  EXPECT_NEAR(s.solver.end_time, 0.01, 1e-15);
  EXPECT_NEAR(s.outputs.dump_interval, 2e-3, 1e-15);
  EXPECT_NEAR(s.outputs.frame_interval, 1e-3, 1e-15);
}

// A `bodies:` list (a rod and a cube on one lattice): every spacing becomes spacing / 0.75, the rod
// keeps its size in metres, the cube its side within half a spacing; the particles 0.75^3 as many
// within 20 % (the lattice's staircase at the surface of a rod 3 and 2.25 spacings in radius:
// measured 15 %).
TEST(QualityPresets, DraftRefinesEveryBodyOfABodiesList) {
  const std::string scene =
      "bodies:\n"
      "  - {shape: rod, radius: 3.0e-3, length: 0.02, spacing: 1.0e-3, center: [0, 0, 0.02]}\n"
      "  - {particles_per_side: 8, spacing: 1.0e-3, center: [0.02, 0, 0.02]}\n"
      "solver: {dt: 2.0e-5, steps: 500}\n"
      "physics: {heat: {model: si}}\n";
  const Scenario base = load_scenario_text(scene, "s.yaml");
  const Scenario s = load_scenario_text(scene + "quality: draft\n", "s.yaml");
  ASSERT_EQ(s.more_bodies.size(), 1u);
  EXPECT_NEAR(s.body.spacing, 1e-3 / 0.75, 1e-15);
  EXPECT_EQ(s.more_bodies[0].body.spacing, s.body.spacing);
  EXPECT_EQ(s.body.radius, 3e-3);
  EXPECT_EQ(s.body.length, 0.02);
  EXPECT_EQ(s.more_bodies[0].body.particles_per_side, 6);  // 0.75 x 8
  const double ratio = double(particle_count(s)) / double(particle_count(base));
  EXPECT_NEAR(ratio, 0.75 * 0.75 * 0.75, 0.2 * 0.75 * 0.75 * 0.75);
}

TEST(QualityPresets, EachPresetIsOneOfTheListedPoints) {
  for (const QualityPreset& q : quality_presets()) {
    const Scenario s = load_scenario_text(kScene, "s.yaml", {"quality=" + q.name});
    EXPECT_EQ(s.body.particles_per_side, std::llround(16 * q.resolution)) << q.name;
    EXPECT_EQ(s.solver.dt_safety, q.dt_safety) << q.name;
    EXPECT_EQ(s.solver.precision, q.precision == "double" ? Precision::kDouble : Precision::kFloat)
        << q.name;
    EXPECT_EQ(s.physics.viscosity_tolerance, q.tolerance) << q.name;
    EXPECT_EQ(s.render.volume_resolution, q.volume_resolution) << q.name;
  }
}

TEST(QualityPresets, SetWinsOverTheQualityAndAResolutionGivenByHandIsNotScaled) {
  const Scenario s = load_scenario_text(
      std::string(kScene) + "quality: draft\n", "s.yaml",
      {"solver.dt_safety=0.3", "body.particles_per_side=10", "solver.precision=double"});
  EXPECT_EQ(s.solver.dt_safety, 0.3);
  EXPECT_EQ(s.solver.precision, Precision::kDouble);
  EXPECT_EQ(s.body.particles_per_side, 10);
  EXPECT_EQ(s.body.spacing, 1.0e-3);
  EXPECT_TRUE(s.solver.dt_auto);  // the rest of the preset still holds
  // A fixed step given by --set keeps the run in steps.
  const Scenario fixed = load_scenario_text(std::string(kScene) + "quality: reference\n", "s.yaml",
                                            {"solver.dt=1.0e-5", "solver.steps=40"});
  EXPECT_FALSE(fixed.solver.dt_auto);
  EXPECT_EQ(fixed.solver.steps, 40);
  EXPECT_EQ(fixed.body.particles_per_side, 20);
}

TEST(QualityPresets, ABaseGivesItsQualityAndTheFileOrSetReplacesIt) {
  const Scratch files("quality-base");
  files.write("quick.yaml", std::string(kScene) + "quality: draft\n");
  const std::string inherits = files.write("a.yaml", "base: quick.yaml\n");
  const std::string own = files.write("b.yaml", "base: quick.yaml\nquality: reference\n");
  EXPECT_EQ(load_scenario(inherits).render.volume_resolution, 64);
  EXPECT_EQ(load_scenario(own).render.volume_resolution, 256);
  EXPECT_EQ(load_scenario(own, {"quality=balanced"}).render.volume_resolution, 128);
  // The preset's value beats the file's own knob even where a base set the quality.
  const std::string knob = files.write("c.yaml", "base: quick.yaml\nsolver: {dt_safety: 0.7}\n");
  EXPECT_EQ(load_scenario(knob).solver.dt_safety, 0.9);
}

TEST(QualityPresets, ABadValueAndAThesisHeatSceneAreReportedWhereTheQualityIs) {
  EXPECT_EQ(problems_of("body: {}\nquality: drfat\n"),
            "s.yaml:2:10: quality: unknown choice 'drfat' (allowed: draft, balanced, reference)");
  EXPECT_EQ(problems_of("body: {}\n", {"quality=fast"}),
            "--set quality=fast: quality: unknown choice 'fast' (allowed: draft, balanced, "
            "reference)");
  const std::string thesis = problems_of("physics: {heat: {model: thesis}}\nquality: balanced\n");
  EXPECT_EQ(thesis.rfind("s.yaml:2:10: quality: balanced sets solver.dt: auto, which needs "
                         "physics.heat.model: si",
                         0),
            0u)
      << thesis;
  EXPECT_EQ(
      problems_of("physics: {heat: {model: thesis}}\nquality: balanced\n", {"solver.dt=2.0e-5"}),
      "");
}

TEST(QualityPresets, TheResolvedScenarioHoldsTheKnobsAndReadsBackTheSame) {
  const Scenario s = load_scenario_text(std::string(kScene) + "quality: draft\n", "s.yaml");
  EXPECT_EQ(s.resolved_yaml.find("quality"), std::string::npos) << s.resolved_yaml;
  const Scenario again = load_scenario_text(s.resolved_yaml, "resolved.yaml");
  EXPECT_EQ(again.resolved_yaml.substr(again.resolved_yaml.find('\n')),
            s.resolved_yaml.substr(s.resolved_yaml.find('\n')));
}

}  // namespace
}  // namespace gs
