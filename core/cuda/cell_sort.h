// The neighbour grid's counting sort on the GPU (exec.sort_by_cell of core/step.h): atomics count
// the particles of each cell, a CUB exclusive scan turns counts into cell_start (with the guard
// entry cell_start[cells] = n), atomics scatter each particle into its cell's range, and a rank by
// id inside each cell fixes the order within the cell. The result is the CPU's stable order by
// (cell, id) exactly, so both backends build the same neighbour lists. The counts start at zero
// and each run clears the cells it used, so no step clears the whole grid.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/cuda/cuda_executor.h"
#include "core/cuda/device_buffer.h"

namespace gs::cuda {

class CellSort {
 public:
  CellSort(int n, int cells);
  // Device memory a CellSort for n particles and `cells` cells takes, CUB's scratch included.
  static std::size_t device_bytes(int n, int cells);

  void run(CudaExecutor& exec, int n, int cells, const int* cell, const std::int32_t* id,
           int* cell_start, int* order);

 private:
  static std::size_t scan_bytes(int cells);

  int n_ = 0, cells_ = 0;
  DeviceBuffer<int> counts_;    // [-] (2 (cells + 1)): cell counts (+ a zero guard), then cursors
  DeviceBuffer<int> unsorted_;  // [-] (n) slots after the scatter, before ordering by id
  DeviceBuffer<unsigned char> scan_storage_;  // CUB scan scratch
};

}  // namespace gs::cuda
