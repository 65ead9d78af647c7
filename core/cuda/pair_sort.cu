#include "core/cuda/pair_sort.h"

#include <cub/device/device_radix_sort.cuh>

#include <algorithm>
#include <string>

#include "core/error.h"
#include "core/executor.h"

namespace gs::cuda {

static_assert(BlockExecutor<CudaExecutor>,
              "the CUDA executor offers block groups and a pair sort (core/executor.h)");

std::size_t PairSort::device_bytes(int n, int bits) {
  std::size_t bytes = 0;
  GS_CUDA_CHECK(cub::DeviceRadixSort::SortPairs(
      nullptr, bytes, static_cast<const unsigned*>(nullptr), static_cast<unsigned*>(nullptr),
      static_cast<const int*>(nullptr), static_cast<int*>(nullptr), n, 0, bits));
  // CUB only sizes (and does not sort) when handed a null scratch pointer: never allocate zero.
  return std::max<std::size_t>(bytes, 16);
}

PairSort::PairSort(int n, int bits) : n_(n), bits_(bits), storage_(device_bytes(n, bits)) {}

void PairSort::check(int n, int bits) const {
  if (n != n_ || bits != bits_)
    throw RunError("CUDA pair sort built for " + std::to_string(n_) + " pairs of " +
                   std::to_string(bits_) + "-bit keys was asked to sort " + std::to_string(n) +
                   " pairs of " + std::to_string(bits) + "-bit keys");
}

void PairSort::run(CudaExecutor& exec, int n, int bits, const int* keys, int* keys_sorted,
                   const int* values, int* values_sorted) {
  check(n, bits);
  void* const storage = storage_.data();
  std::size_t storage_bytes = storage_.size();
  // Keys >= 0: as unsigned they have the same low bits, and CUB flips no sign bit.
  const auto* const in = reinterpret_cast<const unsigned*>(keys);
  auto* const out = reinterpret_cast<unsigned*>(keys_sorted);
  exec.fixed([=](cudaStream_t stream) mutable {
    GS_CUDA_CHECK(cub::DeviceRadixSort::SortPairs(storage, storage_bytes, in, out, values,
                                                  values_sorted, n, 0, bits, stream));
  });
}

void CudaExecutor::sort_pairs(const char* label, int n, int bits, const int* keys, int* keys_sorted,
                              const int* values, int* values_sorted) {
  if (pair_sort_ == nullptr)
    throw RunError("CUDA executor has no pair sort attached (internal error)");
  const bool timed = begin_timing(label);
  pair_sort_->run(*this, n, bits, keys, keys_sorted, values, values_sorted);
  if (timed) end_timing();
}

}  // namespace gs::cuda
