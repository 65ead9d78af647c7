// The CPU executor runs the neighbour passes over SIMD lanes (core/cpu/lane_passes.h,
// core/cpu/neighbor_lanes.h); an executor without lanes runs the scalar loops the CUDA backend
// runs. Both must give the same state bit for bit, including blocks cut short at n and overflowing
// lists.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <random>
#include <vector>

#include "core/cpu/openmp_executor.h"
#include "core/initial_state.h"
#include "core/step.h"
#include "core/thesis_scenes.h"
#include "test_cloud.h"
#include "tests/core/rigid_pieces_compare.h"

namespace gs {
namespace {

// The OpenMP executor's loops without its lanes: step() takes the scalar loops.
struct ScalarExecutor {
  cpu::OpenMpExecutor inner{2};

  template <typename Fn>
  void parallel_for(const char* label, int n, const Fn& fn) {
    inner.parallel_for(label, n, fn);
  }
  template <typename... Args>
  void sort_by_cell(const Args&... args) {
    inner.sort_by_cell(args...);
  }
  template <typename T, typename Map, typename Combine>
  T parallel_reduce(const char* label, int n, T identity, const Map& map, const Combine& combine) {
    return inner.parallel_reduce(label, n, identity, map, combine);
  }
};
static_assert(Executor<ScalarExecutor> && !LaneExecutor<ScalarExecutor, float> &&
              !GroupExecutor<ScalarExecutor>);

// Without parallel_reduce it is no executor: step() refuses it with "constraints not satisfied".
struct NoReduce {
  cpu::OpenMpExecutor inner{1};
  template <typename Fn>
  void parallel_for(const char* label, int n, const Fn& fn) {
    inner.parallel_for(label, n, fn);
  }
  template <typename... Args>
  void sort_by_cell(const Args&... args) {
    inner.sort_by_cell(args...);
  }
};
static_assert(!Executor<NoReduce>);

// An executor that offers lane groups (of one lane, as a host can): the neighbour passes go
// through its parallel_for_groups, with its Group.
struct OneLaneGroups : ScalarExecutor {
  using Group = OneLane;
  int group_loops = 0;
  template <typename Fn>
  void parallel_for_groups(const char* label, int n, const Fn& fn) {
    ++group_loops;
    inner.parallel_for(label, n, [&](int i) { fn(i, Group{}); });
  }
};
static_assert(GroupExecutor<OneLaneGroups> && !LaneExecutor<OneLaneGroups, float>);

// A Group that cannot sum is no LaneGroup, so its executor is no GroupExecutor: step() refuses it.
struct NoSum {
  int size = 1, rank = 0;
  int kept_below(bool, int*) const { return 0; }
  void sync() const {}
};
struct NoSumGroups : ScalarExecutor {
  using Group = NoSum;
  template <typename Fn>
  void parallel_for_groups(const char*, int, const Fn&) {}
};
static_assert(!LaneGroup<NoSum> && !GroupExecutor<NoSumGroups>);

// An executor with block groups (of one lane) and a stable pair sort, as the GPU's: the rigid
// pieces take its labelling (label_concurrent) and parallel_for_selected. Every loop is serial:
// the host's hooks are no atomics.
struct OneLaneBlocks {
  cpu::OpenMpExecutor inner{1};
  using BlockGroup = OneLane;
  int selected_loops = 0, sorts = 0;

  template <typename Fn>
  void parallel_for(const char*, int n, const Fn& fn) {
    for (int i = 0; i < n; ++i) fn(i);
  }
  template <typename... Args>
  void sort_by_cell(const Args&... args) {
    inner.sort_by_cell(args...);
  }
  template <typename T, typename Map, typename Combine>
  T parallel_reduce(const char* label, int n, T identity, const Map& map, const Combine& combine) {
    return inner.parallel_reduce(label, n, identity, map, combine);
  }
  template <typename Select, typename Fn>
  void parallel_for_selected(const char*, int n, const Select& select, const Fn& fn) {
    ++selected_loops;
    for (int i = 0; i < n; ++i)
      if (select(i)) fn(i, BlockGroup{});
  }
  void sort_pairs(const char*, int n, int bits, const int* keys, int* keys_sorted,
                  const int* values, int* values_sorted) {
    ++sorts;
    std::vector<int> order(static_cast<std::size_t>(n));
    std::iota(order.begin(), order.end(), 0);
    const int mask = (1 << bits) - 1;
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return (keys[a] & mask) < (keys[b] & mask); });
    for (int k = 0; k < n; ++k) {
      keys_sorted[k] = keys[order[k]];
      values_sorted[k] = values[order[k]];
    }
  }
};
static_assert(BlockExecutor<OneLaneBlocks> && !GroupExecutor<OneLaneBlocks>);

