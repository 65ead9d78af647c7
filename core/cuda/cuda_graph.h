// One simulation step as a replayable CUDA graph (see cuda_executor.h for how arguments are kept
// current). The caller passes the recipe as a callable that issues the step's work through the
// executor; `run` captures it the first time and after any change of the launch sequence, and
// otherwise refreshes changed arguments and replays.
#pragma once

#include <cuda_runtime.h>

#include <memory>
#include <string>
#include <vector>

#include "core/cuda/cuda_check.h"
#include "core/cuda/cuda_executor.h"

namespace gs::cuda {

class GraphStep {
 public:
  GraphStep() = default;
  ~GraphStep() { reset(); }
  GraphStep(const GraphStep&) = delete;
  GraphStep& operator=(const GraphStep&) = delete;

  template <typename Recipe>
  void run(CudaExecutor& exec, Recipe recipe) {
    if (graph_exec_ != nullptr) {
      exec.start_update(&kernels_, graph_exec_);
      recipe();
      if (exec.finish_update()) {
        GS_CUDA_CHECK(cudaGraphLaunch(graph_exec_, exec.stream()));
        return;
      }
      reset();
      ++captures_;
    }
    capture(exec, recipe);
    GS_CUDA_CHECK(cudaGraphLaunch(graph_exec_, exec.stream()));
  }

  int recaptures() const { return captures_; }  // captures after the first: launch sequence changed

  void reset() {
    if (graph_exec_ != nullptr) cudaGraphExecDestroy(graph_exec_);
    if (graph_ != nullptr) cudaGraphDestroy(graph_);
    graph_exec_ = nullptr;
    graph_ = nullptr;
    kernels_.clear();
  }

 private:
  template <typename Recipe>
  void capture(CudaExecutor& exec, Recipe& recipe) {
    GS_CUDA_CHECK(cudaStreamBeginCapture(exec.stream(), cudaStreamCaptureModeThreadLocal));
    try {
      exec.start_capture(&kernels_);
      recipe();
    } catch (...) {
      // Leave the stream usable: end the broken capture before passing the error on.
      exec.finish_direct();
      cudaGraph_t broken = nullptr;
      cudaStreamEndCapture(exec.stream(), &broken);
      if (broken != nullptr) cudaGraphDestroy(broken);
      kernels_.clear();
      throw;
    }
    exec.finish_direct();
    GS_CUDA_CHECK(cudaStreamEndCapture(exec.stream(), &graph_));
    GS_CUDA_CHECK(cudaGraphInstantiate(&graph_exec_, graph_, 0));
  }

  cudaGraph_t graph_ = nullptr;
  cudaGraphExec_t graph_exec_ = nullptr;
  std::vector<CapturedKernel> kernels_;
  int captures_ = 0;
};

template <typename Body>
void CudaExecutor::iterate(const char* label, const Body& body, const LoopFlag* flag) {
  require_direct("iterate");
  int& expected = chunk_total_[label];
  int ran = 0;
  while (true) {
    int length = 4;
    for (int k = 32; k >= 1; k /= 2)
      if (expected - ran >= k) {
        length = k;
        break;
      }
    if (timer_ != nullptr) {
      for (int k = 0; k < length; ++k) body();
    } else {
      std::unique_ptr<GraphStep>& chunk = chunks_[{label, length}];
      if (!chunk) chunk = std::make_unique<GraphStep>();
      chunk->run(*this, [&] {
        for (int k = 0; k < length; ++k) body();
      });
    }
    ran += length;
    const LoopFlag now = read(flag);
    if (now.done != 0) {
      expected = now.count;
      return;
    }
  }
}

}  // namespace gs::cuda
