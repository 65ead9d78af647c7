// A dump resumes only the scenario it was written with: every schema field that decides the
// trajectory (Field::decides_trajectory: body, material, physics, solver.dt, dt_safety, dt_max and
// precision, tool paths, heat passes, the timed output cadences that adaptive steps land on) must
// match; the others (the run's length, dt_min, backend, threads, camera, light, render, the other
// outputs, falcon, name) may change.
#pragma once

#include <string>
#include <vector>

#include "io/scenario.h"

namespace gs {

// The keys of the trajectory-deciding fields whose values differ between two resolved scenarios
// (Scenario::resolved_yaml), in schema order.
std::vector<std::string> trajectory_differences(const std::string& resolved_yaml_a,
                                                const std::string& resolved_yaml_b);

// Throws InputError naming the first differing field, with both values, when `dump` was written
// by a scenario whose trajectory differs from this one's.
void check_resume_compatible(const Scenario& scenario, const std::string& dump);

}  // namespace gs
