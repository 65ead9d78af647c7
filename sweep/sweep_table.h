// The sweep's results: one row per case with its swept values, status, the figures of its
// report.json, what its dump shows alone (pieces, first split, spike) and, when the sweep names a
// reference case, the metrics against it (analysis/run_comparison.h). Written as CSV (full
// precision, for scripts) and a Markdown table (4 significant digits, for reading).
#pragma once

#include <string>
#include <vector>

#include "sweep/sweep_cases.h"

namespace gs::sweep {

struct CaseRun {
  int rank = -1;         // [-] the MPI rank (0 without MPI) that ran it now; -1: not run now
  bool resumed = false;  // finished by an earlier sweep, not run again
};

struct SweepTables {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> csv, markdown;  // cells per case, in case order
  int completed = 0;                                    // [-] cases with status completed
};

SweepTables gather_tables(const SweepPlan& plan, const std::vector<CaseRun>& runs);

// <out>/sweep.csv and <out>/sweep.md, each written atomically.
void write_tables(const SweepPlan& plan, const SweepTables& tables);

}  // namespace gs::sweep
