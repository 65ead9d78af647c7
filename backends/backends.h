// Builds the simulation backend a setup asks for: the CPU backend (core/cpu) or, where the build
// has it, the CUDA backend (core/cuda). The only place that knows which backends were built.
#pragma once

#include <memory>
#include <string>

#include "core/simulation.h"

namespace gs {

// kAuto picks CUDA when a device is usable, else the CPU. Throws RunError when the chosen backend
// cannot run here (not built, no GPU, out of device memory).
std::unique_ptr<Simulation> make_simulation(const SimulationSetup& setup);

// Whether the CUDA backend was built in, and the name of the usable device ("" when none).
bool cuda_built();
std::string cuda_device_name();

}  // namespace gs
