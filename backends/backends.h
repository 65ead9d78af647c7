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

// Makes GPU local_rank % (GPU count) the one this thread's later CUDA runs use (a sweep's MPI rank
// on a node of several GPUs). Does nothing without CUDA or a usable device.
void use_cuda_device_of_rank(int local_rank);

// Whether the CUDA backend was built in, and the name of the usable device ("" when none).
bool cuda_built();
std::string cuda_device_name();

}  // namespace gs
