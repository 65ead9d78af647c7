// The dispatch of a build without MPI: every case in this process, `jobs` at a
// time.
#include "core/error.h"
#include "sweep/dispatch.h"

namespace gs::sweep {

Dispatched dispatch_cases(std::size_t n, int jobs, const RunCase& run, const StartWorker& start) {
  if (launched_by_mpi())
    throw RunError(
        "started by an MPI launcher, but this glasssim was built without MPI: every rank would run "
        "every case (configure with GLASSSIM_MPI=ON, or run the sweep without mpirun)");
  return run_in_process(n, jobs, run, start);
}

}  // namespace gs::sweep
