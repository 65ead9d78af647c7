// The CUDA executor of the shared step recipe (core/step.h). `parallel_for(label, n, fn)` runs the
// GS_HD body `fn(i)` for i in [0, n) as one kernel on the executor's stream; the recipe is the same
// source the CPU backend runs with OpenMP.
//
// CUDA graphs: at 4096 particles a step is ~16 tiny kernels and launch latency dominates. In
// kCapture mode the recipe's launches are captured into a graph and each kernel node is remembered
// with its argument bytes. In kUpdate mode the recipe runs again on the host but launches nothing:
// each parallel_for compares its arguments (the lambda's captured views and parameters) with the
// captured ones and rewrites only the nodes that changed (cudaGraphExecKernelNodeSetParams); then
// one cudaGraphLaunch replays the step. If the recipe launches a different sequence than was
// captured, the update reports a mismatch and the caller captures again.
#pragma once

#include <cuda_runtime.h>

#include <cstdint>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/cuda/block_lane_group.h"
#include "core/cuda/cuda_check.h"
#include "core/cuda/device_buffer.h"
#include "core/cuda/pass_timer.h"
#include "core/cuda/warp_lane_group.h"
#include "core/executor.h"

namespace gs::cuda {

class CellSort;
class GraphStep;
class PairSort;

template <typename Fn>
__global__ void for_each_index(int n, Fn fn) {
  const int i = static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x);
  if (i < n) fn(i);
}

// parallel_reduce's first pass: each block combines a grid-stride share of map(i), i in [0, n),
// then its threads' values as a tree in shared memory, into partial[blockIdx.x].
constexpr int kReduceBlock = 256;
template <typename T, typename Map, typename Combine>
__global__ void reduce_blocks(int n, T identity, Map map, Combine combine, T* partial) {
  __shared__ alignas(T) unsigned char raw[kReduceBlock * sizeof(T)];
  T* const s = reinterpret_cast<T*>(raw);
  T acc = identity;
  for (int i = static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x); i < n;
       i += static_cast<int>(gridDim.x * blockDim.x))
    acc = combine(acc, map(i));
  s[threadIdx.x] = acc;
  __syncthreads();
  for (unsigned w = kReduceBlock / 2; w > 0; w /= 2) {
    if (threadIdx.x < w) s[threadIdx.x] = combine(s[threadIdx.x], s[threadIdx.x + w]);
    __syncthreads();
  }
  if (threadIdx.x == 0) partial[blockIdx.x] = s[0];
}

// The second pass reads the first pass's partials.
template <typename T>
struct LoadPartial {
  const T* partial;
  __device__ T operator()(int i) const { return partial[i]; }
};

// reduce_into's one kernel: each block combines a grid-stride share of map(i) as reduce_blocks
// does; the last block to finish (a ticket after a fence) combines the block partials in block
// order and hands the total to finish(total) on one thread, then resets the ticket for the next
// call. The grouping depends on n only, so the bits do not change from run to run.
template <typename T, typename Map, typename Combine, typename Finish>
struct ReduceInto {
  T identity;
  Map map;
  Combine combine;
  Finish finish;
  T* partial;         // (gridDim.x)
  unsigned* arrived;  // blocks done so far: 0 between calls
};
template <typename Args>
__global__ void reduce_into_kernel(int n, Args a) {
  using T = decltype(a.identity);
  __shared__ alignas(T) unsigned char raw[kReduceBlock * sizeof(T)];
  __shared__ bool last;
  T* const s = reinterpret_cast<T*>(raw);
  T acc = a.identity;
  for (int i = static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x); i < n;
       i += static_cast<int>(gridDim.x * blockDim.x))
    acc = a.combine(acc, a.map(i));
  const auto tree = [&] {
    s[threadIdx.x] = acc;
    __syncthreads();
    for (unsigned w = kReduceBlock / 2; w > 0; w /= 2) {
      if (threadIdx.x < w) s[threadIdx.x] = a.combine(s[threadIdx.x], s[threadIdx.x + w]);
      __syncthreads();
    }
  };
  tree();
  if (threadIdx.x == 0) {
    a.partial[blockIdx.x] = s[0];
    __threadfence();  // the partial is visible to the last block before its ticket is
    last = atomicAdd(a.arrived, 1u) == gridDim.x - 1;
  }
  __syncthreads();
  if (!last) return;
  // This block read no partial before: plain loads see the other blocks' fenced writes.
  acc = a.identity;
  for (unsigned b = threadIdx.x; b < gridDim.x; b += kReduceBlock)
    acc = a.combine(acc, a.partial[b]);
  tree();
  if (threadIdx.x == 0) {
    a.finish(s[0]);
    *a.arrived = 0;
  }
}

