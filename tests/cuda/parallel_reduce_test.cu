// CudaExecutor::parallel_reduce against the CPU's deterministic reduction: sums agree within the
// round-off bound of the two summation orders, a max agrees exactly, n = 0 gives the identity, and
// a reduction inside a graph capture is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "core/cuda/cuda_executor.h"
#include "core/cuda/cuda_handles.h"
#include "core/cuda/device.h"
#include "core/cuda/device_buffer.h"
#include "tests/cuda/cuda_test_support.h"

namespace gs::cuda {
namespace {

template <typename T>
std::vector<T> mixed_values(int n) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> exponent(-3.0, 3.0), unit(-1.0, 1.0);
  std::vector<T> x(static_cast<std::size_t>(n));
  for (T& v : x) v = static_cast<T>(unit(rng) * std::pow(10.0, exponent(rng)));
  return x;
}

template <typename T>
T device_sum(CudaExecutor& exec, const std::vector<T>& x) {
  DeviceBuffer<T> d(x.size());
  d.upload(x.data(), x.size(), exec.stream());
  const T* v = d.data();
  return exec.parallel_reduce(
      "sum", static_cast<int>(x.size()), T(0), [=] __device__(int i) { return v[i]; },
      [] __device__(T a, T b) { return a + b; });
}

// A recursive sum whose longest chain of additions is L is off the exact sum by at most
// L eps sum|x| (first order). The CPU chains 1024 terms of a chunk then the chunks; the GPU chains
// a thread's grid-stride share, the 8 levels of a 256-thread tree, then the same for the partials.
template <typename T>
double sum_tolerance(const std::vector<T>& x) {
  const double n = static_cast<double>(x.size());
  const double cpu_chain = 1024 + std::ceil(n / 1024);
  const double blocks = std::min(std::ceil(n / 256), 1024.0);
  const double gpu_chain = std::ceil(n / (256 * blocks)) + 8 + std::ceil(blocks / 256) + 8;
  double abs_sum = 0;
  for (const T v : x) abs_sum += std::fabs(static_cast<double>(v));
  return (cpu_chain + gpu_chain) * std::numeric_limits<T>::epsilon() * abs_sum;
}

TEST(CudaParallelReduce, SumsAgreeWithTheCpuWithinTheirRoundOffBound) {
  GS_REQUIRE_CUDA_DEVICE();
  const DeviceInfo device = require_device();
  Stream stream;
  CudaExecutor exec(stream.get(), device.multiprocessors);
  // Below a block, one block, many blocks, and past the 1024-block cap (grid-stride loops).
  for (const int n : {1, 255, 1000, 4097, 300001, 2000003}) {
    const std::vector<double> xd = mixed_values<double>(n);
    EXPECT_NEAR(device_sum(exec, xd), test::cpu_sum(xd), sum_tolerance(xd)) << "n = " << n;
    const std::vector<float> xf = mixed_values<float>(n);
    EXPECT_NEAR(device_sum(exec, xf), test::cpu_sum(xf), sum_tolerance(xf)) << "n = " << n;
  }
}

// The largest of x[0, n) from identity (n may be 0 with a non-empty x).
float device_max(CudaExecutor& exec, const std::vector<float>& x, int n, float identity) {
  DeviceBuffer<float> d(x.size());
  d.upload(x.data(), x.size(), exec.stream());
  const float* v = d.data();
  return exec.parallel_reduce(
      "max", n, identity, [=] __device__(int i) { return v[i]; },
      [] __device__(float a, float b) { return a > b ? a : b; });
}

// A sum of ones over ten indices; throws std::logic_error where the executor is capturing.
float ten_ones(CudaExecutor& exec) {
  return exec.parallel_reduce(
      "sum", 10, 0.0f, [] __device__(int) { return 1.0f; },
      [] __device__(float a, float b) { return a + b; });
}

TEST(CudaParallelReduce, MaxIsExactAndAnEmptyRangeGivesTheIdentity) {
  GS_REQUIRE_CUDA_DEVICE();
  const DeviceInfo device = require_device();
  Stream stream;
  CudaExecutor exec(stream.get(), device.multiprocessors);
  const std::vector<float> x = mixed_values<float>(123457);
  EXPECT_EQ(device_max(exec, x, static_cast<int>(x.size()), -1e30f), test::cpu_max(x));
  EXPECT_EQ(device_max(exec, x, 0, -7.5f), -7.5f);
}

TEST(CudaParallelReduce, IsRefusedInsideAGraphCapture) {
  GS_REQUIRE_CUDA_DEVICE();
  const DeviceInfo device = require_device();
  Stream stream;
  CudaExecutor exec(stream.get(), device.multiprocessors);
  EXPECT_EQ(ten_ones(exec), 10.0f);
  std::vector<CapturedKernel> kernels;
  GS_CUDA_CHECK(cudaStreamBeginCapture(stream.get(), cudaStreamCaptureModeThreadLocal));
  exec.start_capture(&kernels);
  EXPECT_THROW(ten_ones(exec), std::logic_error);
  exec.finish_direct();
  cudaGraph_t graph = nullptr;
  GS_CUDA_CHECK(cudaStreamEndCapture(stream.get(), &graph));
  if (graph != nullptr) GS_CUDA_CHECK(cudaGraphDestroy(graph));
}

}  // namespace
}  // namespace gs::cuda
