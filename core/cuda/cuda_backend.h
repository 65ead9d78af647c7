// Entry points of the CUDA backend, compiled only when the build has CUDA (GLASSSIM_HAVE_CUDA).
#pragma once

#include <memory>
#include <string>

#include "core/simulation.h"

namespace gs::cuda {

// How the CUDA backend runs a step; the defaults are the fast path.
struct Options {
  // Capture the step into a CUDA graph and replay it (launch latency dominates small scenes).
  bool graphs = true;
  // Time every pass with CUDA events (launches directly, no graph): pass_times() then names each
  // pass of core/step.h; otherwise it holds one entry, "step", the GPU time of whole steps.
  // Either way pass_times() waits for the queued work, so a caller can time steps with it.
  bool time_passes = false;
  // [steps] how often the state is checked for NaN/Inf on the device (the check never waits for
  // the GPU; a bad value is reported at most two checks late, and always at snapshot/stats).
  int finite_check_every = 100;
  // Lanes (threads) sharing one particle in the neighbour passes: 1, 4, 8 or 16; 0 picks by the
  // particle count (a small scene gets several lanes per particle to fill the GPU).
  int lanes_per_particle = 0;
  // [particles] up to this many, a solver's loop (the implicit viscosity's CG) runs as one
  // persistent kernel (core/cuda/persistent_executor.h) instead of a kernel per pass; 0: never.
  // Small bodies are launch- and latency-bound; a large one fills the GPU with a kernel per pass.
  int fused_loops_up_to = 16384;
};

// Throws RunError with the CUDA error text when no device is usable or memory does not suffice.
std::unique_ptr<Simulation> make_simulation(const SimulationSetup& setup);
std::unique_ptr<Simulation> make_simulation(const SimulationSetup& setup, const Options& options);
// Name of the current device, or "" when no device is usable (never throws).
std::string device_name();
// Makes device local_rank % (device count) current for this host thread: each rank of a sweep on
// a node of several GPUs takes its own. Does nothing where no device is usable.
void use_device_of_rank(int local_rank);

}  // namespace gs::cuda
