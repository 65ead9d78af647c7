// OpenMP threads waiting at a barrier spin by default (libgomp: ~300,000 iterations before they
// sleep). On a machine busy with other work every barrier then waits for a descheduled thread
// while the others burn its core: the CPU backend fell from ~400 to 10 steps/s at 4096 particles.
// Passive waiting with a short spin first (libgomp's GOMP_SPINCOUNT, 3,000 iterations, some
// microseconds) catches the next parallel pass of a small step without sleeping and still yields
// the core soon on a busy machine: on the 2-core machine it gave 1.18x passive's steps/s idle and
// 1.66x busy (tools/bench-busy), 1.30x on the implicit solve's small passes.
#pragma once

namespace gs::app {

// Unless OMP_WAIT_POLICY is set, sets it to "passive" (and GOMP_SPINCOUNT to 3000 unless that is
// set) and re-executes this program with the same arguments: libgomp reads the variables once,
// when it loads, before main runs. Returns only when OMP_WAIT_POLICY was already set or the
// re-execution failed (then the process runs as it was).
void ensure_openmp_wait_policy(char** argv);

}  // namespace gs::app
