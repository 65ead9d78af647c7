#include "backends/backends.h"

#include "core/cpu/simulation_cpu.h"
#include "core/error.h"

#ifdef GLASSSIM_HAVE_CUDA
#include "core/cuda/cuda_backend.h"
#endif

namespace gs {

bool cuda_built() {
#ifdef GLASSSIM_HAVE_CUDA
  return true;
#else
  return false;
#endif
}

std::string cuda_device_name() {
#ifdef GLASSSIM_HAVE_CUDA
  return cuda::device_name();
#else
  return "";
#endif
}

void use_cuda_device_of_rank([[maybe_unused]] int local_rank) {
#ifdef GLASSSIM_HAVE_CUDA
  cuda::use_device_of_rank(local_rank);
#endif
}

std::unique_ptr<Simulation> make_simulation(const SimulationSetup& setup) {
  switch (setup.solver.backend) {
    case BackendKind::kCpu:
      return cpu::make_simulation(setup);
    case BackendKind::kCuda:
#ifdef GLASSSIM_HAVE_CUDA
      return cuda::make_simulation(setup);
#else
      throw RunError(
          "this glasssim was built without the CUDA backend (configure with GLASSSIM_CUDA=ON)");
#endif
    case BackendKind::kAuto:
#ifdef GLASSSIM_HAVE_CUDA
      if (!cuda::device_name().empty()) return cuda::make_simulation(setup);
#endif
      return cpu::make_simulation(setup);
  }
  return cpu::make_simulation(setup);
}

}  // namespace gs
