// CudaExecutor::parallel_reduce against the CPU's deterministic reduction: sums agree within the
// round-off bound of the two summation orders, a max agrees exactly, n = 0 gives the identity, and
// a reduction inside a graph capture is refused. reduce_into gives parallel_reduce's bits on the
// device, also replayed in a graph; iterate runs its body exactly until the flag says done.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "core/cuda/cuda_executor.h"
#include "core/cuda/cuda_graph.h"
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

// *total = the sum of v[0, n) by reduce_into, on the device.
void sum_into(CudaExecutor& exec, const double* v, int n, double* total) {
  exec.reduce_into(
      "sum", n, 0.0, [=] __device__(int i) { return v[i]; },
      [] __device__(double a, double b) { return a + b; },
      [=] __device__(double t) { *total = t; });
}
double device_sum_into(CudaExecutor& exec, const double* v, int n, double* total) {
  sum_into(exec, v, n, total);
  return exec.read(total);
}

TEST(CudaReduceInto, GivesTheBitsOfParallelReduceDirectlyAndInAGraph) {
  GS_REQUIRE_CUDA_DEVICE();
  const DeviceInfo device = require_device();
  Stream stream;
  CudaExecutor exec(stream.get(), device.multiprocessors);
  DeviceBuffer<double> total(1);
  // One block, many blocks, past the 1024-block cap; twice each (the ticket resets).
  for (const int n : {1, 255, 4097, 300001, 2000003}) {
    const std::vector<double> x = mixed_values<double>(n);
    DeviceBuffer<double> d(x.size());
    d.upload(x.data(), x.size(), exec.stream());
    const double expected = device_sum(exec, x);
    for (int repeat = 0; repeat < 2; ++repeat)
      EXPECT_EQ(device_sum_into(exec, d.data(), n, total.data()), expected) << "n = " << n;
  }
  // Captured once, replayed over new values of the same buffer: each replay sums what is there.
  const int n = 100000;
  DeviceBuffer<double> d(n);
  GraphStep graph;
  const double* const v = d.data();
  double* const out = total.data();
  for (int round = 0; round < 3; ++round) {
    const std::vector<double> x = mixed_values<double>(n + round);
    d.upload(x.data() + round, n, exec.stream());
    const std::vector<double> shown(x.begin() + round, x.end());
    graph.run(exec, [&] { sum_into(exec, v, n, out); });
    EXPECT_EQ(exec.read(out), device_sum(exec, shown)) << "replay " << round;
  }
  EXPECT_EQ(graph.recaptures(), 0);
}

// iterate's body: one more count unless done, done at `stop`.
struct CountTo {
  CudaExecutor& exec;
  LoopFlag* flag;
  int* stop;
  void operator()() const {
    LoopFlag* const f = flag;
    const int* const s = stop;
    exec.launch(1, [=] __device__(int) {
      if (f->done) return;
      ++f->count;
      if (f->count >= *s) f->done = 1;
    });
  }
};

TEST(CudaIterate, RunsTheBodyUntilDoneAndNoFurtherWhateverTheLastCallsCount) {
  GS_REQUIRE_CUDA_DEVICE();
  const DeviceInfo device = require_device();
  Stream stream;
  CudaExecutor exec(stream.get(), device.multiprocessors);
  DeviceBuffer<LoopFlag> flag(1);
  DeviceBuffer<int> stop(1);
  // Growing, shrinking and repeated counts: the chunks are sized by the previous call's count.
  for (const int n : {1, 37, 37, 5, 100, 64, 3, 0, 33}) {
    const LoopFlag start{n == 0 ? 1 : 0, 0};
    flag.upload(&start, 1, exec.stream());
    stop.upload(&n, 1, exec.stream());
    iterate(exec, "count", CountTo{exec, flag.data(), stop.data()}, flag.data());
    const LoopFlag end = exec.read(flag.data());
    EXPECT_EQ(end.count, n);
    EXPECT_EQ(end.done, 1);
  }
}

}  // namespace
}  // namespace gs::cuda
