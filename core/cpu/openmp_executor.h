// The CPU executor of the step recipe (core/step.h): OpenMP loops with a static schedule and a
// serial counting sort, each call timed by its label.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

namespace gs::cpu {

class OpenMpExecutor {
 public:
  // Below this many items a loop runs on the calling thread: forking costs more than it saves.
  static constexpr int kParallelMin = 512;

  explicit OpenMpExecutor(int threads) : threads_(threads) {}

  template <typename Fn>
  void parallel_for(const char* label, int n, const Fn& fn) {
    const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel for schedule(static) num_threads(threads_) if (n >= kParallelMin)
    for (int i = 0; i < n; ++i) fn(i);
    record(label, t0);
  }

  // Counting sort by (cell, id): count -> exclusive prefix sum with a guard -> scatter in id order.
  void sort_by_cell(const char* label, int n, int cells, const int* cell, const std::int32_t* id,
                    int* cell_start, int* order);

  int threads() const {
    return threads_;
  }
  // Accumulated seconds per label, in first-call order.
  const std::vector<std::pair<std::string, double>>& times() const {
    return times_;
  }

 private:
  void record(const char* label, std::chrono::steady_clock::time_point t0);

  int threads_;
  std::vector<std::pair<std::string, double>> times_;
  std::vector<const char*> labels_;  // label pointers seen, parallel to times_, for a fast lookup
  std::vector<int> slot_of_id_;      // scratch of sort_by_cell, sized once
};

}  // namespace gs::cpu
