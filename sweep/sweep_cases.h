// The cases of a sweep: one per combination of the grid's values and row of the zipped lists, each
// a set of --set overrides on the base scenario, checked completely before any case runs.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "io/scenario.h"
#include "sweep/sweep_file.h"

namespace gs::sweep {

struct SweepCase {
  std::string id;                                           // "solver.dt=1e-05,body.spacing=0.001"
  std::string folder;                                       // its output folder (a sanitised id)
  std::vector<std::pair<std::string, std::string>> values;  // swept key -> value text, in order
  std::vector<std::string> overrides;  // the sweep's set: first, then the swept values
  Scenario scenario;                   // the base with the overrides, validated
};

struct SweepPlan {
  SweepSpec spec;
  std::vector<std::string> keys;  // the swept keys, grid: first, in file order
  std::vector<SweepCase> cases;
  int reference = -1;  // index of the reference case; -1: none
};

// Expands and validates every case (load_scenario with its overrides). Throws InputError listing
// every problem: a bad value as "SWEEP:LINE:COLUMN: key=value: message" (the value's place in the
// sweep file), two cases whose folder names collide, a reference that names no case.
SweepPlan plan_sweep(const SweepSpec& spec);

}  // namespace gs::sweep
