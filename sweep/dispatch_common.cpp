// What both dispatches share.
#include <atomic>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <thread>

#include "sweep/dispatch.h"

namespace gs::sweep {

bool launched_by_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    const char* size = std::getenv(name);
    if (size && std::atoi(size) > 1) return true;
  }
  return false;
}

Dispatched run_in_process(std::size_t n, int jobs, const RunCase& run, const StartWorker& start) {
  Dispatched d;
  d.ran_by.assign(n, -1);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex failure_mutex;
  std::exception_ptr failure;
  auto slot = [&] {
    try {
      start(0);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(failure_mutex);
      failure = std::current_exception();
      stop = true;
      return;
    }
    while (!stop) {
      const std::size_t i = next++;
      if (i >= n) return;
      d.ran_by[i] = 0;
      if (run(i) >= 128) stop = true;
    }
  };
  if (jobs <= 1) {
    slot();
  } else {
    std::vector<std::thread> slots;
    for (int j = 0; j < jobs; ++j) slots.emplace_back(slot);
    for (std::thread& t : slots) t.join();
  }
  if (failure) std::rethrow_exception(failure);
  d.interrupted = stop;
  return d;
}

}  // namespace gs::sweep