constexpr int kCount = 1001;   // not a multiple of any lane width
constexpr int kCapacity = 32;  // a random cloud of this density overflows some lists

// A random cloud of the bench body's density, moving, with some particles held fixed, hot but for
// its third of lowest x, which is below the freeze temperature: whole lane blocks of frozen
// particles (they walk no neighbours in the force pass) and blocks that mix them with hot ones.
// With `border` the grid covers only the middle half of the cloud: the particles outside are
// clamped into its border cells, whose rows the grid's edge cuts.
template <typename Real>
test::TestCloud<Real> hot_cloud(const SimulationSetup& s, bool border) {
  const double a = s.body.spacing * std::cbrt(static_cast<double>(kCount));
  const Vec3d lo = s.body.center - Vec3d{a / 2, a / 2, a / 2}, hi = lo + Vec3d{a, a, a};
  const Vec3d quarter{a / 4, a / 4, a / 4};
  test::TestCloud<Real> cloud(test::random_cloud(kCount, lo, hi, 9),
                              border ? lo + quarter : s.physics.domain_min,
                              border ? hi - quarter : s.physics.domain_max,
                              s.physics.smoothing_length_ratio * s.body.spacing, kCapacity);
  const ParticleView<Real> p = cloud.view();
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> v(-0.02, 0.02), t(1000, 1400);
  for (int i = 0; i < p.n; ++i) {
    p.vx[i] = static_cast<Real>(v(rng));
    p.vy[i] = static_cast<Real>(v(rng));
    p.vz[i] = static_cast<Real>(v(rng));
    p.temperature[i] = static_cast<Real>(p.x[i] < lo.x + a / 3 ? 700.0 : t(rng));
    p.flags[i] = i % 97 == 0 ? flag::kFixed : 0u;
  }
  return cloud;
}

// The state of a and b is the same bit for bit, and forces acted (equal zeros would prove nothing).
template <typename Real>
void expect_same_state(const ParticleView<Real>& a, const ParticleView<Real>& b) {
  EXPECT_EQ(std::memcmp(a.id, b.id, sizeof(std::int32_t) * kCount), 0);
  EXPECT_EQ(std::memcmp(a.flags, b.flags, sizeof(std::uint32_t) * kCount), 0);
  struct Field {
    const char* name;
    const Real *a, *b;
  };
  for (const Field& f :
       {Field{"x", a.x, b.x}, Field{"y", a.y, b.y}, Field{"z", a.z, b.z}, Field{"vx", a.vx, b.vx},
        Field{"vy", a.vy, b.vy}, Field{"vz", a.vz, b.vz}, Field{"ax", a.ax, b.ax},
        Field{"ay", a.ay, b.ay}, Field{"az", a.az, b.az}, Field{"density", a.density, b.density},
        Field{"pressure", a.pressure, b.pressure}, Field{"viscosity", a.viscosity, b.viscosity},
        Field{"temperature", a.temperature, b.temperature}, Field{"color", a.color, b.color}})
    EXPECT_EQ(std::memcmp(f.a, f.b, sizeof(Real) * kCount), 0) << f.name;
  double amax = 0;
  for (int i = 0; i < kCount; ++i) amax = std::max(amax, std::abs(double(a.ax[i])));
  EXPECT_GT(amax, 0.0);
}

template <typename Real>
void expect_lanes_equal_scalar(bool border) {
  Scene sc = bench_scene(10);
  const SimulationSetup& s = sc.setup;
  StepParams<Real> sp = make_step_params<Real>(s, rest_density(s));
  ToolState tools;
  test::TestCloud<Real> lanes = hot_cloud<Real>(s, border), scalar = hot_cloud<Real>(s, border);
  ScalarExecutor plain;
  int overflowed = 0;
  for (int k = 0; k < 4; ++k) {
    set_tool_params(sp, tools, sc.commands_at((k + 1) * s.solver.dt));
    step(lanes.exec(), lanes.buffers(), sp);
    step(plain, scalar.buffers(), sp);
    for (int i = 0; i < kCount; ++i) overflowed += lanes.neighbors().count[i] >= kCapacity;
  }
  EXPECT_GT(overflowed, 0);
  int frozen = 0;
  for (int i = 0; i < kCount; ++i) frozen += (lanes.view().flags[i] & flag::kFrozen) != 0;
  EXPECT_GT(frozen, kCount / 4);
  expect_same_state(lanes.view(), scalar.view());
}

