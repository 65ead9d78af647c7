// The CUDA device a simulation runs on: whether one is usable, its name, and whether a run fits in
// its free memory. Checked before anything is allocated, so failures are clear RunErrors.
#pragma once

#include <cstddef>
#include <string>

namespace gs::cuda {

struct DeviceInfo {
  std::string name;             // "NVIDIA H100 80GB HBM3"
  int multiprocessors = 0;      // [-] SM count, sizes small launches
  std::size_t free_bytes = 0;   // [B] free device memory when asked
  std::size_t total_bytes = 0;  // [B]
};

// The current device (0 unless use_device_of_rank chose another for this thread). Throws RunError
// "no usable CUDA device: <CUDA error text>" when there is no device, no driver or a driver too
// old for this runtime.
DeviceInfo require_device();

// Throws RunError "<n> particles need X GiB of device memory, Y GiB free" when `bytes` exceed the
// free memory of the current device.
void require_device_memory(long long particles, std::size_t bytes);

}  // namespace gs::cuda
