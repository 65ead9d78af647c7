// OpenMP threads waiting at a barrier spin by default (libgomp: ~300,000 iterations before they
// sleep). On a machine busy with other work every barrier then waits for a descheduled thread
// while the others burn its core: the CPU backend fell from ~400 to 10 steps/s at 4096 particles.
// Passive waiting (sleep at once) costs little on an idle machine and keeps a busy one within a
// small factor of one thread (tools/bench-busy measures both).
#pragma once

namespace gs::app {

// Unless OMP_WAIT_POLICY is set, sets it to "passive" and re-executes this program with the same
// arguments: libgomp reads the variable once, when it loads, before main runs. Returns only when
// the variable was already set or the re-execution failed (then the process runs as it was).
void ensure_openmp_wait_policy(char** argv);

}  // namespace gs::app
