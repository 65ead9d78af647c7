// Lane groups of a whole thread block (LaneGroup, core/neighbor_groups.h), for work on one item
// too large for a warp: a rigid piece of thousands of particles (core/rigid_pieces_carlson2004.h).
// A reduction is a butterfly within each warp (every lane the same bits, as WarpLaneGroup's), the
// warps' totals through shared memory, then every lane adds those in warp order: the same bits
// on every lane of the block. for_each_selected runs such a group per selected index.
#pragma once

#include "core/gs_hd.h"
#include "core/neighbor_groups.h"

namespace gs::cuda {

constexpr int kBlockGroupThreads = 256;  // [-] lanes of a block group: whole warps
constexpr int kBlockGroupWarps = kBlockGroupThreads / 32;

struct BlockLaneGroup {
  int size = 1;  // kBlockGroupThreads on the device (the host side keeps the one-lane value)
  int rank = 0;
  // (kGroupValuesMax kBlockGroupWarps) the block's shared scratch of the reductions
  double* shared = nullptr;

  template <typename T>
  GS_HD T sum(T v) const {
    double d = v;
    sum_each(&d, 1);
    return static_cast<T>(d);
  }
  GS_HD void sum_each(double* v, int count) const { combine(v, count, false); }
  // fmax is exact: every lane and every order give the same largest value.
  GS_HD void max_each(double* v, int count) const { combine(v, count, true); }
  GS_HD int min(int v) const {
#if defined(__CUDA_ARCH__)
    for (int offset = 16; offset > 0; offset /= 2)
      v = ::min(v, __shfl_xor_sync(0xffffffffu, v, offset));
    int* const s = reinterpret_cast<int*>(shared);
    __syncthreads();  // the last reduction's reads of the scratch are done
    if ((rank & 31) == 0) s[rank >> 5] = v;
    __syncthreads();
    v = s[0];
    for (int w = 1; w < kBlockGroupWarps; ++w) v = ::min(v, s[w]);
#endif
    return v;
  }
  GS_HD int kept_below(bool keep, int* total) const {
#if defined(__CUDA_ARCH__)
    const unsigned kept = __ballot_sync(0xffffffffu, keep);
    const int warp = rank >> 5;
    int* const s = reinterpret_cast<int*>(shared);
    __syncthreads();
    if ((rank & 31) == 0) s[warp] = __popc(kept);
    __syncthreads();
    int below = 0, all = 0;
    for (int w = 0; w < kBlockGroupWarps; ++w) {
      below += w < warp ? s[w] : 0;
      all += s[w];
    }
    *total = all;
    return below + __popc(kept & ((1u << (rank & 31)) - 1));
#else
    *total = keep ? 1 : 0;
    return 0;
#endif
  }
  GS_HD void sync() const {
#if defined(__CUDA_ARCH__)
    __syncthreads();
#endif
  }

 private:
  GS_HD void combine(double* v, int count, bool largest) const {
#if defined(__CUDA_ARCH__)
    for (int k = 0; k < count; ++k)
      for (int offset = 16; offset > 0; offset /= 2) {
        const double o = __shfl_xor_sync(0xffffffffu, v[k], offset);
        v[k] = largest ? fmax(v[k], o) : v[k] + o;
      }
    __syncthreads();  // the last reduction's reads of the scratch are done
    if ((rank & 31) == 0)
      for (int k = 0; k < count; ++k) shared[k * kBlockGroupWarps + (rank >> 5)] = v[k];
    __syncthreads();
    for (int k = 0; k < count; ++k) {
      const double* const s = shared + k * kBlockGroupWarps;
      double t = s[0];
      for (int w = 1; w < kBlockGroupWarps; ++w) t = largest ? fmax(t, s[w]) : t + s[w];
      v[k] = t;
    }
#else
    (void)v;
    (void)count;
    (void)largest;
#endif
  }
};
static_assert(LaneGroup<BlockLaneGroup>);

// What parallel_for_selected hands its kernel: the selection and the body.
template <typename Select, typename Fn>
struct SelectedBody {
  Select select;
  Fn fn;
};

// fn(i, group) for every i in [0, n) with select(i), one block group per selected i. Block b of
// the grid's B takes the candidates i = b, b + B, b + 2 B, ..., kBlockGroupThreads at a time, one
// per thread, and runs its chosen ones in index order: neighbouring candidates (a cluster of
// small rigid pieces) go to different blocks. The grid depends on n only (a CUDA graph replays
// it whatever is selected).
template <typename Body>
__global__ void __launch_bounds__(kBlockGroupThreads) for_each_selected(int n, Body body) {
  __shared__ double scratch[kGroupValuesMax * kBlockGroupWarps];
  __shared__ int chosen[kBlockGroupThreads];
  BlockLaneGroup g;
  g.size = kBlockGroupThreads;
  g.rank = static_cast<int>(threadIdx.x);
  g.shared = scratch;
  const long long blocks = gridDim.x;
  for (long long round = 0; round * blocks < n; round += kBlockGroupThreads) {
    const long long i = (round + g.rank) * blocks + blockIdx.x;
    const bool keep = i < n && body.select(static_cast<int>(i));
    int total = 0;
    const int k = g.kept_below(keep, &total);
    if (keep) chosen[k] = static_cast<int>(i);
    __syncthreads();
    for (int c = 0; c < total; ++c) body.fn(chosen[c], g);
    __syncthreads();  // every lane has read `chosen` before the next round's writes
  }
}

}  // namespace gs::cuda
