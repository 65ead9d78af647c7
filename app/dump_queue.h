// Writes dump frames on a thread of their own, so that a step pays only for its snapshot (the
// state's copy to the host) and not for HDF5, the fsync and the sidecar: on the GPU machine those
// took a 3 ms step's worth of time and more per frame (docs/performance.md, "Live in real time").
// Frames reach the file in the order queued, complete or not at all, as DumpWriter writes them.
// libhdf5 is not thread-safe: between construction and close() only the writer thread touches
// the file.
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "core/snapshot.h"
#include "io/dump_hdf5.h"

namespace gs::app {

class DumpQueue {
 public:
  explicit DumpQueue(DumpWriter writer);
  ~DumpQueue();  // writes what is queued and closes the file; a failure then goes unreported
  DumpQueue(const DumpQueue&) = delete;
  DumpQueue& operator=(const DumpQueue&) = delete;

  // Queues the snapshot as the dump's next frame; blocks while an earlier frame waits for the
  // writer, so at most two snapshots are held. `first` runs on the writer thread before the
  // frame is written (the run loop waits there for the PNGs of earlier steps); what it throws
  // fails the frame. Rethrows an earlier frame's failure (RunError).
  void write(Snapshot snapshot, std::function<void()> first);
  // Waits until every queued frame is in the file; rethrows the first failure.
  void finish();
  // Writes what is queued and closes the file, throwing when closing fails (DumpWriter::close);
  // a failed frame is finish()'s to report.
  void close();
  int frames() const;  // complete frames in the file so far
  const std::string& path() const { return path_; }

 private:
  void work();
  void stop();

  const std::string path_;
  DumpWriter writer_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  struct Job {
    Snapshot snapshot;
    std::function<void()> first;
  };
  std::optional<Job> queued_;
  bool busy_ = false;  // the writer is writing a frame
  bool stopping_ = false;
  int frames_ = 0;
  std::string error_;
  std::thread thread_;  // last: starts once everything it reads is constructed
};

}  // namespace gs::app
