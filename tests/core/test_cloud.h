// Test fixtures: a particle cloud at given positions with a built grid and neighbour lists, by the
// same sort_into_cells the step uses; random clouds; connected pieces and the spike of a particle
// set.
#pragma once

#include <cstdint>
#include <vector>

#include "analysis/body_pieces.h"
#include "core/cpu/openmp_executor.h"
#include "core/particle_state.h"
#include "core/step.h"
#include "core/step_params.h"

namespace gs::test {

template <typename Real>
class TestCloud {
 public:
  // Particles at `positions` in a box [lo, hi], support radius h; every optional field allocated.
  TestCloud(const std::vector<Vec3d>& positions, Vec3d lo, Vec3d hi, double h, int capacity = 64)
      : a_(static_cast<int>(positions.size()), {true, true, true, true}, true),
        b_(static_cast<int>(positions.size()), {true, true, true, true}, true),
        exec_(1) {
    const int n = static_cast<int>(positions.size());
    buffers_.particles = a_.view();
    buffers_.spare = b_.view();
    const ParticleView<Real> p = buffers_.particles;
    for (int i = 0; i < n; ++i) {
      p.x[i] = static_cast<Real>(positions[i].x);
      p.y[i] = static_cast<Real>(positions[i].y);
      p.z[i] = static_cast<Real>(positions[i].z);
      p.id[i] = i;
    }
    NeighborView<Real>& nb = buffers_.neighbors;
    nb.grid = make_grid<Real>(lo, hi, h);
    cell_.resize(n);
    order_.resize(n);
    start_.resize(static_cast<std::size_t>(nb.grid.cells()) + 1);
    list_.resize(static_cast<std::size_t>(n) * capacity);
    count_.resize(n);
    nb.list = list_.data();
    nb.count = count_.data();
    nb.capacity = capacity;
    nb.row_stride = capacity;
    nb.col_stride = 1;
    buffers_.cell = cell_.data();
    buffers_.order = order_.data();
    buffers_.cell_start = start_.data();
    rigid_.resize(rigid_scratch_size(n));
    buffers_.rigid = rigid_buffers(rigid_.data(), n);
    sort();
  }

  // The implicit viscosity solve's scratch (sp.viscosity_implicit), as the backends allocate it:
  // the CG vectors, blocks, prescribed marks, one pair coefficient per neighbour-list slot and the
  // product's records; no warm start.
  void allocate_viscosity_solver(const CgSettings& settings) {
    const std::size_t n = static_cast<std::size_t>(buffers_.particles.n);
    solver_vectors_.assign(18 * n, 0.0);
    solver_blocks_.assign(n, Sym3{});
    solver_fixed_.assign(n, 0);
    const NeighborView<Real>& nb = buffers_.neighbors;
    solver_pairs_.assign(n * static_cast<std::size_t>(nb.capacity), 0.0);
    WeilerBuffers& w = buffers_.viscosity_solver;
    double* next = solver_vectors_.data();
    for (Vec3Field<double>* f : {&w.cg.x, &w.cg.b, &w.cg.r, &w.cg.z, &w.cg.d, &w.cg.q}) {
      *f = {next, next + n, next + 2 * n};
      next += 3 * n;
    }
    w.block = solver_blocks_.data();
    w.fixed = solver_fixed_.data();
    w.pairs = {solver_pairs_.data(), nb.capacity, nb.row_stride, nb.col_stride};
    w.rows = solver_rows_.allocate(n, nb.capacity);
    w.scalars = &solver_scalars_;
    buffers_.viscosity_settings = settings;
  }

  void sort() { sort_into_cells(exec_, buffers_); }
  ParticleView<Real> view() const { return buffers_.particles; }
  const NeighborView<Real>& neighbors() const { return buffers_.neighbors; }
  StepBuffers<Real>& buffers() { return buffers_; }
  cpu::OpenMpExecutor& exec() { return exec_; }

 private:
  HostParticles<Real> a_, b_;
  std::vector<int> cell_, order_, start_, list_, count_, rigid_;
  std::vector<double> solver_vectors_, solver_pairs_;
  std::vector<Sym3> solver_blocks_;
  std::vector<std::uint8_t> solver_fixed_;
  WeilerRowsStorage solver_rows_;
  WeilerScalars solver_scalars_;
  StepBuffers<Real> buffers_;
  cpu::OpenMpExecutor exec_;
};

// n points uniform in [lo, hi], reproducible from seed.
std::vector<Vec3d> random_cloud(int n, Vec3d lo, Vec3d hi, unsigned seed);

// The scene tests' pieces and spike are glasssim compare's (analysis/body_pieces.h), on a
// snapshot's float positions (xyz interleaved).
using analysis::SplitShape;
int connected_pieces(const std::vector<float>& xyz, double h, std::vector<int>* piece_of = nullptr);
SplitShape measure_split(const std::vector<float>& xyz, double h);

}  // namespace gs::test
