// A dump resumes only the scenario it was written with: body, material, physics, time step,
// precision and tool paths must match (solver.steps, backend, threads, outputs and render may
// differ).
#pragma once

#include <string>

#include "io/scenario.h"

namespace gs::app {

// Throws InputError naming the first differing section when `dump` was written by another scene.
void check_resume_compatible(const Scenario& scenario, const std::string& dump);

}  // namespace gs::app
