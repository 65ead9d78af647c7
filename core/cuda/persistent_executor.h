// A loop of passes over a small body as one kernel (CudaExecutor::run_fused, core/executor.h's
// run_fused): a persistent kernel, one block per multiprocessor launched cooperatively so that all
// are resident, runs every pass of the loop as a stride loop over its threads and then waits at a
// grid-wide barrier. At 4096 particles a CG iteration is ~5 passes of a few microseconds each; as
// kernels they cost a launch each and, between chunks of iterations, a wait for the host (core/
// cuda/cuda_graph.h's iterate); here a barrier each (measured on an H200: ~0.2 us for a cluster's,
// ~0.3 us more for the whole grid's, against ~0.8 us for one round trip to L2, which each pass
// takes anyway).
//
// PersistentExecutor is the device-side executor the loop's GS_HD code (core/conjugate_gradient.h,
// core/viscosity_weiler2018.h's WeilerCg) runs on: the contract of core/executor.h's loop
// functions (parallel_for, parallel_for_groups, reduce_into, reduce_into_groups, iterate, read),
// every member called by all threads alike. Reductions: each block a tree over its threads'
// shares, then block 0 a tree over the blocks' partials and finish on its first thread; the
// grouping depends on n and the grid only, so the bits do not change from run to run on one
// device (they differ from the pass-by-pass kernels', as any two groupings do).
#pragma once

#include <cooperative_groups.h>
#include <cuda_runtime.h>

#include "core/cuda/cuda_executor.h"
#include "core/cuda/warp_lane_group.h"
#include "core/executor.h"

namespace gs::cuda {

inline constexpr int kPersistentThreads = 512;    // per block: a CG loop's registers fit 128 each
inline constexpr int kPersistentValueBytes = 64;  // largest T of reduce_into

__device__ inline unsigned long long global_nanoseconds() {
  unsigned long long t;
  asm volatile("mov.u64 %0, %%globaltimer;" : "=l"(t));
  return t;
}

class PersistentExecutor {
 public:
  using Group = WarpLaneGroup;

  // partials: gridDim.x * kPersistentValueBytes bytes of global memory; times: null, or
  // kFusedPassTimes entries (zeroed) that gather the time of each pass by label (timed mode).
  __device__ PersistentExecutor(unsigned char* partials, FusedPassTime* times)
      : partials_(partials),
        times_(times),
        thread_(static_cast<int>(blockIdx.x * kPersistentThreads + threadIdx.x)),
        threads_(static_cast<int>(gridDim.x) * kPersistentThreads) {
    if (times_ != nullptr && thread_ == 0) last_ = global_nanoseconds();
  }

  template <typename Fn>
  __device__ void parallel_for(const char* label, int n, Fn fn) {
    for (int i = thread_; i < n; i += threads_) fn(i);
    sync(label);
  }

  // As CudaExecutor's: lanes_for(n) lanes per item. threads_ is a multiple of 32, so every round of
  // the stride loop holds whole groups.
  template <typename Fn>
  __device__ void parallel_for_groups(const char* label, int n, Fn fn) {
    const int lanes = lanes_for(n);
    for (int t = thread_; t < n * lanes; t += threads_) fn(t / lanes, lane_group_of(t, lanes));
    sync(label);
  }

  // The most lanes (up to a warp) that keep every item within one round of the threads.
  __device__ int lanes_for(int n) const {
    for (const int g : {32, 16, 8, 4, 2})
      if (static_cast<long long>(n) * g <= threads_) return g;
    return 1;
  }

  template <typename T, typename Map, typename Combine, typename Finish>
  __device__ void reduce_into(const char* label, int n, T identity, Map map, Combine combine,
                              Finish finish) {
    T acc = identity;
    for (int i = thread_; i < n; i += threads_) acc = combine(acc, map(i));
    finish_reduction(label, acc, identity, combine, finish);
  }

  // map(i, group) with every lane of a group returning the same value: rank 0's counts (GroupMap,
  // as CudaExecutor's).
  template <typename T, typename Map, typename Combine, typename Finish>
  __device__ void reduce_into_groups(const char* label, int n, T identity, Map map, Combine combine,
                                     Finish finish) {
    const int lanes = lanes_for(n);
    reduce_into(label, n * lanes, identity, GroupMap<T, Map>{map, lanes, identity}, combine,
                finish);
  }

  // Every thread reads the flag after the same barrier (the body's last pass ends with one, and
  // finish writes it before one), so all leave the loop together.
  template <typename Body>
  __device__ void iterate(const char*, const Body& body, const LoopFlag* flag) {
    while (flag->done == 0) body();
  }

  template <typename T>
  __device__ T read(const T* value) const {
    return *value;
  }

