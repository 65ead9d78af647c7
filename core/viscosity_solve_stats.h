// The host side of the implicit viscosity (core/viscosity_weiler2018.h) that every backend shares:
// the run's solve statistics and the bound on solves that did not converge, and the warm start in
// snapshots (a restart field, so that a resumed run repeats the uninterrupted one bit for bit).
#pragma once

#include <string>
#include <vector>

#include "core/conjugate_gradient.h"
#include "core/sim_spec.h"
#include "core/snapshot.h"

namespace gs {

// Implicit viscosity solves so far; all zero with the explicit solver.
struct ViscositySolveStats {
  long long solves = 0;       // steps that solved
  long long iterations = 0;   // CG iterations over all solves
  int max_iterations = 0;     // the most in one solve
  double last_residual = 0;   // [-] |r| / |v_ref| at the end of the latest solve
  double max_residual = 0;    // [-] the largest final |r| / |v_ref| of any solve
  long long unconverged = 0;  // solves that stopped at the iteration cap
  double mean_iterations() const { return solves > 0 ? double(iterations) / solves : 0.0; }
};

// Adds step `step`'s solve. Throws RunError once more solves than
// physics.viscosity.unconverged_limit have not converged.
void record_viscosity_solve(ViscositySolveStats& stats, const CgResult& result, long long step,
                            const PhysicsSpec& physics);

// One line for logs: "implicit viscosity: 12.3 iterations per step (max 40), residual 8.1e-05".
std::string describe(const ViscositySolveStats& stats);

// The snapshot name of the warm start: per particle id, the last solve's change, xyz interleaved.
inline constexpr const char* kWarmStartField = "viscosity_warm_start";

// The warm start (3 n values by id: x, y, z blocks) as a restart field.
template <typename Real>
SnapshotField warm_start_field(const std::vector<Real>& xyz_blocks);
// Reads it back into the same layout; a snapshot without it (an explicit run) gives zeros. Throws
// InputError when it has the wrong size.
template <typename Real>
void load_warm_start(const Snapshot& s, std::vector<Real>& xyz_blocks);

}  // namespace gs
