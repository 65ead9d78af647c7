#include "core/cuda/cell_sort.h"

#include <cub/device/device_scan.cuh>

#include <algorithm>

#include "core/error.h"

namespace gs::cuda {

std::size_t CellSort::scan_bytes(int cells) {
  std::size_t bytes = 0;
  GS_CUDA_CHECK(cub::DeviceScan::ExclusiveSum(nullptr, bytes, static_cast<const int*>(nullptr),
                                              static_cast<int*>(nullptr), cells + 1));
  // CUB only sizes (and does not scan) when handed a null scratch pointer: never allocate zero.
  return std::max<std::size_t>(bytes, 16);
}

std::size_t CellSort::device_bytes(int n, int cells) {
  const std::size_t c = static_cast<std::size_t>(cells) + 1;
  return 2 * c * sizeof(int) + static_cast<std::size_t>(n) * sizeof(int) + scan_bytes(cells);
}

CellSort::CellSort(int n, int cells)
    : n_(n),
      cells_(cells),
      counts_(2 * (static_cast<std::size_t>(cells) + 1)),
      unsorted_(static_cast<std::size_t>(n)),
      scan_storage_(scan_bytes(cells)) {
  // Zero once: each run leaves the counts and cursors of the cells it used at zero again.
  GS_CUDA_CHECK(cudaMemset(counts_.data(), 0, counts_.bytes()));
}

void CellSort::check(int n, int cells) const {
  if (n != n_ || cells != cells_)
    throw RunError("CUDA cell sort built for " + std::to_string(n_) + " particles in " +
                   std::to_string(cells_) + " cells was asked to sort " + std::to_string(n) +
                   " particles in " + std::to_string(cells) + " cells");
}

void CellSort::scan(CudaExecutor& exec, int cells, int* cell_start) {
  const int* const counts = counts_.data();
  void* const storage = scan_storage_.data();
  std::size_t storage_bytes = scan_storage_.size();
  exec.fixed([=](cudaStream_t stream) mutable {
    GS_CUDA_CHECK(cub::DeviceScan::ExclusiveSum(storage, storage_bytes, counts, cell_start,
                                                cells + 1, stream));
  });
}

void CellSort::run(CudaExecutor& exec, int n, int cells, int* cell, const std::int32_t* id,
                   int* cell_start, int* order) {
  run(
      exec, n, cells, [=] __device__(int i) { return cell[i]; }, id, cell, cell_start, order,
      [] __device__(int, int) {});
}

void CudaExecutor::sort_by_cell(const char* label, int n, int cells, int* cell,
                                const std::int32_t* id, int* cell_start, int* order) {
  if (cell_sort_ == nullptr)
    throw RunError("CUDA executor has no cell sort attached (internal error)");
  const bool timed = begin_timing(label);
  cell_sort_->run(*this, n, cells, cell, id, cell_start, order);
  if (timed) end_timing();
}

}  // namespace gs::cuda
