// The CUDA neighbour grid: its counting sort gives exactly the CPU's (cell, id) order, and the grid
// the shared recipe builds with it finds exactly the pairs within h (brute force), boundary cases
// included: particles on cell faces and pairs at exactly h (excluded, r < h) and just inside it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "core/cuda/cell_sort.h"
#include "core/cuda/compiled_once.h"
#include "core/cuda/cuda_executor.h"
#include "core/cuda/cuda_handles.h"
#include "core/cuda/device.h"
#include "core/cuda/device_buffer.h"
#include "core/cuda/device_particles.h"
#include "core/neighbor_grid.h"
#include "core/step.h"
#include "tests/cuda/cuda_test_support.h"

namespace gs::cuda {
namespace {

struct SortResult {
  std::vector<int> cell_start, order;
};

SortResult sort_on_device(const std::vector<int>& cell, const std::vector<std::int32_t>& id,
                          int cells) {
  const int n = static_cast<int>(cell.size());
  const DeviceInfo device = require_device();
  Stream stream;
  CudaExecutor exec(stream.get(), device.multiprocessors);
  CellSort sort(n, cells);
  exec.set_cell_sort(&sort);
  DeviceBuffer<int> d_cell(cell.size()), d_start(static_cast<std::size_t>(cells) + 1),
      d_order(cell.size());
  DeviceBuffer<std::int32_t> d_id(id.size());
  d_cell.upload(cell.data(), cell.size(), stream.get());
  d_id.upload(id.data(), id.size(), stream.get());
  exec.sort_by_cell("sort", n, cells, d_cell.data(), d_id.data(), d_start.data(), d_order.data());
  SortResult r{std::vector<int>(static_cast<std::size_t>(cells) + 1),
               std::vector<int>(cell.size())};
  d_start.download(r.cell_start.data(), r.cell_start.size(), stream.get());
  d_order.download(r.order.data(), r.order.size(), stream.get());
  GS_CUDA_CHECK(cudaStreamSynchronize(stream.get()));
  return r;
}

TEST(CudaCellSort, GivesExactlyTheCpuCountingSortOrder) {
  GS_REQUIRE_CUDA_DEVICE();
  // Crowded and empty cells alike: 20,000 particles in 3,000 cells, a third of them in 10 cells.
  const int n = 20000, cells = 3000;
  std::mt19937 rng(7);
  std::vector<int> cell(n);
  std::vector<std::int32_t> id(n);
  for (int i = 0; i < n; ++i) {
    cell[i] = i % 3 == 0 ? static_cast<int>(rng() % 10) : static_cast<int>(rng() % cells);
    id[i] = i;
  }
  std::shuffle(id.begin(), id.end(), rng);
  SortResult cpu{std::vector<int>(cells + 1), std::vector<int>(n)};
  gs::test::cpu_sort_by_cell(n, cells, cell.data(), id.data(), cpu.cell_start.data(),
                             cpu.order.data());
  const SortResult gpu = sort_on_device(cell, id, cells);
  EXPECT_EQ(gpu.cell_start, cpu.cell_start);
  EXPECT_EQ(gpu.order, cpu.order);
  EXPECT_EQ(gpu.cell_start.back(), n);
}

// Positions on a 1/64 m lattice with h = 1/4 m, so lattice pairs at distance h are exact; pairs at
// h minus one float step; random particles on a 1/256 grid, so every r^2 is exact in float and
// device FMA contraction cannot move a pair across h.
std::vector<Vec3f> boundary_cloud() {
  std::vector<Vec3f> points;
  const float step = 1.0f / 64.0f;
  for (int k = 0; k < 12; ++k)
    for (int j = 0; j < 12; ++j)
      for (int i = 0; i < 12; ++i)
        points.push_back({0.5f + i * 4 * step, 0.5f + j * 4 * step, 0.5f + k * 4 * step});
  const float inside = std::nextafter(0.25f, 0.0f);
  for (int k = 0; k < 50; ++k) {
    const float x = 0.3f + 0.02f * k;
    points.push_back({x, 2.2f, 2.2f});
    points.push_back({x + inside, 2.2f, 2.2f});
  }
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(0.0f, 3.0f);
  auto q = [&] { return std::floor(u(rng) * 256.0f) / 256.0f; };
  for (int k = 0; k < 4000; ++k) points.push_back({q(), q(), q()});
  return points;
}

long long brute_force_pairs(const std::vector<Vec3f>& p, float h2) {
  long long pairs = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const float dx = p[i].x - p[j].x, dy = p[i].y - p[j].y, dz = p[i].z - p[j].z;
      pairs += dx * dx + dy * dy + dz * dz < h2 ? 1 : 0;
    }
  return pairs;
}

// Builds the grid and neighbour lists with the shared recipe's sort_into_cells on the device
// counts, per particle, the neighbours for_each_neighbor visits other than itself. A small list
// capacity sends crowded particles through the grid fallback, so both paths are counted.
long long device_pairs(const std::vector<Vec3f>& points, float h, int capacity) {
  const int n = static_cast<int>(points.size());
  const DeviceInfo device = require_device();
  Stream stream;
  CudaExecutor exec(stream.get(), device.multiprocessors);
  StepBuffers<float> b;
  NeighborView<float>& nb = b.neighbors;
  nb.grid = make_grid<float>({0, 0, 0}, {3, 3, 3}, h);
  CellSort sort(n, nb.grid.cells());
  exec.set_cell_sort(&sort);
  DeviceParticles<float> state(n, {}, false), spare(n, {}, false);
  DeviceBuffer<int> cell(static_cast<std::size_t>(n)), order(static_cast<std::size_t>(n)),
      start(static_cast<std::size_t>(nb.grid.cells()) + 1), neighbours(static_cast<std::size_t>(n)),
      list(static_cast<std::size_t>(n) * static_cast<std::size_t>(capacity)),
      list_count(static_cast<std::size_t>(n));
  nb.list = list.data();
  nb.count = list_count.data();
  nb.capacity = capacity;
  nb.row_stride = 1;
  nb.col_stride = n;
  HostParticles<float> host(n, {}, false);
  const ParticleView<float> hv = host.view();
  for (int i = 0; i < n; ++i) {
    hv.x[i] = points[i].x;
    hv.y[i] = points[i].y;
    hv.z[i] = points[i].z;
    hv.id[i] = i;
  }
  b.particles = state.view();
  b.spare = spare.view();
  b.cell = cell.data();
  b.order = order.data();
  b.cell_start = start.data();
  copy_fields(b.particles, hv, cudaMemcpyHostToDevice, stream.get());
  cuda::sort_into_cells_compiled(exec, b);
  const ParticleView<float> p = b.particles;
  const NeighborView<float> lists = b.neighbors;
  int* const count = neighbours.data();
  exec.launch(n, [=] __device__(int i) {
    int c = 0;
    for_each_neighbor(lists, p, i, [&](int j, float, float, float, float) { c += j != i ? 1 : 0; });
    count[i] = c;
  });
  std::vector<int> counts(static_cast<std::size_t>(n));
  neighbours.download(counts.data(), counts.size(), stream.get());
  GS_CUDA_CHECK(cudaStreamSynchronize(stream.get()));
  long long twice = 0;
  for (int c : counts) twice += c;
  return twice / 2;
}

TEST(CudaNeighborGrid, FindsExactlyThePairsWithinHOfABruteForceSearch) {
  GS_REQUIRE_CUDA_DEVICE();
  const std::vector<Vec3f> points = boundary_cloud();
  const float h = 0.25f;
  const long long expected = brute_force_pairs(points, h * h);
  ASSERT_GT(expected, 10000);
  EXPECT_EQ(device_pairs(points, h, 64), expected);
  EXPECT_EQ(device_pairs(points, h, 8), expected);
}

}  // namespace
}  // namespace gs::cuda
