#include "core/cuda/pass_timer.h"

#include <algorithm>

#include "core/cuda/cuda_check.h"

namespace gs::cuda {

PassTimer::PassTimer(int capacity) : pool_(static_cast<std::size_t>(capacity)) {
  for (Record& record : pool_) {
    GS_CUDA_CHECK(cudaEventCreate(&record.start));
    GS_CUDA_CHECK(cudaEventCreate(&record.stop));
  }
}

PassTimer::~PassTimer() {
  for (Record& record : pool_) {
    if (record.start != nullptr) cudaEventDestroy(record.start);
    if (record.stop != nullptr) cudaEventDestroy(record.stop);
  }
}

int PassTimer::label_index(const char* label) {
  for (std::size_t k = 0; k < labels_.size(); ++k)
    if (labels_[k] == label) return static_cast<int>(k);
  labels_.emplace_back(label);
  seconds_.push_back(0.0);
  return static_cast<int>(labels_.size()) - 1;
}

void PassTimer::begin(const char* label, cudaStream_t stream) {
  if (used_ == static_cast<int>(pool_.size())) resolve_oldest_half();
  Record& record = pool_[static_cast<std::size_t>(used_)];
  record.label = label_index(label);
  GS_CUDA_CHECK(cudaEventRecord(record.start, stream));
}

void PassTimer::end(cudaStream_t stream) {
  GS_CUDA_CHECK(cudaEventRecord(pool_[static_cast<std::size_t>(used_)].stop, stream));
  ++used_;
}

void PassTimer::accumulate(int count) {
  GS_CUDA_CHECK(cudaEventSynchronize(pool_[static_cast<std::size_t>(count) - 1].stop));
  for (int k = 0; k < count; ++k) {
    const Record& record = pool_[static_cast<std::size_t>(k)];
    float milliseconds = 0;
    GS_CUDA_CHECK(cudaEventElapsedTime(&milliseconds, record.start, record.stop));
    seconds_[static_cast<std::size_t>(record.label)] += 1e-3 * milliseconds;
  }
}

void PassTimer::resolve() {
  if (used_ == 0) return;
  accumulate(used_);
  used_ = 0;
}

void PassTimer::resolve_oldest_half() {
  // Work recorded half a pool ago is long finished, so this does not wait for the GPU.
  const int half = used_ / 2;
  accumulate(half);
  std::rotate(pool_.begin(), pool_.begin() + half, pool_.begin() + used_);
  used_ -= half;
}

std::vector<std::pair<std::string, double>> PassTimer::totals() {
  resolve();
  std::vector<std::pair<std::string, double>> result;
  for (std::size_t k = 0; k < labels_.size(); ++k) result.emplace_back(labels_[k], seconds_[k]);
  return result;
}

}  // namespace gs::cuda
