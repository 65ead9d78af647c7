// `glasssim sweep`: runs the cases a previous sweep has not finished (in this process, `jobs` at a
// time, or over MPI ranks, each `jobs` at a time), then gathers the tables. How one case runs is
// the caller's (app/ wires the run loop).
#pragma once

#include <functional>
#include <string>

#include "sweep/dispatch.h"
#include "sweep/sweep_cases.h"
#include "sweep/sweep_table.h"

namespace gs::sweep {

// Runs one case with its outputs in `dir`; returns the run's exit code; may throw. With jobs > 1
// it is called from several threads at once (app/ then runs each case in a child process).
using CaseRunner = std::function<int(const SweepCase& c, const std::string& dir)>;

struct SweepOptions {
  bool quiet = false;  // no line per case on stderr
  int jobs = 1;        // [-] cases at a time in this process (each MPI rank)
  StartWorker start_worker = [](int) {};
  // The root's, once the tables are written (`tradeoff` writes its own from them); may throw.
  std::function<void(const SweepTables&)> after_tables = [](const SweepTables&) {};
};

// Returns the exit code: 0 when every case completed, 1 when one failed, 128 + signal when a case
// was interrupted (the cases not run yet are left for a resumed sweep). The root writes the tables
// (sweep_table.h) in every case, the others return 0.
int run_sweep(const SweepPlan& plan, const CaseRunner& run_case, const SweepOptions& options);

}  // namespace gs::sweep
