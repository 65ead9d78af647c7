// The dispatch of a build with MPI (GLASSSIM_MPI): a work queue on rank 0. Only each rank's main
// thread calls MPI (MPI_THREAD_FUNNELED); its cases run on `jobs` further threads.
#include <mpi.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "core/error.h"
#include "sweep/dispatch.h"

namespace gs::sweep {
namespace {

constexpr int kTag = 15;

void check(int code, const char* what) {
  if (code != MPI_SUCCESS) throw RunError(std::string("MPI: ") + what + " failed");
}

// Rank 0: answers each request (the highest exit code of the asker's cases since its last request,
// -1 when none ended) with the next case or -1 (no more: the asker asks no more); a test every few
// milliseconds rather than a blocking receive, which OpenMPI spins in, taking a core from the
// cases.
void serve(std::size_t n, int ranks, std::atomic<std::size_t>& next, std::atomic<bool>& stop,
           std::vector<int>& ran_by) {
  int working = ranks - 1;
  while (working > 0) {
    int last = 0;
    MPI_Request request;
    MPI_Status status;
    check(MPI_Irecv(&last, 1, MPI_INT, MPI_ANY_SOURCE, kTag, MPI_COMM_WORLD, &request), "Irecv");
    for (int done = 0; !done;) {
      check(MPI_Test(&request, &done, &status), "Test");
      if (!done) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (last >= 128) stop = true;
    const std::size_t i = stop ? n : next++;
    int reply = -1;
    if (i < n) {
      reply = static_cast<int>(i);
      ran_by[i] = status.MPI_SOURCE;
    } else {
      --working;
    }
    check(MPI_Send(&reply, 1, MPI_INT, status.MPI_SOURCE, kTag, MPI_COMM_WORLD), "Send");
  }
}

// Another rank: asks rank 0 for a case whenever one of its `jobs` slots is free, runs each case on
// a thread of its own, and stops asking at the first -1.
void work(const RunCase& run, const StartWorker& start, int local_rank, int jobs,
          bool& interrupted) {
  std::mutex mutex;
  std::exception_ptr failure;
  std::condition_variable ended;
  int running = 0, last = -1;
  std::vector<std::thread> threads;
  for (bool more = true; more || running > 0;) {
    std::unique_lock<std::mutex> lock(mutex);
    if (more && running < jobs) {
      const int report = last;
      last = -1;
      lock.unlock();
      check(MPI_Send(&report, 1, MPI_INT, 0, kTag, MPI_COMM_WORLD), "Send");
      int i = -1;
      check(MPI_Recv(&i, 1, MPI_INT, 0, kTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "Recv");
      if (i < 0) {
        more = false;
        continue;
      }
      lock.lock();
      ++running;
      threads.emplace_back([&, i] {
        int code = 128;  // a thread that cannot start takes no more cases
        try {
          start(local_rank);
          code = run(static_cast<std::size_t>(i));
        } catch (...) {
          const std::lock_guard<std::mutex> failed(mutex);
          failure = std::current_exception();
        }
        const std::lock_guard<std::mutex> done(mutex);
        last = std::max(last, code);
        interrupted = interrupted || code >= 128;
        --running;
        ended.notify_one();
      });
      continue;
    }
    const int before = running;
    ended.wait(lock, [&] { return running < before; });
  }
  for (std::thread& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace

Dispatched dispatch_cases(std::size_t n, int jobs, const RunCase& run, const StartWorker& start) {
  if (!launched_by_mpi()) return run_in_process(n, jobs, run, start);
  int provided = 0;
  check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "Init_thread");
  Dispatched d;
  int rank = 0;
  MPI_Comm node;
  int local_rank = 0;
  check(MPI_Comm_rank(MPI_COMM_WORLD, &rank), "Comm_rank");
  check(MPI_Comm_size(MPI_COMM_WORLD, &d.ranks), "Comm_size");
  check(MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank, MPI_INFO_NULL, &node),
        "Comm_split_type");
  check(MPI_Comm_rank(node, &local_rank), "Comm_rank");
  MPI_Comm_free(&node);
  d.root = rank == 0;
  if (d.root) {
    d.ran_by.assign(n, -1);
    std::atomic<std::size_t> next{0};
    std::atomic<bool> stop{false};
    std::mutex failure_mutex;
    std::exception_ptr failure, own_failure;
    auto own = [&] {
      try {
        start(local_rank);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        own_failure = std::current_exception();
        stop = true;
        return;
      }
      while (!stop) {
        const std::size_t i = next++;
        if (i >= n) break;
        d.ran_by[i] = 0;
        if (run(i) >= 128) stop = true;
      }
    };
    std::vector<std::thread> slots;
    for (int j = 0; j < jobs; ++j) slots.emplace_back(own);
    try {
      serve(n, d.ranks, next, stop, d.ran_by);
    } catch (...) {
      stop = true;
      failure = std::current_exception();
    }
    for (std::thread& t : slots) t.join();
    if (own_failure) std::rethrow_exception(own_failure);
    if (failure) std::rethrow_exception(failure);
    d.interrupted = stop;
  } else {
    work(run, start, local_rank, jobs, d.interrupted);
  }
  MPI_Finalize();
  return d;
}

}  // namespace gs::sweep