 private:
  // The grid's barrier (cooperative groups: it orders memory at device scope, so every thread sees
  // the global writes made before it). Timed: the time since the last barrier goes to the pass's
  // label.
  __device__ void sync(const char* label) {
    cooperative_groups::this_grid().sync();
    if (times_ == nullptr || thread_ != 0) return;
    const unsigned long long now = global_nanoseconds();
    for (int k = 0; k < kFusedPassTimes; ++k) {
      FusedPassTime& t = times_[k];
      if (t.label == nullptr) {
        t.label = label;
        for (int c = 0; c + 1 < kFusedPassName && label[c] != 0; ++c) t.name[c] = label[c];
      }
      if (t.label == label) {
        t.nanoseconds += now - last_;
        break;
      }
    }
    last_ = now;
  }

  // combine over the block's threads in a shared tree.
  template <typename T, typename Combine>
  __device__ static T block_total(T acc, Combine combine) {
    static_assert(sizeof(T) <= kPersistentValueBytes,
                  "reduce_into's partials hold at most 64 bytes");
    __shared__ alignas(T) unsigned char raw[kPersistentThreads * sizeof(T)];
    T* const s = reinterpret_cast<T*>(raw);
    s[threadIdx.x] = acc;
    __syncthreads();
    for (unsigned w = kPersistentThreads / 2; w > 0; w /= 2) {
      if (threadIdx.x < w) s[threadIdx.x] = combine(s[threadIdx.x], s[threadIdx.x + w]);
      __syncthreads();
    }
    const T total = s[0];
    __syncthreads();  // s is free for the next reduction
    return total;
  }

  template <typename T, typename Combine, typename Finish>
  __device__ void finish_reduction(const char* label, T acc, T identity, Combine combine,
                                   Finish finish) {
    T* const partial = reinterpret_cast<T*>(partials_);
    const T mine = block_total(acc, combine);
    if (threadIdx.x == 0) partial[blockIdx.x] = mine;
    sync(label);
    if (blockIdx.x == 0) {
      T own = identity;
      for (unsigned b = threadIdx.x; b < gridDim.x; b += kPersistentThreads)
        own = combine(own, partial[b]);
      const T total = block_total(own, combine);
      if (threadIdx.x == 0) finish(total);
    }
    sync(label);
  }

  unsigned char* partials_;
  FusedPassTime* times_;
  int thread_;                   // rank of this thread in the grid
  int threads_;                  // threads of the grid
  unsigned long long last_ = 0;  // timed, thread 0: the last barrier's time
};

template <typename Body>
__global__ void __launch_bounds__(kPersistentThreads)
    run_persistent(Body body, unsigned char* partials, FusedPassTime* times) {
  PersistentExecutor exec(partials, times);
  body(exec);
}

// Blocks of run_persistent<Body> that can all be resident at once (a cooperative launch needs
// them to be), at most `most`: the multiprocessors times the blocks each holds, or 0 where the
// device cannot launch cooperatively. Asked once per Body.
template <typename Body>
int persistent_blocks_for(int multiprocessors, int most) {
  static const int per_multiprocessor = [] {
    int device = 0, cooperative = 0, blocks = 0;
    if (cudaGetDevice(&device) != cudaSuccess ||
        cudaDeviceGetAttribute(&cooperative, cudaDevAttrCooperativeLaunch, device) != cudaSuccess ||
        cooperative == 0 ||
        cudaOccupancyMaxActiveBlocksPerMultiprocessor(&blocks, &run_persistent<Body>,
                                                      kPersistentThreads, 0) != cudaSuccess) {
      cudaGetLastError();
      return 0;
    }
    return blocks;
  }();
  const int blocks = per_multiprocessor * multiprocessors;
  return blocks < most ? blocks : most;
}

template <typename Body>
void CudaExecutor::run_fused(const char* label, int n, const Body& body) {
  const int blocks = n <= fused_up_to_ && mode_ == LaunchMode::kDirect
                         ? persistent_blocks_for<Body>(multiprocessors_, kReduceBlocksMax)
                         : 0;
  if (blocks == 0) {
    body(*this);
    return;
  }
  const bool timed = begin_timing(label);
  unsigned char* partials = into_partials_.data();
  FusedPassTime* times = timed ? fused_times(label) : nullptr;
  void* arguments[] = {const_cast<Body*>(&body), &partials, &times};
  GS_CUDA_CHECK(cudaLaunchCooperativeKernel(reinterpret_cast<const void*>(&run_persistent<Body>),
                                            dim3(blocks), dim3(kPersistentThreads), arguments, 0,
                                            stream_));
  if (timed) end_timing();
}

}  // namespace gs::cuda
