// Host-side state in and out, shared by every backend so snapshots, restore checks, statistics and
// blow-up messages are identical: a backend with device memory copies into a host ParticleView and
// calls these.
#pragma once

#include "core/neighbor_grid.h"
#include "core/particle_state.h"
#include "core/simulation.h"
#include "core/snapshot.h"
#include "core/step_params.h"

namespace gs {

// The dumped fields of the table (core/particle_fields.h) in id order, and tool_state.
template <typename Real>
Snapshot make_snapshot(const ParticleView<Real>& p, long long step, double time,
                       const ToolState& tools);

// Checks count, precision and fields (InputError naming what does not fit), writes the state into
// p with slot = id and loads tools; the caller takes step and time from the snapshot.
template <typename Real>
void load_snapshot(const Snapshot& s, const ParticleView<Real>& p, ToolState& tools);

// Whole-body figures; g is the grid geometry (pairs are counted on a grid built here from the
// positions). body_temperature stands in for min/max temperature when there is no temperature.
template <typename Real>
StepStats compute_stats(const ParticleView<Real>& p, const GridView<Real>& g,
                        const StepParams<Real>& sp, double body_temperature);

// Throws RunError "non-finite state at step S: particle ID, field F (...); likely cause: ...;
// remedy: ..." naming the lowest id with a non-finite position, velocity or temperature, the
// first such field, the limit closest to the step's dt and what to change.
template <typename Real>
void check_finite(const ParticleView<Real>& p, long long step, double dt,
                  const SimulationSetup& setup, double rho0);

}  // namespace gs
