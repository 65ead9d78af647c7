// Physics templates that the CUDA tests run on a CudaExecutor, as plain functions compiled in
// simulation_cuda.cu with the simulation's own instantiation: a .cu file outside that one calls
// these instead of the templates.
//
// Why: nvcc's __host__ __device__ lambdas (GS_HD) copy and call themselves through function
// pointers kept in statics of each translation unit, which the lambda's constructor sets. Where two
// translation units instantiate one template, the linker keeps one copy of each function, and a
// lambda that one unit's copy built is copied by the other's through a pointer that unit never set:
// a host SIGSEGV at a call to address 0 (CudaGripReaction.MatchesTheCpu, sessions 11-12), whether
// it strikes depends on link order and on which test runs first. (`extern template` does not help:
// the templates are inline, and the compiler still instantiates them to inline them.)
// tools/check-cuda-lambdas, a CTest, checks that no such lambda is defined in two objects.
#pragma once

#include "core/cuda/cuda_executor.h"
#include "core/neighbor_grid.h"
#include "core/particle_state.h"
#include "core/rigid_pieces_carlson2004.h"
#include "core/step_params.h"

namespace gs {
template <typename Real>
struct StepBuffers;
}

namespace gs::cuda {

// core/step.h's sort_into_cells.
void sort_into_cells_compiled(CudaExecutor& exec, StepBuffers<float>& b);
// RigidPiecesCarlson2004::label and ::move (core/rigid_pieces_carlson2004.h).
void label_rigid_pieces_compiled(CudaExecutor& exec, const RigidBuffers& r,
                                 const ParticleView<float>& p, const NeighborView<float>& nb);
void move_rigid_pieces_compiled(CudaExecutor& exec, const RigidBuffers& r,
                                const ParticleView<float>& p, const StepParams<float>& sp);

}  // namespace gs::cuda
