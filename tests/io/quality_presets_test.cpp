// Scenario presets `quality: draft | balanced | reference` (io/quality_presets.h): the knobs each
// sets, the body kept the same size at another resolution, the run length and output cadences kept
// in simulated time when the step turns adaptive, the precedence (defaults < bases < the file <
// quality < --set), errors at FILE:LINE:COLUMN, and the resolved YAML reading back the same.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "io/quality_presets.h"
#include "io/scenario_yaml.h"

namespace gs {
namespace {

namespace fs = std::filesystem;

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

// A fresh directory of scenario files for one test, removed when the test ends.
class Files {
 public:
  explicit Files(const std::string& name)
      : dir_(fs::path(testing::TempDir()) /
             ("glasssim-quality-" + name + "-" + std::to_string(getpid()))) {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  ~Files() { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }

 private:
  fs::path dir_;
};

TEST(QualityPresets, ABaseGivesItsQualityAndTheFileOrSetReplacesIt) {
  Files files("base");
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
