// Hands a sweep's cases to whoever runs them: in this process, `jobs` at a time (one thread per
// running case, each taking the next case when its last one ends), or, under an MPI launcher
// (mpirun) in a build with GLASSSIM_MPI, over the ranks as a work queue: rank 0 gives the next case
// to whichever rank has a free slot (slow cases hold up no one) and runs cases itself on further
// threads, so that every rank works, each `jobs` cases at a time.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

namespace gs::sweep {

// Runs case i of n and returns its exit code (128 + signal: interrupted, hand out no more cases);
// never throws (a failed case is recorded in its folder). With jobs > 1 it is called from several
// threads at once.
using RunCase = std::function<int(std::size_t i)>;
// Called on each thread that runs this rank's cases, before its first case, with the rank's number
// on its node (to choose its GPU).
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

// Every case in this process, `jobs` (>= 1) at a time, in case order as slots free up; `run` must
// not throw.
Dispatched run_in_process(std::size_t n, int jobs, const RunCase& run, const StartWorker& start);

// Throws RunError when launched by MPI in a build without it (every rank would run every case).
Dispatched dispatch_cases(std::size_t n, int jobs, const RunCase& run, const StartWorker& start);

}  // namespace gs::sweep
