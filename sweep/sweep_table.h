// The sweep's results: one row per case with its swept values, status, the figures of its
// report.json, what its dump shows alone (pieces, first split, spike) and, when the sweep names a
// reference case, the metrics against it (analysis/run_comparison.h). Written as CSV (full
// precision, for scripts) and a Markdown table (4 significant digits, for reading).
#pragma once

#include <string>
#include <vector>

#include "sweep/sweep_cases.h"

namespace gs::sweep {

// The columns of the metrics against the reference case (analysis/run_comparison.h), in order.
inline constexpr const char* kReferenceColumns[] = {
    "hausdorff_m",       "mean_distance_m", "volume_fraction_l2",   "temperature_l2_degC",
    "split_time_diff_s", "spike_diff_m",    "image_mean_error_255", "image_failing_fraction"};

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

// One CSV field (RFC 4180: quoted when it holds a comma, quote or newline) and one Markdown table
// cell (| escaped, newlines as spaces).
std::string csv_cell(const std::string& s);
std::string markdown_cell(std::string s);

}  // namespace gs::sweep
