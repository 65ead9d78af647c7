// The rigid pieces' labelling and motion (core/rigid_pieces_carlson2004.h) run on the GPU on a
// copy of host state, for tests that compare them with the CPU's on the same input.
#pragma once

#include <vector>

#include "core/neighbor_grid.h"
#include "core/particle_state.h"
#include "core/rigid_pieces_carlson2004.h"
#include "core/step_params.h"

namespace gs::test {

// What the GPU left: the rigid scratch (RigidBuffers layout, rigid_scratch_size(n) ints) and,
// after the motion, the positions and velocities.
struct RigidGpuResult {
  std::vector<int> scratch;
  std::vector<float> x, y, z, vx, vy, vz;
};

// Uploads p (every field it has), the neighbour lists of nb (none may overflow) and the rigid
// scratch `rigid` (rigid_scratch_size(p.n) ints, the force pass's marks in it), then runs
// RigidPiecesCarlson2004::label and, with `move`, RigidPiecesCarlson2004::move on a CudaExecutor.
RigidGpuResult gpu_rigid_pieces(const ParticleView<float>& p, const NeighborView<float>& nb,
                                const std::vector<int>& rigid, const StepParams<float>& sp,
                                bool move);

}  // namespace gs::test
