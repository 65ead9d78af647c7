#include "app/dump_queue.h"

#include <exception>
#include <utility>

#include "core/error.h"

namespace gs::app {

DumpQueue::DumpQueue(DumpWriter writer)
    : path_(writer.path()),
      writer_(std::move(writer)),
      frames_(writer_.frames()),
      thread_([this] { work(); }) {}

DumpQueue::~DumpQueue() {
  stop();
  try {
    writer_.close();
  } catch (const std::exception&) {
    // Only an unwinding run ends here without close(); its own error is the one reported.
  }
}

void DumpQueue::write(Snapshot snapshot, std::function<void()> first) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return !queued_ || !error_.empty(); });
  if (!error_.empty()) throw RunError(error_);
  queued_ = Job{std::move(snapshot), std::move(first)};
  changed_.notify_all();
}

void DumpQueue::finish() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return (!queued_ && !busy_) || !error_.empty(); });
  if (!error_.empty()) throw RunError(error_);
}

void DumpQueue::close() {
  stop();
  writer_.close();
}

int DumpQueue::frames() const {
  std::lock_guard lock(mutex_);
  return frames_;
}

void DumpQueue::stop() {
  {
    std::lock_guard lock(mutex_);
    if (stopping_) return;
    stopping_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void DumpQueue::work() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return queued_ || stopping_; });
    // After a failure the writer takes no more frames (DumpWriter refuses them too).
    if (!queued_ || !error_.empty()) return;
    const Job job = std::move(*queued_);
    queued_.reset();
    busy_ = true;
    changed_.notify_all();
    lock.unlock();
    std::string failure;
    try {
      if (job.first) job.first();
      writer_.write_frame(job.snapshot);
    } catch (const std::exception& e) {
      failure = e.what();
    }
    lock.lock();
    busy_ = false;
    if (failure.empty()) {
      ++frames_;
    } else {
      error_ = failure;
    }
    changed_.notify_all();
  }
}

}  // namespace gs::app
