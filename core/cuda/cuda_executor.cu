#include "core/cuda/cuda_executor.h"

#include <stdexcept>
#include <string>

#include "core/cuda/cuda_graph.h"
#include "core/executor.h"

namespace gs::cuda {

static_assert(GroupExecutor<CudaExecutor>,
              "the CUDA executor offers the contract of core/executor.h with lane groups");
static_assert(kKeepsValues<CudaExecutor>,
              "the CUDA executor keeps reductions and loops on the device (core/executor.h)");

CudaExecutor::CudaExecutor(cudaStream_t stream, int multiprocessors, int lanes_per_particle)
    : stream_(stream),
      multiprocessors_(multiprocessors),
      lanes_(lanes_per_particle),
      into_partials_(kReduceBlocksMax * kReduceIntoBytes),
      into_arrived_(1) {
  GS_CUDA_CHECK(cudaMemsetAsync(into_arrived_.data(), 0, sizeof(unsigned), stream_));
}

CudaExecutor::~CudaExecutor() = default;

void CudaExecutor::require_direct(const char* what) const {
  if (mode_ != LaunchMode::kDirect)
    throw std::logic_error(std::string(what) +
                           " hands a value to the host: it cannot run inside a CUDA graph capture");
}

void* CudaExecutor::reduce_scratch(std::size_t bytes) {
  if (reduce_scratch_.size() < bytes) reduce_scratch_ = DeviceBuffer<unsigned char>(bytes);
  return reduce_scratch_.data();
}

FusedPassTime* CudaExecutor::fused_times(const char* label) {
  DeviceBuffer<FusedPassTime>& times = fused_times_[label];
  if (times.size() == 0) {
    times = DeviceBuffer<FusedPassTime>(kFusedPassTimes);
    GS_CUDA_CHECK(cudaMemsetAsync(times.data(), 0, times.bytes(), stream_));
  }
  return times.data();
}

std::vector<std::pair<std::string, double>> CudaExecutor::fused_pass_times() {
  std::vector<std::pair<std::string, double>> result;
  std::vector<FusedPassTime> times(kFusedPassTimes);
  for (const auto& [loop, buffer] : fused_times_) {
    buffer.download(times.data(), times.size(), stream_);
    GS_CUDA_CHECK(cudaStreamSynchronize(stream_));
    for (const FusedPassTime& t : times)
      if (t.label != nullptr)
        result.emplace_back(loop + " > " + std::string(t.name), 1e-9 * t.nanoseconds);
  }
  return result;
}

void CudaExecutor::start_capture(std::vector<CapturedKernel>* kernels) {
  kernels_ = kernels;
  kernels_->clear();
  mode_ = LaunchMode::kCapture;
}

void CudaExecutor::start_update(std::vector<CapturedKernel>* kernels, cudaGraphExec_t exec) {
  kernels_ = kernels;
  exec_ = exec;
  next_ = 0;
  mismatch_ = false;
  mode_ = LaunchMode::kUpdate;
}

bool CudaExecutor::finish_update() {
  mode_ = LaunchMode::kDirect;
  return !mismatch_ && next_ == kernels_->size();
}

void CudaExecutor::remember(const void* function, int n, dim3 grid, dim3 block, const void* fn,
                            std::size_t bytes) {
  cudaStreamCaptureStatus status = cudaStreamCaptureStatusNone;
  const cudaGraphNode_t* leaves = nullptr;
  std::size_t leaf_count = 0;
  GS_CUDA_CHECK(
      cudaStreamGetCaptureInfo(stream_, &status, nullptr, nullptr, &leaves, nullptr, &leaf_count));
  if (status != cudaStreamCaptureStatusActive || leaf_count != 1)
    throw_cuda_error(cudaErrorStreamCaptureInvalidated, "graph capture of a kernel launch",
                     __FILE__, __LINE__);
  CapturedKernel kernel;
  kernel.node = leaves[0];
  kernel.function = function;
  kernel.n = n;
  kernel.grid = grid;
  kernel.block = block;
  const auto* first = static_cast<const unsigned char*>(fn);
  kernel.arguments.assign(first, first + bytes);
  kernels_->push_back(std::move(kernel));
}

void CudaExecutor::update(const void* function, int n, dim3 grid, dim3 block, const void* fn,
                          std::size_t bytes) {
  if (mismatch_) return;
  if (next_ >= kernels_->size()) {
    mismatch_ = true;
    return;
  }
  CapturedKernel& kernel = (*kernels_)[next_++];
  if (kernel.function != function || kernel.n != n || kernel.arguments.size() != bytes) {
    mismatch_ = true;
    return;
  }
  if (std::memcmp(kernel.arguments.data(), fn, bytes) == 0) return;
  int count = n;
  void* arguments[] = {&count, const_cast<void*>(fn)};
  cudaKernelNodeParams params{};
  params.func = const_cast<void*>(function);
  params.gridDim = grid;
  params.blockDim = block;
  params.sharedMemBytes = 0;
  params.kernelParams = arguments;
  GS_CUDA_CHECK(cudaGraphExecKernelNodeSetParams(exec_, kernel.node, &params));
  std::memcpy(kernel.arguments.data(), fn, bytes);
}

}  // namespace gs::cuda
