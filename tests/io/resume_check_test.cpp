// The resume check (io/resume_check.h) asks the schema which fields decide the trajectory: a
// changed physics, body, material, tool or time-step field refuses a resume, a changed length,
// backend, thread count, camera, light, render or output setting does not.
#include "io/resume_check.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/error.h"
#include "io/dump_hdf5.h"
#include "io/scenario_fields.h"
#include "io/scenario_schema.h"
#include "io/scenario_yaml.h"
#include "tests/io/scratch_dir.h"

namespace gs {
namespace {

const char* kScene =
    "body: {particles_per_side: 4}\n"
    "solver: {dt: 1.0e-5, steps: 20}\n"
    "heat_passes:\n"
    "  - {from: [0, 0, 0.03], to: [0, 0, 0.03], start: 0, duration: 1, radius: 5.0e-3,\n"
    "     temperature: 1500}\n";

std::string resolved(const std::vector<std::string>& sets = {}) {
  return load_scenario_text(kScene, "scene.yaml", sets).resolved_yaml;
}

TEST(ResumeCheck, FieldsThatDecideTheTrajectoryRefuse) {
  const std::string base = resolved();
  for (const std::string set :
       {"physics.viscosity.max=30", "body.temperature=1200", "material.density=2300",
        "solver.dt=2.0e-5", "solver.precision=double", "heat_passes.0.temperature=1400",
        "physics.heat.enabled=false", "material.preset=soda_lime"}) {
    const std::string key = set.substr(0, set.find('='));
    const std::vector<std::string> differ = trajectory_differences(base, resolved({set}));
    ASSERT_FALSE(differ.empty()) << set;
    // heat_passes.0.temperature is inside the list field `heat_passes`; a preset changes the
    // material's values, of which the preset's name comes first.
    const std::string field = key.rfind("heat_passes", 0) == 0 ? "heat_passes" : key;
    EXPECT_EQ(differ.front(), field) << set;
  }
}

TEST(ResumeCheck, FieldsThatOnlyShowOrLengthenARunDoNot) {
  const std::string base = resolved();
  for (const std::string set :
       {"solver.steps=40", "solver.backend=cpu", "solver.threads=1", "name=other",
        "description=more", "camera.fov=50", "light.ambient=0.2", "render.width=64",
        "render.glow=off", "outputs.dump_every=5", "outputs.directory=elsewhere",
        "falcon.scale=0.5"})
    EXPECT_EQ(trajectory_differences(base, resolved({set})), std::vector<std::string>{}) << set;
}

TEST(ResumeCheck, EverySectionButTheTrajectoryIsFreeToChange) {
  // The property in the schema: what decides is exactly body, material, physics, solver.dt (and
  // the adaptive dt's safety factor and cap) and precision, tools and heat_passes, and the timed
  // output cadences (adaptive steps land on their times); quality through the knobs it sets (the
  // dump holds those, not the name).
  for (const schema::Field<Scenario>& f : schema::scenario_fields()) {
    const std::string section = f.key.substr(0, f.key.find('.'));
    const bool decides = section == "body" || section == "material" || section == "physics" ||
                         section == "tools" || section == "heat_passes" || f.key == "solver.dt" ||
                         f.key == "solver.dt_safety" || f.key == "solver.dt_max" ||
                         f.key == "solver.precision" || f.key == "outputs.dump_interval" ||
                         f.key == "outputs.frame_interval" || f.key == "quality";
    EXPECT_EQ(f.decides_trajectory, decides) << f.key;
  }
}

TEST(ResumeCheck, ADumpOfAnotherTrajectoryIsRefusedNamingTheField) {
  const Scratch dir("resume-check");
  const std::string dump = (dir / "scene.h5").string();
  DumpWriter(dump, resolved(), "test");
  const Scenario same_but_longer = load_scenario_text(kScene, "scene.yaml", {"solver.steps=90"});
  EXPECT_NO_THROW(check_resume_compatible(same_but_longer, dump));
  const Scenario other = load_scenario_text(kScene, "scene.yaml", {"physics.viscosity.max=30"});
  try {
    check_resume_compatible(other, dump);
    FAIL() << "a changed viscosity clamp resumed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("physics.viscosity.max is 30 in the scenario but 25 in "
                                         "the dump"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace gs
