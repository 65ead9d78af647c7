// A case's output folder: what the sweep writes there besides the run's own outputs (case.yaml
// before it runs, failure.txt when it could not), and whether an earlier sweep finished it.
#pragma once

#include <string>

#include "sweep/sweep_cases.h"

namespace gs::sweep {

std::string case_dir(const SweepPlan& plan, const SweepCase& c);  // <out>/<folder>

// Finished: case.yaml says this base and these overrides, and report.json is complete with status
// "completed". A resumed sweep runs only the cases that are not.
bool case_finished(const SweepPlan& plan, const SweepCase& c);

// Before a case runs: the folder exists, an older report.json and failure.txt are gone (a case
// killed now is then never taken for finished) and case.yaml is written.
void prepare_case(const SweepPlan& plan, const SweepCase& c);

// The error that ended a case before it wrote its report.
void record_failure(const SweepPlan& plan, const SweepCase& c, const std::string& message);
// "" when there is none.
std::string recorded_failure(const SweepPlan& plan, const SweepCase& c);

}  // namespace gs::sweep
