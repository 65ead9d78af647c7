// The dispatch of a build without MPI: every case in turn, in this process.
#include "core/error.h"
#include "sweep/dispatch.h"

namespace gs::sweep {

Dispatched dispatch_cases(std::size_t n, const RunCase& run, const StartWorker& start) {
  if (launched_by_mpi())
    throw RunError(
        "started by an MPI launcher, but this glasssim was built without MPI: every rank would run "
        "every case (configure with GLASSSIM_MPI=ON, or run the sweep without mpirun)");
  return run_in_turn(n, run, start);
}

}  // namespace gs::sweep