// The group of `lanes` consecutive threads (a power of two up to 32) that global thread t belongs
// to. Blocks are whole warps, so a group never straddles one.
__device__ inline WarpLaneGroup lane_group_of(int t, int lanes) {
  WarpLaneGroup g;
  g.size = lanes;
  g.rank = t & (lanes - 1);
  g.first = (t & 31) & ~(lanes - 1);
  g.mask = lanes == 32 ? 0xffffffffu : ((1u << lanes) - 1) << g.first;
  return g;
}

// reduce_into_groups's map over threads: thread t is lane t % lanes of particle t / lanes, and
// only rank 0 of each group contributes map's value (every lane of a group computes the same).
template <typename T, typename Map>
struct GroupMap {
  Map map;
  int lanes;
  T identity;
  __device__ T operator()(int t) const {
    const WarpLaneGroup g = lane_group_of(t, lanes);
    const T v = map(t / lanes, g);
    return g.rank == 0 ? v : identity;
  }
};

// Timed mode: the time a one-kernel loop (run_fused, persistent_executor.h) spent in each of its
// passes, gathered on the device by label.
inline constexpr int kFusedPassTimes = 16;
inline constexpr int kFusedPassName = 40;
struct FusedPassTime {
  const char* label;  // the device's address of the pass's label (the same at every call)
  char name[kFusedPassName];
  unsigned long long nanoseconds;
};

enum class LaunchMode {
  kDirect,   // launch each kernel now (and time it by label when a PassTimer is attached)
  kCapture,  // the stream is capturing: launch and remember each kernel node
  kUpdate,   // launch nothing: refresh the arguments of the captured nodes
};

// One captured kernel launch: enough to check that a later step launches the same thing and to
// rewrite its arguments.
struct CapturedKernel {
  cudaGraphNode_t node = nullptr;
  const void* function = nullptr;
  int n = 0;
  dim3 grid, block;
  std::vector<unsigned char> arguments;  // the functor's bytes as captured
};

class CudaExecutor {
 public:
  // lanes_per_particle: 1, 4, 8 or 16 lanes share a particle in parallel_for_groups; 0 picks by
  // particle count (lanes_for).
  CudaExecutor(cudaStream_t stream, int multiprocessors, int lanes_per_particle = 0);
  ~CudaExecutor();
  CudaExecutor(const CudaExecutor&) = delete;
  CudaExecutor& operator=(const CudaExecutor&) = delete;

  cudaStream_t stream() const { return stream_; }
  LaunchMode mode() const { return mode_; }
  void set_timer(PassTimer* timer) { timer_ = timer; }

  template <typename Fn>
  void parallel_for(const char* label, int n, Fn fn) {
    const bool timed = begin_timing(label);
    launch(n, fn);
    if (timed) end_timing();
  }

  // fn(i, group) for i in [0, n), `lanes_for(n)` lanes per particle (core/cuda/warp_lane_group.h).
  using Group = WarpLaneGroup;
  template <typename Fn>
  void parallel_for_groups(const char* label, int n, Fn fn) {
    const bool timed = begin_timing(label);
    const int lanes = lanes_for(n);
    // One lane: a literal group, so the compiler sees size 1 and emits the plain serial loops.
    if (lanes == 1)
      launch(n, [=] __device__(int i) { fn(i, WarpLaneGroup{}); });
    else
      launch(n * lanes, [=] __device__(int t) { fn(t / lanes, lane_group_of(t, lanes)); });
    if (timed) end_timing();
  }

