// The rigid pieces on the GPU (core/rigid_pieces_carlson2004.h: a concurrent union-find, a stable
// sort and a thread block per piece) against the CPU's serial labelling and one-thread moves, on
// the same input: a 16^3 lattice with a frozen slab past the floor, frozen balls (one held by the
// holder) and scattered frozen particles, four steps of different patterns (the last with nothing
// frozen). Then a whole cold cube falling onto the floor, on both backends.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "core/initial_state.h"
#include "core/rigid_pieces_carlson2004.h"
#include "core/step_params.h"
#include "tests/core/rigid_pieces_compare.h"
#include "tests/core/test_cloud.h"
#include "tests/cuda/cuda_test_support.h"
#include "tests/cuda/rigid_pieces_gpu.h"

namespace gs::test {
namespace {

constexpr int kSide = 16;  // [-] lattice particles per side

// Whether lattice particle (ix, iy, iz) is frozen in step t: the bottom 3 layers (a slab of 768,
// more than a block group's 256 lanes), three balls of radius 2.2 spacings that shift with t,
// and with `scatter` one particle in ~41 anywhere (many pieces of one, two or a few).
bool frozen(int ix, int iy, int iz, int t, bool scatter) {
  if (t == 3) return false;
  if (iz < 3) return true;
  const int centre[3][3] = {{4 + t, 4, 8}, {11, 11 - t, 8}, {8, 4, 13}};
  for (const auto& c : centre) {
    const int dx = ix - c[0], dy = iy - c[1], dz = iz - c[2];
    if (dx * dx + dy * dy + dz * dz <= 4.84) return true;
  }
  const unsigned hash =
      static_cast<unsigned>(ix + kSide * (iy + kSide * iz) + 4099 * t) * 2654435761u;
  return scatter && (hash >> 16) % 41 == 0;
}

// Equal, or adjacent floats: what two roundings to float of doubles ~1e-12 apart can give.
bool within_one_ulp(float a, float b) {
  return a == b || std::nextafter(a, b) == b;
}

TEST(CudaRigidPieces, LabelsMembersAndCountsEqualTheCpusAndMovesAgreeToOneFloatUlp) {
  GS_REQUIRE_CUDA_DEVICE();
  SimulationSetup setup;
  setup.body.particles_per_side = kSide;
  StepParams<float> sp = make_step_params<float>(setup, rest_density(setup));
  const double s = setup.body.spacing;
  const Vec3d origin{0.01, 0.01, 0.01};
  std::vector<Vec3d> lattice;
  for (int iz = 0; iz < kSide; ++iz)
    for (int iy = 0; iy < kSide; ++iy)
      for (int ix = 0; ix < kSide; ++ix) lattice.push_back(origin + Vec3d{ix * s, iy * s, iz * s});
  // Neighbours within 1.5 spacings: faces and edges, 19 with itself (no list overflows).
  TestCloud<float> cloud(lattice, origin - Vec3d{2 * s, 2 * s, 2 * s},
                         origin + Vec3d{(kSide + 1) * s, (kSide + 1) * s, (kSide + 1) * s}, 1.5 * s,
                         32);
  // The floor half a spacing above the slab's bottom layer: the slab is moved back onto it.
  sp.lo_x = sp.lo_y = static_cast<float>(origin.x - 10 * s);
  sp.lo_z = static_cast<float>(origin.z + 0.5 * s);
  sp.hi_x = sp.hi_y = sp.hi_z = static_cast<float>(origin.x + 30 * s);
  const ParticleView<float> p = cloud.view();
  const NeighborView<float>& nb = cloud.neighbors();
  const int n = p.n;
  std::vector<int> scratch(rigid_scratch_size(n), 0);
  const RigidBuffers r = rigid_buffers(scratch.data(), n);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> speed(-0.05, 0.05);
  for (int t = 0; t < 4; ++t) {
    SCOPED_TRACE("step " + std::to_string(t));
    for (int i = 0; i < n; ++i) {
      const int id = p.id[i], ix = id % kSide, iy = id / kSide % kSide, iz = id / kSide / kSide;
      const bool cold = frozen(ix, iy, iz, t, true);
      const bool held = ix == 8 && iy == 4 && iz == 13;  // the third ball's centre
      p.flags[i] = (cold ? flag::kFrozen : 0u) | (held ? flag::kFixed : 0u);
      p.vx[i] = static_cast<float>(speed(rng));
      p.vy[i] = static_cast<float>(speed(rng));
      p.vz[i] = static_cast<float>(speed(rng) - (iz < 3 ? 0.1 : 0.0));
      // The force pass's marks (core/force_pass.h).
      r.label[i] = cold ? i : -1;
      if (cold) r.count[2] = 1;
    }
    const RigidGpuResult gpu = gpu_rigid_pieces(p, nb, scratch, sp, true);
    RigidPiecesCarlson2004::label(cloud.exec(), r, p, nb);
    RigidPiecesCarlson2004::move(cloud.exec(), r, p, sp);
    std::vector<int> g = gpu.scratch;
    const RigidBuffers q = rigid_buffers(g.data(), n);
    if (t < 3) {
      EXPECT_GE(r.count[1], 10);  // several pieces, large and small
    }
    int compared = 0;
    ASSERT_NO_FATAL_FAILURE(expect_same_rigid_pieces(q, r, n, &compared));
    EXPECT_EQ(compared, r.count[0]);
    // The moves sum the same doubles in another order (the block's tree): X, V, L and I agree to
    // ~1e-13 relative, which moves a member by ~1e-14 m, far below a float ulp (~2e-9 m here):
    // each position rounds to the same float or the adjacent one. Velocities V + omega x d: the
    // same, plus 1e-10 m/s where a component is a small difference of ~0.1 m/s terms.
    for (int i = 0; i < n; ++i) {
      EXPECT_TRUE(within_one_ulp(gpu.x[i], p.x[i])) << "x of slot " << i;
      EXPECT_TRUE(within_one_ulp(gpu.y[i], p.y[i])) << "y of slot " << i;
      EXPECT_TRUE(within_one_ulp(gpu.z[i], p.z[i])) << "z of slot " << i;
      const float v[3] = {gpu.vx[i], gpu.vy[i], gpu.vz[i]}, w[3] = {p.vx[i], p.vy[i], p.vz[i]};
      for (int a = 0; a < 3; ++a) {
        const float ulp =
            std::nextafter(std::abs(w[a]), std::numeric_limits<float>::infinity()) - std::abs(w[a]);
        EXPECT_LE(std::abs(v[a] - w[a]), ulp + 1e-10) << "velocity " << a << " of slot " << i;
      }
    }
  }
}

// A 6^3 cube at 300 degC (all rigid, one piece) falls 200 steps onto the no-slip floor on both
// backends, graphs on. Each step its one piece moves by the same gravity; the GPU's sums differ by
// rounding only, ~1 float ulp (2e-9 m = 2e-6 spacings) a step, so after 200 steps < 1e-3
// spacings: a wrong label or a lost member would leave a particle behind by the fall itself.
TEST(CudaRigidPieces, AColdCubeFallsOntoTheFloorAsOnTheCpu) {
  GS_REQUIRE_CUDA_DEVICE();
  Scene scene;
  SimulationSetup& s = scene.setup;
  s.body.particles_per_side = 6;
  s.body.temperature = 300;
  s.body.holder.kind = HolderKind::kNone;
  s.physics.heat = false;
  s.physics.surface_tension = false;
  const std::unique_ptr<Simulation> cpu = run_scene(scene, BackendKind::kCpu, 0);
  const std::unique_ptr<Simulation> gpu = run_scene(scene, BackendKind::kCuda, 0);
  for (int step = 0; step < 20; ++step) {
    advance(*cpu, scene, 1);
    advance(*gpu, scene, 1);
    EXPECT_EQ(gpu->stats().rigid_pieces, cpu->stats().rigid_pieces) << "step " << step;
  }
  EXPECT_EQ(cpu->stats().rigid_pieces, 1);
  advance(*cpu, scene, 180);
  advance(*gpu, scene, 180);
  const Deviation d = deviation(cpu->snapshot(), gpu->snapshot());
  std::cout << "[ parity   ] cold cube, 200 steps: " << describe(d, s.body.spacing) << "\n";
  EXPECT_LE(d.max_position, 1e-3 * s.body.spacing);
  EXPECT_EQ(gpu->stats().rigid_particle_steps, cpu->stats().rigid_particle_steps);
}

}  // namespace
}  // namespace gs::test
