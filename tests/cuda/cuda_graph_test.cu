// GraphStep (core/cuda/cuda_graph.h): a captured step replays with the arguments of the current
// step, not those of the step it was captured from, and a step that launches a different sequence
// is captured again.
#include <gtest/gtest.h>

#include <vector>

#include "core/cuda/cuda_executor.h"
#include "core/cuda/cuda_graph.h"
#include "core/cuda/cuda_handles.h"
#include "core/cuda/device.h"
#include "core/cuda/device_buffer.h"
#include "tests/cuda/cuda_test_support.h"

namespace gs::cuda {
namespace {

// One "step": out[i] = out[i] * scale + shift; with `extra`, a second kernel adds 1000.
void toy_step(CudaExecutor& exec, float* out, int n, float scale, float shift, bool extra) {
  exec.parallel_for("scale", n, [=] __device__(int i) { out[i] = out[i] * scale + shift; });
  if (extra) exec.parallel_for("extra", n, [=] __device__(int i) { out[i] += 1000.0f; });
}

std::vector<float> run_steps(bool graphs, int* recaptures) {
  const int n = 1000;
  const DeviceInfo device = require_device();
  Stream stream;
  CudaExecutor exec(stream.get(), device.multiprocessors);
  GraphStep graph;
  DeviceBuffer<float> a(n), b(n);
  std::vector<float> host(n);
  for (int i = 0; i < n; ++i) host[i] = static_cast<float>(i);
  a.upload(host.data(), host.size(), stream.get());
  b.upload(host.data(), host.size(), stream.get());
  for (int s = 0; s < 12; ++s) {
    // Buffers alternate like the recipe's particles/spare; scale, shift and the sequence change.
    float* out = s % 2 == 0 ? a.data() : b.data();
    const float scale = 1.0f + 0.125f * static_cast<float>(s % 3);
    const float shift = static_cast<float>(s);
    const bool extra = s == 7;
    if (graphs)
      graph.run(exec, [&] { toy_step(exec, out, n, scale, shift, extra); });
    else
      toy_step(exec, out, n, scale, shift, extra);
  }
  std::vector<float> result(2 * n);
  a.download(result.data(), n, stream.get());
  b.download(result.data() + n, n, stream.get());
  GS_CUDA_CHECK(cudaStreamSynchronize(stream.get()));
  *recaptures = graph.recaptures();
  return result;
}

TEST(CudaGraphStep, ReplaysWithEachStepsArgumentsAndRecapturesWhenTheSequenceChanges) {
  GS_REQUIRE_CUDA_DEVICE();
  int direct_recaptures = 0, graph_recaptures = 0;
  const std::vector<float> direct = run_steps(false, &direct_recaptures);
  const std::vector<float> graphs = run_steps(true, &graph_recaptures);
  EXPECT_EQ(graphs, direct);
  // Step 7 adds a kernel (capture again), step 8 drops it (again).
  EXPECT_EQ(graph_recaptures, 2);
}

}  // namespace
}  // namespace gs::cuda