  // Lanes per particle for n particles: as many as keep the threads within about 1,024 per
  // multiprocessor, so that a small scene still fills the GPU.
  int lanes_for(int n) const {
    if (lanes_ > 0) return lanes_;
    for (const int g : {16, 8, 4})
      if (static_cast<long long>(n) * g <= 1024ll * multiprocessors_) return g;
    return 1;
  }

  // exec.sort_by_cell of core/step.h: counting sort by (cell, id), see cell_sort.h (which defines
  // it).
  template <typename CellOf, typename Move>
  void sort_by_cell(const char* label, int n, int cells, CellOf cell_of, const std::int32_t* id,
                    int* cell, int* cell_start, int* order, Move move);
  // The same from given cells (read and rewritten with the same values), without moves.
  void sort_by_cell(const char* label, int n, int cells, int* cell, const std::int32_t* id,
                    int* cell_start, int* order);

  // combine over map(i) for i in [0, n) from identity (combine associative; map and combine GS_HD),
  // the result on the host: a block tree, then one block over the block partials, then a copy that
  // waits for the stream. The grouping differs from the CPU's, so sums agree within round-off.
  // Only when launching directly: a graph cannot hand a value back to the host mid-step.
  template <typename T, typename Map, typename Combine>
  T parallel_reduce(const char* label, int n, T identity, Map map, Combine combine) {
    require_direct("parallel_reduce");
    if (n <= 0) return identity;
    const bool timed = begin_timing(label);
    const int blocks_needed = (n + kReduceBlock - 1) / kReduceBlock;
    const int blocks = blocks_needed < kReduceBlocksMax ? blocks_needed : kReduceBlocksMax;
    T* const partial = reinterpret_cast<T*>(reduce_scratch((blocks + 1) * sizeof(T)));
    reduce_blocks<<<blocks, kReduceBlock, 0, stream_>>>(n, identity, map, combine, partial);
    GS_CUDA_CHECK_LAUNCH("parallel_reduce block pass");
    reduce_blocks<<<1, kReduceBlock, 0, stream_>>>(blocks, identity, LoadPartial<T>{partial},
                                                   combine, partial + blocks);
    GS_CUDA_CHECK_LAUNCH("parallel_reduce final pass");
    if (timed) end_timing();
    T result = identity;
    GS_CUDA_CHECK(
        cudaMemcpyAsync(&result, partial + blocks, sizeof(T), cudaMemcpyDeviceToHost, stream_));
    GS_CUDA_CHECK(cudaStreamSynchronize(stream_));
    return result;
  }

  // finish(total) (GS_HD, run once on the device) with total the combine over map(i) for i in
  // [0, n) from identity: the same block tree as parallel_reduce in one kernel, so the value never
  // goes to the host and the call can be captured in a graph (core/executor.h's reduce_into).
  template <typename T, typename Map, typename Combine, typename Finish>
  void reduce_into(const char* label, int n, T identity, Map map, Combine combine, Finish finish) {
    static_assert(sizeof(T) <= kReduceIntoBytes, "reduce_into's partials hold at most 64 bytes");
    const bool timed = begin_timing(label);
    const int blocks_needed = (n + kReduceBlock - 1) / kReduceBlock;
    const int blocks = blocks_needed < 1
                           ? 1
                           : (blocks_needed < kReduceBlocksMax ? blocks_needed : kReduceBlocksMax);
    using Args = ReduceInto<T, Map, Combine, Finish>;
    const Args args{identity,
                    map,
                    combine,
                    finish,
                    reinterpret_cast<T*>(into_partials_.data()),
                    into_arrived_.data()};
    issue(&reduce_into_kernel<Args>, n, dim3(blocks), dim3(kReduceBlock), args);
    if (timed) end_timing();
  }

