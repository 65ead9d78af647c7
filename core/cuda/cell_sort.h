// The neighbour grid's counting sort on the GPU (exec.sort_by_cell of core/step.h): atomics count
// the particles of each cell (in the kernel that computes the cells), a CUB exclusive scan turns
// counts into cell_start (with the guard entry cell_start[cells] = n), atomics scatter each
// particle into its cell's range, and a rank by id inside each cell fixes the order within the
// cell. The result is the CPU's stable order by (cell, id) exactly, so both backends build the same
// neighbour lists. The counts start at zero and each run clears the cells it used, so no step
// clears the whole grid.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/cuda/cuda_executor.h"
#include "core/cuda/device_buffer.h"
#include "core/error.h"

namespace gs::cuda {

class CellSort {
 public:
  CellSort(int n, int cells);
  // Device memory a CellSort for n particles and `cells` cells takes, CUB's scratch included.
  static std::size_t device_bytes(int n, int cells);

  // exec.sort_by_cell of core/step.h: cell[i] = cell_of(i) while counting, move(k, order[k]) while
  // ranking.
  template <typename CellOf, typename Move>
  void run(CudaExecutor& exec, int n, int cells, CellOf cell_of, const std::int32_t* id, int* cell,
           int* cell_start, int* order, Move move);
  // The same from given cells (cell is read, and rewritten with the same values), without moves.
  void run(CudaExecutor& exec, int n, int cells, int* cell, const std::int32_t* id, int* cell_start,
           int* order);

 private:
  static std::size_t scan_bytes(int cells);
  // Throws RunError unless the sort was built for n particles in `cells` cells.
  void check(int n, int cells) const;
  // cell_start = exclusive prefix sum of the counts (CUB).
  void scan(CudaExecutor& exec, int cells, int* cell_start);

  int n_ = 0, cells_ = 0;
  DeviceBuffer<int> counts_;    // [-] (2 (cells + 1)): cell counts (+ a zero guard), then cursors
  DeviceBuffer<int> unsorted_;  // [-] (n) slots after the scatter, before ordering by id
  DeviceBuffer<unsigned char> scan_storage_;  // CUB scan scratch
};

template <typename CellOf, typename Move>
void CellSort::run(CudaExecutor& exec, int n, int cells, CellOf cell_of, const std::int32_t* id,
                   int* cell, int* cell_start, int* order, Move move) {
  check(n, cells);
  int* const counts = counts_.data();
  int* const cursor = counts_.data() + cells + 1;
  int* const unsorted = unsorted_.data();
  exec.launch(n, [=] __device__(int i) {
    const int c = cell_of(i);
    cell[i] = c;
    atomicAdd(&counts[c], 1);
  });
  scan(exec, cells, cell_start);
  exec.launch(n, [=] __device__(int i) {
    const int c = cell[i];
    unsorted[cell_start[c] + atomicAdd(&cursor[c], 1)] = i;
  });
  // Atomics leave each cell's range in arbitrary order; rank by id restores the stable order.
  exec.launch(n, [=] __device__(int k) {
    const int i = unsorted[k];
    const int c = cell[i];
    const int begin = cell_start[c], end = cell_start[c + 1];
    const std::int32_t mine = id[i];
    int rank = 0;
    for (int s = begin; s < end; ++s) rank += id[unsorted[s]] < mine ? 1 : 0;
    order[begin + rank] = i;
    move(begin + rank, i);
    // Nothing reads them any more this run: clear them for the next (instead of a memset of
    // every cell, most of them empty).
    counts[c] = 0;
    cursor[c] = 0;
  });
}

template <typename CellOf, typename Move>
void CudaExecutor::sort_by_cell(const char* label, int n, int cells, CellOf cell_of,
                                const std::int32_t* id, int* cell, int* cell_start, int* order,
                                Move move) {
  if (cell_sort_ == nullptr)
    throw RunError("CUDA executor has no cell sort attached (internal error)");
  const bool timed = begin_timing(label);
  cell_sort_->run(*this, n, cells, cell_of, id, cell, cell_start, order, move);
  if (timed) end_timing();
}

}  // namespace gs::cuda
