// The GPU's lane groups (LaneGroup, core/neighbor_groups.h): lanes (threads) rank = 0 .. size - 1
// of a warp sharing one particle, lanes first .. first + size - 1 of their warp, `mask` their
// bits. Sums are butterfly shuffles, so every lane of the group ends with the same bits (each step
// adds the same two values, and float addition commutes exactly). The default group is one lane.
#pragma once

#include "core/gs_hd.h"
#include "core/neighbor_groups.h"

namespace gs::cuda {

struct WarpLaneGroup {
  int size = 1;  // [-] a power of two up to 32
  int rank = 0;
  int first = 0;
  unsigned mask = 1;

  // GS_HD so that the passes' GS_HD bodies compile for the host; a group runs on the device only
  // (the host side keeps the one-lane value).
  template <typename T>
  GS_HD T sum(T v) const {
#if defined(__CUDA_ARCH__)
    for (int offset = size / 2; offset > 0; offset /= 2)
      v += __shfl_xor_sync(mask, v, offset, size);
#endif
    return v;
  }
  GS_HD void sum_each(double* v, int count) const {
    for (int k = 0; k < count; ++k) v[k] = sum(v[k]);
  }
  // fmax is exact: every lane and every order give the same largest value.
  GS_HD void max_each(double* v, int count) const {
#if defined(__CUDA_ARCH__)
    for (int k = 0; k < count; ++k)
      for (int offset = size / 2; offset > 0; offset /= 2)
        v[k] = fmax(v[k], __shfl_xor_sync(mask, v[k], offset, size));
#else
    (void)v;
    (void)count;
#endif
  }
  GS_HD int min(int v) const {
#if defined(__CUDA_ARCH__)
    for (int offset = size / 2; offset > 0; offset /= 2)
      v = ::min(v, __shfl_xor_sync(mask, v, offset, size));
#endif
    return v;
  }
  GS_HD int kept_below(bool keep, int* total) const {
#if defined(__CUDA_ARCH__)
    if (size > 1) {
      const unsigned kept = __ballot_sync(mask, keep) >> first;
      *total = __popc(kept);
      return __popc(kept & ((1u << rank) - 1));
    }
#endif
    *total = keep ? 1 : 0;
    return 0;
  }
  GS_HD void sync() const {
#if defined(__CUDA_ARCH__)
    if (size > 1) __syncwarp(mask);
#endif
  }
};
static_assert(LaneGroup<WarpLaneGroup>);

}  // namespace gs::cuda
