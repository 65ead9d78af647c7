// Hands a sweep's cases to whoever runs them: one after another in this process, or, under an MPI
// launcher (mpirun) in a build with GLASSSIM_MPI, over the ranks as a work queue: rank 0 gives the
// next case to whichever rank asks (slow cases hold up no one) and runs cases itself on a second
// thread, so that every rank works.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

namespace gs::sweep {

// Runs case i of n and returns its exit code (128 + signal: interrupted, hand out no more cases);
// never throws (a failed case is recorded in its folder).
using RunCase = std::function<int(std::size_t i)>;
// Called once, on the thread that runs this rank's cases, with the rank's number on its node (to
// choose its GPU) before its first case.
using StartWorker = std::function<void(int local_rank)>;

struct Dispatched {
  bool root = true;          // this process writes the tables (rank 0, or no MPI)
  std::vector<int> ran_by;   // on the root: the rank that ran each case, -1: not run
  bool interrupted = false;  // a case was interrupted: the rest were not handed out
  int ranks = 1;
};

// Whether this process was started by an MPI launcher with more than one rank (OMPI_COMM_WORLD_SIZE
// or PMI_SIZE above 1 in the environment).
bool launched_by_mpi();

// Every case in turn in this process; `run` must not throw.
Dispatched run_in_turn(std::size_t n, const RunCase& run, const StartWorker& start);

// Throws RunError when launched by MPI in a build without it (every rank would run every case).
Dispatched dispatch_cases(std::size_t n, const RunCase& run, const StartWorker& start);

}  // namespace gs::sweep
