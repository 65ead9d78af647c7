#include "core/cpu/openmp_executor.h"

namespace gs::cpu {

void OpenMpExecutor::sort_by_cell(const char* label, int n, int cells, const int* cell,
                                  const std::int32_t* id, int* cell_start, int* order) {
  const auto t0 = std::chrono::steady_clock::now();
  std::memset(cell_start, 0, sizeof(int) * (static_cast<std::size_t>(cells) + 1));
  for (int i = 0; i < n; ++i) ++cell_start[cell[i] + 1];
  for (int c = 0; c < cells; ++c) cell_start[c + 1] += cell_start[c];
  // Scatter in id order so the order within a cell does not depend on the previous order.
  slot_of_id_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) slot_of_id_[id[i]] = i;
  for (int k = 0; k < n; ++k) {
    const int i = slot_of_id_[k];
    order[cell_start[cell[i]]++] = i;
  }
  // The scatter advanced each start to the next cell's start: shift back.
  for (int c = cells; c > 0; --c) cell_start[c] = cell_start[c - 1];
  cell_start[0] = 0;
  record(label, t0);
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
