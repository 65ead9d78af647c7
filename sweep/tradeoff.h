// `glasssim tradeoff`: a sweep whose cases are measured against its reference case, read as one
// error against wall time with the Pareto front marked (docs/sweep.md, "Trade-off"): the cases no
// other case beats in both. Written as <out>/tradeoff.csv and tradeoff.md; tools/plot-tradeoff
// draws the CSV.
#pragma once

#include <string>
#include <vector>

#include "sweep/sweep_cases.h"
#include "sweep/sweep_table.h"

namespace gs::sweep {

struct TradeoffPoint {
  double cost = 0;   // [s] wall time
  double error = 0;  // [unit of the error column] >= 0
};

// on_front[i]: point i has finite coordinates and no other such point is at most as costly and
// at most as wrong while better in one of the two (equal points are both on the front).
std::vector<bool> pareto_front(const std::vector<TradeoffPoint>& points);

// The columns of the sweep's table an error can be read from (sweep_table.h's metrics against the
// reference); the error is the cell's absolute value.
const std::vector<std::string>& tradeoff_error_columns();

// Writes <out>/tradeoff.csv and <out>/tradeoff.md from the sweep's tables: per case its swept
// values, wall_time_s, the error and front ("front", "" or "reference"). The reference case is
// its own zero and is not on the front. Throws InputError when the plan has no reference case.
void write_tradeoff(const SweepPlan& plan, const SweepTables& tables,
                    const std::string& error_column);

}  // namespace gs::sweep