// The force pass's lanes read velocities, positions, densities and pressures from the records the
// density pass wrote; a pass in between that changed one without rewriting its record must stop
// the run, not make the lanes disagree with the scalar loops.
TEST(StepLanesDeathTest, AStaleRecordStopsTheRun) {
  Scene sc = bench_scene(10);
  test::TestCloud<float> cloud = hot_cloud<float>(sc.setup, false);
  const ParticleView<float> p = cloud.view();
  std::vector<float> records(static_cast<std::size_t>(kRecordFields) * kCount);
  for (int i = 0; i < kCount; ++i) write_record(p, records.data(), i);
  const LaneBlock<4> b = lane_block<4>(cloud.neighbors(), kCount, 8);
  check_records(p, records.data(), b);  // current: returns
  p.vy[10] += 1e-3f;
  EXPECT_DEATH(check_records(p, records.data(), b), "lane record of slot 10 no longer holds");
}

// The recipe hands the neighbour passes to an executor's groups: density, colour + temperature and
// forces, one loop each per step, with the scalar loops' bits for groups of one lane.
TEST(StepLanes, AGroupExecutorRunsTheNeighbourPassesInItsGroups) {
  Scene sc = bench_scene(10);
  const SimulationSetup& s = sc.setup;
  StepParams<double> sp = make_step_params<double>(s, rest_density(s));
  ToolState tools;
  test::TestCloud<double> grouped = hot_cloud<double>(s, false),
                          scalar = hot_cloud<double>(s, false);
  OneLaneGroups groups;
  ScalarExecutor plain;
  for (int k = 0; k < 4; ++k) {
    set_tool_params(sp, tools, sc.commands_at((k + 1) * s.solver.dt));
    step(groups, grouped.buffers(), sp);
    step(plain, scalar.buffers(), sp);
  }
  EXPECT_EQ(groups.group_loops, 3 * 4);
  expect_same_state(grouped.view(), scalar.view());
}

// The GPU's labelling (a union-find whose hooks keep the smaller root, a stable sort by label,
// piece starts from the sorted keys) gives the serial labelling's labels, borders, members (in
// slot order) and counts, and with one lane the moves are the serial ones: the same bits.
TEST(StepLanes, ABlockExecutorLabelsAndMovesTheRigidPiecesAsTheSerialLoops) {
  Scene sc = bench_scene(10);
  const SimulationSetup& s = sc.setup;
  StepParams<float> sp = make_step_params<float>(s, rest_density(s));
  ToolState tools;
  test::TestCloud<float> blocked = hot_cloud<float>(s, false), scalar = hot_cloud<float>(s, false);
  std::vector<int> sort_scratch(3 * kCount);
  RigidBuffers& q = blocked.buffers().rigid;
  q.key = sort_scratch.data();
  q.key_sorted = q.key + kCount;
  q.slot = q.key_sorted + kCount;
  std::iota(q.slot, q.slot + kCount, 0);
  // Besides the cold third (one piece), one particle in 20 cold anywhere: many small pieces.
  std::mt19937 rng(11);
  for (int i = 0; i < kCount; ++i)
    if (rng() % 20 == 0) blocked.view().temperature[i] = scalar.view().temperature[i] = 700;
  const RigidBuffers& r = scalar.buffers().rigid;
  OneLaneBlocks blocks;
  ScalarExecutor plain;
  for (int k = 0; k < 4; ++k) {
    set_tool_params(sp, tools, sc.commands_at((k + 1) * s.solver.dt));
    step(blocks, blocked.buffers(), sp);
    step(plain, scalar.buffers(), sp);
    EXPECT_GT(r.count[1], 10);
    ASSERT_NO_FATAL_FAILURE(test::expect_same_rigid_pieces(q, r, kCount));
  }
  EXPECT_EQ(blocks.sorts, 4);
  EXPECT_EQ(blocks.selected_loops, 4);
  expect_same_state(blocked.view(), scalar.view());
}

TEST(StepLanes, FloatLanesEqualScalarLoops) {
  expect_lanes_equal_scalar<float>(false);
}
TEST(StepLanes, DoubleLanesEqualScalarLoops) {
  expect_lanes_equal_scalar<double>(false);
}
TEST(StepLanes, FloatLanesEqualScalarLoopsAtTheGridBorder) {
  expect_lanes_equal_scalar<float>(true);
}
TEST(StepLanes, DoubleLanesEqualScalarLoopsAtTheGridBorder) {
  expect_lanes_equal_scalar<double>(true);
}

}  // namespace
}  // namespace gs
