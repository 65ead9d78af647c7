#include "io/resume_check.h"

#include "core/error.h"
#include "io/dump_hdf5.h"
#include "io/scenario_schema.h"
#include "io/scenario_yaml.h"

namespace gs {
namespace {

TreeNode parse_resolved(const std::string& yaml, const std::string& origin) {
  Problems problems;
  TreeNode root = parse_yaml(yaml, origin, problems);
  if (!problems.empty()) throw InputError(problems.text());
  return root;
}

// A field's value as the resolved YAML writes it, or "(none)" when it is absent.
std::string value_at(const TreeNode& root, const std::string& key) {
  const TreeNode* node = root.at_path(key);
  return node ? emit_flow(*node) : "(none)";
}

std::vector<std::string> differences(const TreeNode& a, const TreeNode& b) {
  std::vector<std::string> keys;
  for (const schema::Field<Scenario>& f : schema::scenario_fields())
    if (f.decides_trajectory && value_at(a, f.key) != value_at(b, f.key)) keys.push_back(f.key);
  return keys;
}

}  // namespace

std::vector<std::string> trajectory_differences(const std::string& resolved_yaml_a,
                                                const std::string& resolved_yaml_b) {
  return differences(parse_resolved(resolved_yaml_a, "scenario"),
                     parse_resolved(resolved_yaml_b, "scenario"));
}

void check_resume_compatible(const Scenario& scenario, const std::string& dump) {
  const TreeNode ours = parse_resolved(scenario.resolved_yaml, scenario.source_path);
  // Through the scenario loader first: the stored text is input like any other and is refused as
  // such (InputError) when it is not a valid scenario.
  const Scenario stored =
      load_scenario_text(read_dump_info(dump).scenario_yaml, dump + " (its stored scenario)");
  const TreeNode theirs = parse_resolved(stored.resolved_yaml, dump);
  const std::vector<std::string> keys = differences(ours, theirs);
  if (keys.empty()) return;
  const std::string& key = keys.front();
  throw InputError("--resume " + dump + ": " + key + " is " + value_at(ours, key) +
                   " in the scenario but " + value_at(theirs, key) + " in the dump (" +
                   std::to_string(keys.size()) +
                   " field(s) that decide the trajectory differ); resume with the same scenario "
                   "(the run's length, backend, threads, camera, light, render and outputs may "
                   "change)");
}

}  // namespace gs
