// Checks that involve more than one field (contradictions, bodies outside the domain, keyframe
// order); single fields are checked against the schema table as they are read.
#pragma once

#include "io/scenario.h"
#include "io/scenario_tree.h"

namespace gs {

// Reports every contradiction in `s`, located at the nodes of `root` (the merged tree) involved.
void check_scenario(const Scenario& s, const TreeNode& root, Problems& problems);

// Where the keys that core's check_setup names (solver.dt, body.*) were given in `root`.
std::vector<std::pair<std::string, std::string>> setup_origins(const TreeNode& root);

// Core's check_setup (stability limits, body in the domain) of the scenario's setup; its
// InputError is prefixed, as every scenario error is, with where the key it names was given.
void check_setup_located(const Scenario& s);

}  // namespace gs
