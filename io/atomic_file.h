// Outputs never appear half-written: each file is written under a temporary name in its own
// directory and renamed over the final name only once complete (rename is atomic on POSIX).
#pragma once

#include <cstdio>
#include <string>

namespace gs {

// Creates `directory` and its parents when missing. Throws RunError
// "cannot write output directory 'X': <strerror>" when it cannot be created or is not writable.
void ensure_output_directory(const std::string& directory);

// The directory a file path lives in ("." for a bare name).
std::string parent_directory(const std::string& path);

// The temporary sibling `path` is written under until it is complete: "<dir>/.<name>.<pid>.tmp".
std::string temporary_path(const std::string& path);

// Removes the temporaries (".<name>.<pid>.tmp") in `directory` that a process no longer running
// left, killed while writing; those of live processes stay. Failures to remove are ignored.
void remove_stale_temporaries(const std::string& directory);

// A file being written under its temporary name. commit() renames it to the final name; a file that
// is destroyed uncommitted (an error on the way) removes its temporary and leaves `path` untouched.
class AtomicFile {
 public:
  // Creates the directory as needed and opens the temporary for writing (RunError on failure).
  explicit AtomicFile(const std::string& path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::FILE* stream() { return stream_; }
  // Flushes to disk, closes and renames over `path`. Throws RunError naming the path and reason.
  void commit();

 private:
  std::string path_;
  std::string temporary_;
  std::FILE* stream_ = nullptr;
};

// Writes `contents` to `path` through an AtomicFile.
void write_file_atomically(const std::string& path, const std::string& contents);

}  // namespace gs