  // reduce_into over map(i, group) (GS_HD; every lane of a group returns the same value) with
  // lanes_for(n) lanes per particle, as parallel_for_groups hands them out: a pass over lane
  // groups whose sum goes to the device in the same kernel (the product with A and its dot, core/
  // viscosity_weiler2018.h). Groups are whole in every round of the grid-stride loop: n lanes is
  // a multiple of the group size and groups start at multiples of it.
  template <typename T, typename Map, typename Combine, typename Finish>
  void reduce_into_groups(const char* label, int n, T identity, Map map, Combine combine,
                          Finish finish) {
    const int lanes = lanes_for(n);
    reduce_into(label, n * lanes, identity, GroupMap<T, Map>{map, lanes, identity}, combine,
                finish);
  }

  // body() until flag->done is non-zero (device memory; the body's passes must be no-ops once it
  // is set), the flag read after each chunk of bodies: core/executor.h's iterate. A chunk is a
  // CUDA graph kept per (label, length), so k bodies cost one launch and one wait, not a wait per
  // value as host reductions do; the lengths are powers of two that add up to the last call's
  // flag->count (the next call likely needs about as many), then chunks of four. Defined in
  // cuda_graph.h. Launches directly where passes are timed.
  template <typename Body>
  void iterate(const char* label, const Body& body, const LoopFlag* flag);

  // body(e) for a loop of passes over n items (core/executor.h's run_fused): up to
  // set_fused_up_to's n, when launching directly, the whole loop as one persistent kernel, e a
  // PersistentExecutor (persistent_executor.h, which defines this); otherwise body(*this), pass by
  // pass. Timed as one pass under label.
  template <typename Body>
  void run_fused(const char* label, int n, const Body& body);
  void set_fused_up_to(int n) { fused_up_to_ = n; }
  // Timed mode: the passes of the one-kernel loops so far, "LOOP > PASS" by the loop's label, in
  // seconds (waits for the stream).
  std::vector<std::pair<std::string, double>> fused_pass_times();

  // *value copied to the host (waits for the stream).
  template <typename T>
  T read(const T* value) {
    require_direct("read");
    T host;
    GS_CUDA_CHECK(cudaMemcpyAsync(&host, value, sizeof(T), cudaMemcpyDeviceToHost, stream_));
    GS_CUDA_CHECK(cudaStreamSynchronize(stream_));
    return host;
  }

  // fn(i) for i in [0, n) as one kernel, untimed (parts of a timed pass use this).
  template <typename Fn>
  void launch(int n, Fn fn) {
    if (n <= 0) return;
    const dim3 block(block_size(n));
    const dim3 grid((static_cast<unsigned>(n) + block.x - 1) / block.x);
    issue(&for_each_index<Fn>, n, grid, block, fn);
  }

  // kernel<<<grid, block>>>(n, args) now, captured or as an update of the captured node.
  template <typename Args>
  void issue(void (*kernel)(int, Args), int n, dim3 grid, dim3 block, const Args& args) {
    const void* function = reinterpret_cast<const void*>(kernel);
    if (mode_ == LaunchMode::kUpdate) {
      update(function, n, grid, block, &args, sizeof args);
      return;
    }
    kernel<<<grid, block, 0, stream_>>>(n, args);
    GS_CUDA_CHECK_LAUNCH("kernel launch");
    if (mode_ == LaunchMode::kCapture) remember(function, n, grid, block, &args, sizeof args);
  }

  // Stream work whose arguments never change between steps (memsets and CUB calls on buffers
  // allocated once): run now or captured, skipped when only refreshing arguments.
  template <typename Work>
  void fixed(Work work) {
    if (mode_ != LaunchMode::kUpdate) work(stream_);
  }

  void set_cell_sort(CellSort* sort) { cell_sort_ = sort; }

  // Graph bookkeeping, driven by CudaGraphStep (cuda_graph.h).
  void start_capture(std::vector<CapturedKernel>* kernels);
  void start_update(std::vector<CapturedKernel>* kernels, cudaGraphExec_t exec);
  // True when the recipe launched exactly the captured sequence.
  bool finish_update();
  void finish_direct() { mode_ = LaunchMode::kDirect; }

