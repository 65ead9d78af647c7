#include "core/cpu/openmp_executor.h"

#include <algorithm>

#include "core/executor.h"

namespace gs::cpu {

static_assert(LaneExecutor<OpenMpExecutor, float> && LaneExecutor<OpenMpExecutor, double>,
              "the CPU executor offers the contract of core/executor.h with SIMD lanes");

void OpenMpExecutor::counting_sort(int n, int cells, const int* cell, const std::int32_t* id,
                                   int* cell_start, int* order) {
  // Prefix sum and scatter cursors over the occupied cells [lo, hi] only: the body fills a few
  // layers of the domain's grid (the bench domain has 150,000 cells). Below lo every start is 0,
  // above hi it is n.
  int lo = cells, hi = -1;
  for (int i = 0; i < n; ++i) {
    lo = cell[i] < lo ? cell[i] : lo;
    hi = cell[i] > hi ? cell[i] : hi;
  }
  if (n == 0) lo = hi = 0;
  std::memset(cell_start, 0, sizeof(int) * (static_cast<std::size_t>(hi) + 1));
  std::fill(cell_start + hi + 1, cell_start + cells + 1, n);
  cursor_.assign(static_cast<std::size_t>(hi - lo) + 1, 0);
  for (int i = 0; i < n; ++i) ++cursor_[cell[i] - lo];
  for (int c = lo, sum = 0; c <= hi; ++c) {
    cell_start[c] = sum;
    sum += cursor_[c - lo];
    cursor_[c - lo] = cell_start[c];
  }
  // Scatter in id order so the order within a cell does not depend on the previous order.
  slot_of_id_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) slot_of_id_[id[i]] = i;
  for (int k = 0; k < n; ++k) {
    const int i = slot_of_id_[k];
    order[cursor_[cell[i] - lo]++] = i;
  }
}

void OpenMpExecutor::record(const char* label, std::chrono::steady_clock::time_point t0) {
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (std::size_t k = 0; k < labels_.size(); ++k)
    if (labels_[k] == label) {
      times_[k].second += s;
      return;
    }
  for (std::size_t k = 0; k < times_.size(); ++k)
    if (times_[k].first == label) {
      labels_[k] = label;
      times_[k].second += s;
      return;
    }
  labels_.push_back(label);
  times_.emplace_back(label, s);
}

}  // namespace gs::cpu
