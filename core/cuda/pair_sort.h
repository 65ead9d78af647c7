// A stable radix sort of (key, value) int pairs on the GPU (exec.sort_pairs, cuda_executor.h):
// CUB's DeviceRadixSort with its scratch allocated once for n pairs and a key width, so that a step
// (and a CUDA graph capturing it) allocates nothing. The rigid pieces group their members with it
// (core/rigid_pieces_carlson2004.h).
#pragma once

#include <cstddef>

#include "core/cuda/cuda_executor.h"
#include "core/cuda/device_buffer.h"

namespace gs::cuda {

class PairSort {
 public:
  // For n pairs whose keys are below 2^bits.
  PairSort(int n, int bits);
  // Device memory a PairSort for n pairs of `bits`-bit keys takes (CUB's scratch).
  static std::size_t device_bytes(int n, int bits);

  // keys_sorted, values_sorted: the pairs ordered by key, pairs of equal keys in input order.
  void run(CudaExecutor& exec, int n, int bits, const int* keys, int* keys_sorted,
           const int* values, int* values_sorted);

 private:
  // Throws RunError unless the sort was built for n pairs of `bits`-bit keys.
  void check(int n, int bits) const;

  int n_ = 0, bits_ = 0;
  DeviceBuffer<unsigned char> storage_;  // CUB radix sort scratch
};

}  // namespace gs::cuda
