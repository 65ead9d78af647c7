#include "app/frame_writer.h"

#include <algorithm>
#include <exception>

#include "core/error.h"
#include "io/png_file.h"

namespace gs::app {

FrameWriter::FrameWriter(int workers) {
  if (workers <= 0)
    workers = std::clamp(static_cast<int>(std::thread::hardware_concurrency()) - 2, 1, 8);
  max_queued_ = 2 * static_cast<std::size_t>(workers);
  for (int w = 0; w < workers; ++w) workers_.emplace_back([this] { work(); });
}

FrameWriter::~FrameWriter() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  for (std::thread& worker : workers_) worker.join();
}

void FrameWriter::write(std::string path, int width, int height, std::vector<std::uint8_t> rgba) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < max_queued_; });
  unfinished_.insert(queued_);
  queue_.push_back({queued_++, std::move(path), width, height, std::move(rgba)});
  changed_.notify_all();
}

long long FrameWriter::queued() const {
  std::lock_guard lock(mutex_);
  return queued_;
}

void FrameWriter::wait_done(long long count) const {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return unfinished_.empty() || *unfinished_.begin() >= count; });
  if (!error_.empty()) throw RunError(error_);
}

void FrameWriter::finish() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.empty() && busy_ == 0; });
  if (!error_.empty()) throw RunError(error_);
}

int FrameWriter::written() const {
  std::lock_guard lock(mutex_);
  return written_;
}

void FrameWriter::work() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return !queue_.empty() || stopping_; });
    if (queue_.empty()) return;
    Job job = std::move(queue_.front());
    queue_.pop_front();
    ++busy_;
    changed_.notify_all();
    lock.unlock();
    std::string failure;
    try {
      write_png(job.path, job.width, job.height, job.rgba.data());
    } catch (const std::exception& e) {
      failure = e.what();
    }
    lock.lock();
    --busy_;
    unfinished_.erase(job.number);
    if (failure.empty()) {
      ++written_;
    } else if (error_.empty()) {
      error_ = failure;
    }
    changed_.notify_all();
  }
}

}  // namespace gs::app
