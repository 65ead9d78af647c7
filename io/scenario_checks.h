// Checks that involve more than one field (contradictions, bodies outside the domain, keyframe
// order); single fields are checked against the schema table as they are read.
#pragma once

#include "io/scenario.h"
#include "io/scenario_tree.h"

namespace gs {

// Reports every contradiction in `s`, located at the nodes of `root` (the merged tree) involved.
void check_scenario(const Scenario& s, const TreeNode& root, Problems& problems);

}  // namespace gs
