// Rigid pieces of cold glass (core/rigid_pieces_carlson2004.h): a piece nothing holds falls at g
// and rests on the floor, a sliding piece takes the floor's condition, a spinning piece keeps its
// angular momentum and shape, a piece on the holder stays put, a gripped piece follows its
// tweezers, and 1 and 2 threads give the same bits.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "core/cpu/simulation_cpu.h"
#include "core/snapshot.h"
#include "core/thesis_scenes.h"
#include "core/vec3.h"
#include "tests/core/pulled_block.h"
#include "tests/core/test_cloud.h"

namespace gs {
namespace {

constexpr double kG = 9.81;

// A 6^3 cube at 300 degC (below the freeze temperature, ~869 degC for borosilicate): all rigid.
SimulationSetup cold_cube() {
  SimulationSetup s;
  s.body.particles_per_side = 6;
  s.body.temperature = 300;
  s.body.holder.kind = HolderKind::kNone;
  s.physics.heat = false;
  s.physics.surface_tension = false;
  s.solver.backend = BackendKind::kCpu;
  s.solver.threads = 1;
  return s;
}

std::vector<Vec3d> positions(const Simulation& sim) {
  const Snapshot snap = sim.snapshot();
  const std::vector<float>& x = snap.find("position")->f32;
  std::vector<Vec3d> r(x.size() / 3);
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = {x[3 * i], x[3 * i + 1], x[3 * i + 2]};
  return r;
}

std::vector<Vec3d> velocities(const Simulation& sim) {
  const Snapshot snap = sim.snapshot();
  const std::vector<float>& v = snap.find("velocity")->f32;
  std::vector<Vec3d> r(v.size() / 3);
  for (std::size_t i = 0; i < r.size(); ++i) r[i] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
  return r;
}

Vec3d mean(const std::vector<Vec3d>& a) {
  Vec3d m;
  for (const Vec3d& v : a) m += v;
  return m * (1.0 / a.size());
}

// Largest change of any particle's distance to particle 0 between a and b: 0 for a rigid motion.
double shape_change(const std::vector<Vec3d>& a, const std::vector<Vec3d>& b) {
  double worst = 0;
  for (std::size_t i = 1; i < a.size(); ++i)
    worst = std::fmax(worst, std::abs(length(a[i] - a[0]) - length(b[i] - b[0])));
  return worst;
}

TEST(RigidPiecesCarlson2004, AColdPieceFallsAtGAndRestsOnTheFloor) {
  const SimulationSetup s = cold_cube();
  cpu::CpuSimulation<float> sim(s);
  const std::vector<Vec3d> x0 = positions(sim);
  const int steps = 2000;  // 0.04 s: falls 7.8 mm of its 17.5 mm
  for (int k = 0; k < steps; ++k) sim.step({});
  const double t = steps * s.solver.dt;
  EXPECT_EQ(sim.stats().frozen, sim.count());
  EXPECT_EQ(sim.stats().rigid_pieces, 1);
  // Free fall: v = -g t, z = z0 - g t^2 / 2 (symplectic Euler: + g t dt / 2), within 0.1 %.
  EXPECT_NEAR(mean(velocities(sim)).z, -kG * t, 1e-3 * kG * t);
  EXPECT_NEAR(mean(positions(sim)).z - mean(x0).z, -0.5 * kG * t * (t + s.solver.dt),
              1e-3 * 0.5 * kG * t * t);
  EXPECT_LT(shape_change(x0, positions(sim)), 1e-6);
  // 0.1 s more: it lands (at 0.06 s) and rests with its lowest layer on the floor (z = 0).
  for (int k = 0; k < 5000; ++k) sim.step({});
  const std::vector<Vec3d> rest = positions(sim);
  double lowest = 1;
  for (const Vec3d& r : rest) lowest = std::fmin(lowest, r.z);
  EXPECT_GE(lowest, 0.0);
  EXPECT_LT(lowest, 1e-6);
  EXPECT_LT(sim.stats().max_speed, 2 * kG * s.solver.dt);  // one step's fall at most
  EXPECT_LT(shape_change(x0, rest), 1e-6);
}

// A piece resting on the floor (lowest layer at z = 0) and sliding along x at 0.1 m/s, for 0.01 s:
// free slip keeps its speed, Coulomb friction slows it at mu g (the floor's impulse per step is
// g dt), no slip stops it at once; its shape stays.
TEST(RigidPiecesCarlson2004, ASlidingPieceTakesTheFloorsCondition) {
  const double v0 = 0.1, mu = 0.3;
  const int steps = 500;
  for (const WallCondition c :
       {WallCondition::kFreeSlip, WallCondition::kFriction, WallCondition::kNoSlip}) {
    SimulationSetup s = cold_cube();
    s.body.center = {0, 0, 2.5 * s.body.spacing};
    s.physics.floor = {c, mu};
    cpu::CpuSimulation<float> sim(s);
    Snapshot snap = sim.snapshot();
    std::vector<float>& v = const_cast<SnapshotField*>(snap.find("velocity"))->f32;
    for (std::size_t i = 0; i < v.size(); i += 3) v[i] = float(v0);
    sim.restore(snap);
    const std::vector<Vec3d> x0 = positions(sim);
    for (int k = 0; k < steps; ++k) sim.step({});
    const double t = steps * s.solver.dt, vx = mean(velocities(sim)).x;
    const double moved = mean(positions(sim)).x - mean(x0).x;
    if (c == WallCondition::kFreeSlip) {
      EXPECT_NEAR(vx, v0, 1e-4 * v0);
      EXPECT_NEAR(moved, v0 * t, 1e-3 * v0 * t);
    } else if (c == WallCondition::kFriction) {
      EXPECT_NEAR(vx, v0 - mu * kG * t, 1e-2 * mu * kG * t);
    } else {
      EXPECT_EQ(vx, 0);
      EXPECT_LT(std::abs(moved), 1e-9);
    }
    double lowest = 1;
    for (const Vec3d& r : positions(sim)) lowest = std::fmin(lowest, r.z);
    EXPECT_NEAR(lowest, 0.0, 1e-6) << int(c);
    EXPECT_LT(shape_change(x0, positions(sim)), 1e-6) << int(c);
  }
}

TEST(RigidPiecesCarlson2004, ASpinningPieceKeepsItsAngularMomentum) {
  SimulationSetup s = cold_cube();
  s.physics.gravity = false;
  s.body.center = {0, 0, 0.05};
  cpu::CpuSimulation<float> sim(s);
  // Spin about a tilted axis at 20 rad/s, set through a snapshot.
  const Vec3d w{12, -4, 15};
  Snapshot snap = sim.snapshot();
  const std::vector<Vec3d> x0 = positions(sim);
  const Vec3d c0 = mean(x0);
  std::vector<float>& v = const_cast<SnapshotField*>(snap.find("velocity"))->f32;
  for (std::size_t i = 0; i < x0.size(); ++i) {
    const Vec3d u = cross(w, x0[i] - c0);
    v[3 * i] = float(u.x);
    v[3 * i + 1] = float(u.y);
    v[3 * i + 2] = float(u.z);
  }
  sim.restore(snap);
  const auto momentum = [&] {
    const std::vector<Vec3d> x = positions(sim), u = velocities(sim);
    const Vec3d c = mean(x);
    Vec3d L;
    for (std::size_t i = 0; i < x.size(); ++i) L += cross(x[i] - c, u[i]);
    return L;
  };
  const Vec3d L0 = momentum();
  for (int k = 0; k < 2500; ++k) sim.step({});  // 0.05 s: one full turn (20 rad/s)
  const Vec3d L = momentum();
  EXPECT_LT(length(L - L0), 1e-4 * length(L0));
  EXPECT_LT(length(mean(positions(sim)) - c0), 1e-7);
  EXPECT_LT(shape_change(x0, positions(sim)), 1e-6);
}

TEST(RigidPiecesCarlson2004, AColdPieceOnTheHolderStaysPut) {
  SimulationSetup s = cold_cube();
  s.body.holder = {HolderKind::kRod, 0, 1.5e-3, 2e-3};
  cpu::CpuSimulation<float> sim(s);
  const Snapshot before = sim.snapshot();
  for (int k = 0; k < 500; ++k) sim.step({});
  EXPECT_EQ(sim.snapshot().find("position")->f32, before.find("position")->f32);
  EXPECT_EQ(sim.stats().max_speed, 0);
}

TEST(RigidPiecesCarlson2004, AGrippedColdPieceFollowsItsTweezers) {
  SimulationSetup s = test::pulled_block_setup();
  s.body.temperature = 500;
  s.body.holder.kind = HolderKind::kNone;
  s.physics.grip_temperature = 0;  // the tweezers grip the cold glass
  cpu::CpuSimulation<float> sim(s);
  const std::vector<Vec3d> x0 = positions(sim);
  const Vec3d direction{0.6, 0, 0.8};
  const double speed = 0.015;
  const int steps = 1000;
  for (int k = 1; k <= steps; ++k) sim.step(test::pulled_block_commands(s, direction, speed, k));
  EXPECT_GT(sim.stats().gripped, 10);
  EXPECT_EQ(sim.stats().rigid_pieces, 1);
  // Every particle, gripped or not, moved with M (0.15 mm), within two steps' motion (the grip
  // closes during the first step, which moves nothing).
  const std::vector<Vec3d> x = positions(sim);
  const Vec3d moved = direction * (speed * steps * s.solver.dt);
  for (std::size_t i = 0; i < x.size(); ++i)
    ASSERT_LT(length(x[i] - x0[i] - moved), 2 * speed * s.solver.dt) << i;
}

// The labelling on random clouds with random frozen particles, against a breadth-first search
// over the pairs r < h: every piece labelled by its smallest slot, the border marked where a
// frozen particle has a non-frozen neighbour, the members grouped by piece in slot order, and
// the rigid particle-steps counted.
TEST(RigidPiecesCarlson2004, LabelsAreTheSmallestSlotOfEachConnectedPiece) {
  const double h = 0.1;
  for (unsigned seed : {1u, 2u, 3u}) {
    test::TestCloud<float> cloud(test::random_cloud(600, {0, 0, 0}, {1, 1, 0.3}, seed), {0, 0, 0},
                                 {1, 1, 0.3}, h);
    const ParticleView<float> p = cloud.view();
    const NeighborView<float>& nb = cloud.neighbors();
    const RigidBuffers& r = cloud.buffers().rigid;
    const int n = p.n;
    std::mt19937 random(seed);
    for (int i = 0; i < n; ++i) p.flags[i] = random() % 10 < 6 ? flag::kFrozen : 0;
    const RigidMarks marks = RigidPiecesCarlson2004::marks(r, p);
    for (int step = 1; step <= 2; ++step) {
      for (int i = 0; i < n; ++i) marks.mark(p.flags[i], i);  // as the force pass does
      RigidPiecesCarlson2004::label(cloud.exec(), r, p, nb);
      // The reference: breadth-first search from each unvisited frozen slot, in slot order.
      std::vector<int> ref(n, -1), border(n, 0);
      int pieces = 0, rigid = 0;
      for (int s = 0; s < n; ++s) {
        if (!RigidPiecesCarlson2004::rigid(p.flags[s]) || ref[s] >= 0) continue;
        ++pieces;
        std::vector<int> queue{s};
        ref[s] = s;
        for (std::size_t q = 0; q < queue.size(); ++q)
          for_each_neighbor(nb, p, queue[q], [&](int j, float, float, float, float) {
            if (RigidPiecesCarlson2004::rigid(p.flags[j]) && ref[j] < 0) {
              ref[j] = s;
              queue.push_back(j);
            }
          });
      }
      for (int i = 0; i < n; ++i) {
        if (ref[i] < 0) continue;
        ++rigid;
        for_each_neighbor(nb, p, i, [&](int j, float, float, float, float) {
          if (ref[j] < 0) border[i] = 1;
        });
        ASSERT_EQ(r.border[i], border[i]) << i;
      }
      ASSERT_GT(pieces, 1);
      for (int i = 0; i < n; ++i) ASSERT_EQ(r.label[i], ref[i]) << i;
      EXPECT_EQ(r.count[0], rigid);
      EXPECT_EQ(r.count[1], pieces);
      EXPECT_EQ(r.count[2], 0);  // left 0 for the next step's marks
      EXPECT_EQ(r.particle_steps(), static_cast<long long>(step) * rigid);
      for (int root = 0; root < n; ++root) {
        if (ref[root] != root) continue;
        int last = -1;
        for (int k = r.piece_start[root]; k < r.piece_start[root + 1]; ++k) {
          ASSERT_EQ(ref[r.member[k]], root);
          ASSERT_GT(r.member[k], last);
          last = r.member[k];
        }
      }
    }
  }
}

// The run report's rigid share: rigid particle-steps are counted every step, none while nothing
// is rigid.
TEST(RigidPiecesCarlson2004, CountsTheRigidParticleSteps) {
  SimulationSetup s = cold_cube();
  cpu::CpuSimulation<float> cold(s);
  for (int k = 0; k < 30; ++k) cold.step({});
  EXPECT_EQ(cold.stats().rigid_particle_steps, 30LL * cold.count());
  s.body.temperature = 1500;
  cpu::CpuSimulation<float> hot(s);
  for (int k = 0; k < 30; ++k) hot.step({});
  EXPECT_EQ(hot.stats().frozen, 0);
  EXPECT_EQ(hot.stats().rigid_particle_steps, 0);
}

// Cools the lowest `fraction` of the particles (by height) to 300 degC, through a snapshot.
void cool_bottom(Simulation& sim, double fraction) {
  Snapshot snap = sim.snapshot();
  const std::vector<Vec3d> x = positions(sim);
  std::vector<double> z(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) z[i] = x[i].z;
  std::vector<double> sorted = z;
  std::sort(sorted.begin(), sorted.end());
  const double below = sorted[static_cast<std::size_t>(fraction * (z.size() - 1))];
  std::vector<float>& t = const_cast<SnapshotField*>(snap.find("temperature"))->f32;
  for (std::size_t i = 0; i < z.size(); ++i)
    if (z[i] <= below) t[i] = 300;
  sim.restore(snap);
}

TEST(RigidPiecesCarlson2004, OneAndTwoThreadsGiveTheSameBits) {
  SimulationSetup s = cold_cube();
  s.body.particles_per_side = 12;
  s.body.temperature = 1500;
  s.physics.surface_tension = true;
  std::vector<float> result[2];
  for (int threads : {1, 2}) {
    s.solver.threads = threads;
    cpu::CpuSimulation<float> sim(s);
    cool_bottom(sim, 0.5);  // a hot half on a rigid half
    for (int k = 0; k < 300; ++k) sim.step({});
    EXPECT_GT(sim.stats().frozen, sim.count() / 3);
    EXPECT_LT(sim.stats().frozen, sim.count());
    result[threads - 1] = sim.snapshot().find("position")->f32;
  }
  EXPECT_EQ(result[0], result[1]);
}

// The cost, a measurement (slow label: GLASSSIM_SLOW_TESTS=1; it checks the rigid part only, a
// shared machine's timings assert nothing): steps/s of a 16^3 body at 1500 degC against the
// same body with its lowest 90 % at 300 degC (rigid), back to back, each after 20 steps of
// warm-up, for the default physics and for the glass preset (implicit viscosity); prints both,
// the ratio and the passes of the step.
void measure_rigid_cost(const char* name, SimulationSetup s, int steps) {
  s.solver.backend = BackendKind::kCpu;
  s.body.temperature = 1500;
  double rate[2];
  for (int cold : {0, 1}) {
    cpu::CpuSimulation<float> sim(s);
    if (cold) cool_bottom(sim, 0.9);
    for (int k = 0; k < 20; ++k) sim.step({});
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < steps; ++k) sim.step({});
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rate[cold] = steps / wall;
    const StepStats st = sim.stats();
    std::printf("%s, %s: %d particles, %d rigid in %d pieces, %.1f steps/s (%s)\n", name,
                cold ? "90 % cold" : "all hot", sim.count(), st.frozen, st.rigid_pieces, rate[cold],
                sim.backend_name().c_str());
    if (st.viscosity_solve.solves > 0)
      std::printf("  CG iterations per solve %.1f\n",
                  double(st.viscosity_solve.iterations) / double(st.viscosity_solve.solves));
    for (const auto& [label, seconds] : sim.pass_times())
      std::printf("  %-36s %.3f s\n", label.c_str(), seconds);
    if (cold) {
      EXPECT_GT(st.frozen, 0.85 * sim.count());
      EXPECT_EQ(st.rigid_pieces, 1);
    }
  }
  std::printf("%s: ratio cold / hot: %.2f\n", name, rate[1] / rate[0]);
}

TEST(RigidPiecesCarlson2004, ANinetyPercentRigidBodyCostsLessThanAHotOne) {
  if (!std::getenv("GLASSSIM_SLOW_TESTS")) GTEST_SKIP() << "cost: set GLASSSIM_SLOW_TESTS=1";
  measure_rigid_cost("default physics", SimulationSetup{}, 200);
  measure_rigid_cost("glass preset", glass_preset(), 100);
}

}  // namespace
}  // namespace gs
