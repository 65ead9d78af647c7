// Entry points of the CUDA backend, compiled only when the build has CUDA (GLASSSIM_HAVE_CUDA).
#pragma once

#include <memory>
#include <string>

#include "core/simulation.h"

namespace gs::cuda {

// Throws RunError with the CUDA error text when no device is usable or memory does not suffice.
std::unique_ptr<Simulation> make_simulation(const SimulationSetup& setup);
// Name of device 0, or "" when no device is usable (never throws).
std::string device_name();

}  // namespace gs::cuda
