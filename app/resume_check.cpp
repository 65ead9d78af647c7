#include "app/resume_check.h"

#include <yaml-cpp/yaml.h>

#include "core/error.h"
#include "io/dump_hdf5.h"
#include "io/scenario_yaml.h"

namespace gs::app {
namespace {

// The parts of a resolved scenario that decide the state trajectory.
YAML::Node trajectory_relevant(const std::string& resolved_yaml) {
  YAML::Node root = YAML::Load(resolved_yaml);
  YAML::Node kept;
  for (const char* key : {"body", "material", "physics", "tools", "heat_passes"})
    if (root[key]) kept[key] = root[key];
  if (root["solver"]) {
    kept["solver"]["dt"] = root["solver"]["dt"];
    kept["solver"]["precision"] = root["solver"]["precision"];
  }
  return kept;
}

}  // namespace

void check_resume_compatible(const Scenario& scenario, const std::string& dump) {
  const DumpContents info = read_dump_info(dump);
  // Through the scenario loader first: the stored text is input like any other (it may not be
  // YAML, or hold a self-referencing alias) and must be refused as such, with exit 2.
  const Scenario stored = load_scenario_text(info.scenario_yaml, dump + " (its stored scenario)");
  const YAML::Node ours = trajectory_relevant(scenario.resolved_yaml);
  const YAML::Node theirs = trajectory_relevant(stored.resolved_yaml);
  for (const char* key : {"body", "material", "physics", "tools", "heat_passes", "solver"}) {
    const std::string a = YAML::Dump(ours[key]);
    const std::string b = YAML::Dump(theirs[key]);
    if (a != b)
      throw InputError("--resume " + dump + ": the scenario's '" + key +
                       "' section differs from the one the dump was written with; resume with the "
                       "same scenario (only solver.steps, backend, threads, outputs, render, "
                       "camera and light may change)");
  }
}

}  // namespace gs::app
