// Encodes and writes PNG frames on a worker thread so the simulation does not wait for libpng.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace gs::app {

class FrameWriter {
 public:
  FrameWriter();
  ~FrameWriter();  // waits for queued frames
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  // Queues one frame; blocks while `kMaxQueued` frames wait, so memory stays bounded.
  void write(std::string path, int width, int height, std::vector<std::uint8_t> rgba);
  // Waits until every queued frame is on disk; rethrows the first write error as RunError.
  void finish();
  int written() const;

 private:
  struct Job {
    std::string path;
    int width, height;
    std::vector<std::uint8_t> rgba;
  };
  static constexpr std::size_t kMaxQueued = 4;
  void work();

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> queue_;
  bool busy_ = false, stopping_ = false;
  int written_ = 0;
  std::string error_;
  std::thread worker_;
};

}  // namespace gs::app
