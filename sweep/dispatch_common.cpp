// What both dispatches share.
#include <cstdlib>

#include "sweep/dispatch.h"

namespace gs::sweep {

bool launched_by_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    const char* size = std::getenv(name);
    if (size && std::atoi(size) > 1) return true;
  }
  return false;
}

Dispatched run_in_turn(std::size_t n, const RunCase& run, const StartWorker& start) {
  Dispatched d;
  d.ran_by.assign(n, -1);
  start(0);
  for (std::size_t i = 0; i < n && !d.interrupted; ++i) {
    d.ran_by[i] = 0;
    d.interrupted = run(i) >= 128;
  }
  return d;
}

}  // namespace gs::sweep
