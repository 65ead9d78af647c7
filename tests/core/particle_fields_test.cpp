// The field table (core/particle_fields.h) is the one list of per-particle fields: the view has no
// member outside it, and everything generated from it (allocation, the reorder, the snapshot and
// the restart) covers every row.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <set>
#include <string>

#include "core/cpu/openmp_executor.h"
#include "core/particle_fields.h"
#include "core/particle_state.h"
#include "core/state_io.h"
#include "core/step.h"

namespace gs {
namespace {

// A member added to ParticleView by hand, outside the table, changes its size.
static_assert(sizeof(ParticleView<double>) == alignof(void*) + kParticleFieldCount * sizeof(void*));
static_assert(dump_components("position") == 3 && dump_components("flags") == 1);

constexpr ParticleFields kAll{true, true, true, true};
constexpr int kN = 300;

// Value of field row `f` for the particle with id `id`: distinct per field and particle, and
// exact in float.
double tag(int f, int id) {
  return 1000.0 * (f + 1) + id;
}

// Every field of p set from tag(); positions spread over a grid so the sort reorders.
template <typename Real>
void fill(const ParticleView<Real>& p) {
  for (int i = 0; i < p.n; ++i) p.id[i] = (i * 7) % p.n;  // a permutation of 0..n-1
  int row = 0;
  for_each_field(p, [&](const FieldInfo& f, auto* a) {
    using T = std::remove_pointer_t<decltype(a)>;
    if (std::string(f.name) != "id")
      for (int i = 0; i < p.n; ++i) a[i] = static_cast<T>(tag(row, p.id[i]));
    ++row;
  });
  for (int i = 0; i < p.n; ++i) {  // positions inside a 0.01 m box, by id
    p.x[i] = static_cast<Real>(0.001 * (p.id[i] % 10));
    p.y[i] = static_cast<Real>(0.001 * (p.id[i] / 10 % 10));
    p.z[i] = static_cast<Real>(0.001 * (p.id[i] / 100));
  }
}

TEST(ParticleFields, EveryRowIsAllocatedExactlyWhenItsModulesAreOn) {
  for (bool heat : {false, true})
    for (ParticleFields on : {ParticleFields{}, ParticleFields{true, false, false}, kAll}) {
      HostParticles<float> h(kN, on, heat);
      const std::vector<std::string> names = h.allocated();
      for (const FieldInfo& f : kParticleFields)
        EXPECT_EQ(std::count(names.begin(), names.end(), f.name),
                  field_present(f.need, on, heat) ? 1 : 0)
            << f.name;
      EXPECT_EQ(names.size(),
                std::count_if(std::begin(kParticleFields), std::end(kParticleFields),
                              [&](const FieldInfo& f) { return field_present(f.need, on, heat); }));
    }
}

TEST(ParticleFields, TheReorderMovesEveryCarriedFieldAndNoOther) {
  HostParticles<float> a(kN, kAll, true), b(kN, kAll, true);
  StepBuffers<float> buf;
  buf.particles = a.view();
  buf.spare = b.view();
  fill(buf.particles);
  // The spare starts out holding a marker the reorder must overwrite (carried) or leave (others).
  for_each_field(buf.spare, [&](const FieldInfo&, auto* s) {
    using T = std::remove_pointer_t<decltype(s)>;
    std::fill(s, s + kN, T(7));
  });
  std::vector<int> cell(kN), order(kN);
  buf.neighbors.grid = make_grid<float>({0, 0, 0}, {0.01, 0.01, 0.01}, 0.0025);
  std::vector<int> start(static_cast<std::size_t>(buf.neighbors.grid.cells()) + 1);
  buf.cell = cell.data();
  buf.order = order.data();
  buf.cell_start = start.data();
  const ParticleView<float> before = buf.particles;
  cpu::OpenMpExecutor exec(1);
  sort_and_reorder(exec, buf);
  const ParticleView<float> after = buf.particles;  // the former spare
  ASSERT_EQ(after.x, b.view().x);
  int permuted = 0;
  for (int k = 0; k < kN; ++k) permuted += order[k] != k ? 1 : 0;
  EXPECT_GT(permuted, kN / 2);  // the sort did permute: equal slots would prove nothing
  int visited = 0;
  for_each_field(after, before, [&](const FieldInfo& f, auto* dst, auto* src) {
    for (int k = 0; k < kN; ++k) {
      if (f.carried)
        EXPECT_EQ(dst[k], src[order[k]]) << f.name << " slot " << k;
      else
        EXPECT_EQ(dst[k], 7) << f.name << " slot " << k;
    }
    ++visited;
  });
  EXPECT_EQ(visited, kParticleFieldCount);
}

TEST(ParticleFields, TheSnapshotHoldsEveryDumpedRowAndTheRestartRestoresEveryRestartRow) {
  HostParticles<double> a(kN, kAll, true), b(kN, kAll, true);
  const ParticleView<double> src = a.view(), dst = b.view();
  fill(src);
  const Snapshot s = make_snapshot(src, 5, 1e-4, ToolState{});
  std::set<std::string> dumped;
  for (const FieldInfo& f : kParticleFields) {
    if (f.dump[0] != '\0') {
      dumped.insert(f.dump);
      const SnapshotField* field = s.find(f.dump);
      ASSERT_NE(field, nullptr) << f.name;
      EXPECT_EQ(field->unit, f.unit) << f.name;
      EXPECT_EQ(field->restart, f.restart) << f.name;
      EXPECT_EQ(field->components, dump_components(f.dump)) << f.name;
    }
  }
  EXPECT_EQ(s.fields.size(), dumped.size());  // nothing in the snapshot outside the table
  ToolState tools;
  load_snapshot(s, dst, tools);
  int restored_rows = 0;
  for_each_field(dst, src, [&](const FieldInfo& f, auto* restored, auto* original) {
    if (!f.restart) return;
    // Restored in id order: slot k holds the particle with id k.
    for (int i = 0; i < kN; ++i) EXPECT_EQ(restored[src.id[i]], original[i]) << f.name;
    ++restored_rows;
  });
  EXPECT_EQ(restored_rows, std::count_if(std::begin(kParticleFields), std::end(kParticleFields),
                                         [](const FieldInfo& f) { return f.restart; }));
}

}  // namespace
}  // namespace gs
