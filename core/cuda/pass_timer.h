// Per-pass GPU time from CUDA events around each labelled pass. Events are read back lazily: when
// the pool is full its older half (work long finished) is read, and totals() reads the rest, so
// timing never makes a step wait for the GPU.
#pragma once

#include <cuda_runtime.h>

#include <string>
#include <utility>
#include <vector>

namespace gs::cuda {

class PassTimer {
 public:
  explicit PassTimer(int capacity = 2048);
  ~PassTimer();
  PassTimer(const PassTimer&) = delete;
  PassTimer& operator=(const PassTimer&) = delete;

  // Brackets GPU work on `stream`; begin/end pairs do not nest.
  void begin(const char* label, cudaStream_t stream);
  void end(cudaStream_t stream);

  // Accumulated seconds per label, in first-seen order; waits for the recorded work to finish.
  std::vector<std::pair<std::string, double>> totals();

 private:
  struct Record {
    int label = 0;
    cudaEvent_t start = nullptr, stop = nullptr;
  };
  // Adds the times of the first `count` records (waits for the last of them).
  void accumulate(int count);
  void resolve();
  // Frees the older half of a full pool.
  void resolve_oldest_half();
  int label_index(const char* label);

  std::vector<Record> pool_;  // events created once; `used_` of them hold unread times
  int used_ = 0;
  std::vector<std::string> labels_;
  std::vector<double> seconds_;  // [s] per label
};

}  // namespace gs::cuda
