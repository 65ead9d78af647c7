// Encodes and writes PNG frames on worker threads so the simulation does not wait for libpng: a
// frame every step at 1,000 steps/s needs several encoders at once.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

namespace gs::app {

class FrameWriter {
 public:
  // workers = 0: one per hardware thread beyond the simulation's two, at least 1, at most 8.
  explicit FrameWriter(int workers = 0);
  ~FrameWriter();  // waits for queued frames
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  // Queues one frame; blocks while two frames per worker wait, so memory stays bounded.
  void write(std::string path, int width, int height, std::vector<std::uint8_t> rgba);
  // Waits until every queued frame is on disk; rethrows the first write error as RunError.
  void finish();
  // Frames queued so far; wait_done(queued()) waits for those and not for later ones.
  long long queued() const;
  // Waits until the first `count` frames queued are on disk, as finish() does for all of them;
  // any thread may wait.
  void wait_done(long long count) const;
  int written() const;
  int workers() const { return static_cast<int>(workers_.size()); }

 private:
  struct Job {
    long long number;  // in queueing order
    std::string path;
    int width, height;
    std::vector<std::uint8_t> rgba;
  };
  void work();

  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::deque<Job> queue_;
  long long queued_ = 0;
  std::set<long long> unfinished_;  // numbers of the frames queued or being encoded
  std::size_t max_queued_ = 2;
  int busy_ = 0;  // frames being encoded now
  bool stopping_ = false;
  int written_ = 0;
  std::string error_;
  std::vector<std::thread> workers_;
};

}  // namespace gs::app
