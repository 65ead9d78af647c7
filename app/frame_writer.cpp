#include "app/frame_writer.h"

#include <exception>

#include "core/error.h"
#include "io/png_file.h"

namespace gs::app {

FrameWriter::FrameWriter() : worker_([this] { work(); }) {}

FrameWriter::~FrameWriter() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  worker_.join();
}

void FrameWriter::write(std::string path, int width, int height, std::vector<std::uint8_t> rgba) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < kMaxQueued; });
  queue_.push_back({std::move(path), width, height, std::move(rgba)});
  changed_.notify_all();
}

void FrameWriter::finish() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.empty() && !busy_; });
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
    busy_ = true;
    changed_.notify_all();
    lock.unlock();
    std::string failure;
    try {
      write_png(job.path, job.width, job.height, job.rgba.data());
    } catch (const std::exception& e) {
      failure = e.what();
    }
    lock.lock();
    busy_ = false;
    if (failure.empty()) {
      ++written_;
    } else if (error_.empty()) {
      error_ = failure;
    }
    changed_.notify_all();
  }
}

}  // namespace gs::app