  // fn(i, group) for every i in [0, n) with select(i) (both GS_HD), one BlockLaneGroup per
  // selected i (block_lane_group.h): for items too large for one thread, such as a rigid piece.
  using BlockGroup = BlockLaneGroup;
  template <typename Select, typename Fn>
  void parallel_for_selected(const char* label, int n, Select select, Fn fn);
  // Stable sort of the pairs (keys[i], values[i]), i < n, by the low `bits` bits of the keys
  // (>= 0), with the PairSort attached (pair_sort.h, which defines it).
  void sort_pairs(const char* label, int n, int bits, const int* keys, int* keys_sorted,
                  const int* values, int* values_sorted);
  void set_pair_sort(PairSort* sort) { pair_sort_ = sort; }

 private:
  // run_fused's pass times in timed mode, a table per loop label (allocated and zeroed at the
  // loop's first timed run).
  FusedPassTime* fused_times(const char* label);
  // Per-pass events only when launching directly: a graph replays passes without host involvement.
  bool begin_timing(const char* label) {
    if (timer_ == nullptr || mode_ != LaunchMode::kDirect) return false;
    timer_->begin(label, stream_);
    return true;
  }
  void end_timing() { timer_->end(stream_); }
  // Throws std::logic_error naming `what` unless launching directly.
  void require_direct(const char* what) const;
  // Device scratch of at least `bytes`, kept between calls (parallel_reduce's partials).
  void* reduce_scratch(std::size_t bytes);
  // At most this many first-pass blocks: the final pass's single block then reads few partials.
  static constexpr int kReduceBlocksMax = 1024;
  static constexpr std::size_t kReduceIntoBytes = 64;  // largest T of reduce_into
  unsigned block_size(int n) const {
    // Small steps: narrower blocks spread the few threads over more SMs.
    return n < multiprocessors_ * 256 ? 64u : 256u;
  }
  void remember(const void* function, int n, dim3 grid, dim3 block, const void* fn,
                std::size_t bytes);
  void update(const void* function, int n, dim3 grid, dim3 block, const void* fn,
              std::size_t bytes);

  cudaStream_t stream_;
  int multiprocessors_;
  int lanes_;
  int fused_up_to_ = 0;  // run_fused: the most items a loop runs as one kernel for
  LaunchMode mode_ = LaunchMode::kDirect;
  PassTimer* timer_ = nullptr;
  CellSort* cell_sort_ = nullptr;
  std::vector<CapturedKernel>* kernels_ = nullptr;
  cudaGraphExec_t exec_ = nullptr;
  std::size_t next_ = 0;                        // kUpdate: index of the next expected kernel
  bool mismatch_ = false;                       // kUpdate: the recipe left the captured sequence
  DeviceBuffer<unsigned char> reduce_scratch_;  // parallel_reduce's partials, grown on demand
  // reduce_into's partials and ticket, allocated once (a graph capture cannot allocate).
  DeviceBuffer<unsigned char> into_partials_;
  DeviceBuffer<unsigned> into_arrived_;
  // iterate's chunk graphs by label and length.
  std::map<std::pair<std::string, int>, std::unique_ptr<GraphStep>> chunks_;
  std::map<std::string, int> chunk_total_;  // iterate: the last call's flag->count, by label
  PairSort* pair_sort_ = nullptr;
  std::map<std::string, DeviceBuffer<FusedPassTime>> fused_times_;
};

template <typename Select, typename Fn>
void CudaExecutor::parallel_for_selected(const char* label, int n, Select select, Fn fn) {
  if (n <= 0) return;
  const bool timed = begin_timing(label);
  using Body = SelectedBody<Select, Fn>;
  const Body body{select, fn};
  // Enough blocks to fill the GPU (a few per multiprocessor), at most one per candidate.
  const unsigned most = 4u * static_cast<unsigned>(multiprocessors_);
  const unsigned candidates = static_cast<unsigned>(n);
  const dim3 block(kBlockGroupThreads), grid(candidates < most ? candidates : most);
  issue(&for_each_selected<Body>, n, grid, block, body);
  if (timed) end_timing();
}

}  // namespace gs::cuda
