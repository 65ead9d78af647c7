// Every CUDA call and launch is checked: a failure becomes a gs::RunError that names the call, the
// source location and CUDA's own error text, so a GPU problem never passes silently or crashes.
#pragma once

#include <cuda_runtime.h>

namespace gs::cuda {

[[noreturn]] void throw_cuda_error(cudaError_t error, const char* what, const char* file, int line);

inline void check(cudaError_t error, const char* what, const char* file, int line) {
  if (error != cudaSuccess) throw_cuda_error(error, what, file, line);
}

}  // namespace gs::cuda

#define GS_CUDA_CHECK(call) ::gs::cuda::check((call), #call, __FILE__, __LINE__)
// After a kernel launch: launch-configuration errors show up only through cudaGetLastError.
#define GS_CUDA_CHECK_LAUNCH(label) ::gs::cuda::check(cudaGetLastError(), label, __FILE__, __LINE__)
