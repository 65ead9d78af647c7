// The sweep file (docs/sweep.md): a base scenario, --set overrides for every case, a grid of
// values (every combination) and zipped lists (advanced together), a reference case and the frame
// the metrics compare. Errors are FILE:LINE:COLUMN like the scenario's (io/scenario_tree.h).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "analysis/run_comparison.h"
#include "io/scenario_tree.h"

namespace gs::sweep {

struct SweepAxis {
  std::string key;               // dotted scenario path, "solver.dt"
  std::vector<TreeNode> values;  // one per step along the axis, each with its location
};

struct SweepSpec {
  std::string path;                  // the sweep file
  std::string base;                  // the base scenario, resolved against the sweep file's folder
  std::string out;                   // folder of the cases and tables
  std::vector<TreeEntry> sets;       // overrides of every case
  std::vector<SweepAxis> grid;       // cartesian product, first key slowest
  std::vector<SweepAxis> zip;        // equal lengths, one more (innermost) axis
  std::vector<TreeEntry> reference;  // swept key -> value of the reference case; empty: none
  analysis::FrameChoice frame;       // compared frame of each case and the reference
  int jobs = 1;                      // [-] cases run at the same time by each process (rank)
};

inline constexpr int kMaxJobs = 256;  // cases at a time per process: far above any GPU's need

// Throws InputError listing every problem of the file, one per line, "FILE:LINE:COLUMN: message".
SweepSpec load_sweep(const std::string& path);
SweepSpec load_sweep_text(const std::string& yaml, const std::string& path);

}  // namespace gs::sweep
