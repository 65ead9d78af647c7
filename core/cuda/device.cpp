#include "core/cuda/device.h"

#include <cuda_runtime.h>

#include <cstdio>

#include "core/cuda/cuda_backend.h"
#include "core/cuda/cuda_check.h"
#include "core/error.h"

namespace gs::cuda {

namespace {

std::string gib(std::size_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", static_cast<double>(bytes) / (1024.0 * 1024.0 * 1024.0));
  return text;
}

}  // namespace

DeviceInfo require_device() {
  int count = 0;
  const cudaError_t error = cudaGetDeviceCount(&count);
  if (error != cudaSuccess) {
    // Clear the sticky error so later runtime calls in this process report their own failures.
    cudaGetLastError();
    throw RunError(std::string("no usable CUDA device: ") + cudaGetErrorString(error) + " (" +
                   cudaGetErrorName(error) + ")");
  }
  if (count == 0) throw RunError("no usable CUDA device: the driver reports 0 devices");
  int device = 0;
  GS_CUDA_CHECK(cudaGetDevice(&device));
  cudaDeviceProp properties{};
  GS_CUDA_CHECK(cudaGetDeviceProperties(&properties, device));
  DeviceInfo info;
  info.name = properties.name;
  info.multiprocessors = properties.multiProcessorCount;
  GS_CUDA_CHECK(cudaMemGetInfo(&info.free_bytes, &info.total_bytes));
  return info;
}

void use_device_of_rank(int local_rank) {
  int count = 0;
  if (cudaGetDeviceCount(&count) != cudaSuccess || count == 0) {
    cudaGetLastError();  // no device: the runs report it when they ask for one
    return;
  }
  GS_CUDA_CHECK(cudaSetDevice(local_rank % count));
}

void require_device_memory(long long particles, std::size_t bytes) {
  std::size_t free_bytes = 0, total_bytes = 0;
  GS_CUDA_CHECK(cudaMemGetInfo(&free_bytes, &total_bytes));
  if (bytes > free_bytes)
    throw RunError(std::to_string(particles) + " particles need " + gib(bytes) +
                   " GiB of device memory, " + gib(free_bytes) + " GiB free");
}

std::string device_name() {
  try {
    return require_device().name;
  } catch (const RunError&) {
    return "";
  }
}

}  // namespace gs::cuda
