// HDF5 particle dumps: one file per run, one group per frame (/frames/000000, ...), each field of
// the snapshot a dataset in its working precision, so a resumed run continues bit for bit. The
// layout is documented in docs/dump-format.md. Every frame is flushed when written and counted only
// once it is complete, so a killed run keeps every finished frame. An XDMF sidecar (xdmf.h) is
// rewritten after each frame.
#pragma once

#include <hdf5.h>

#include <string>
#include <vector>

#include "core/snapshot.h"
#include "io/xdmf.h"

namespace gs {

class DumpWriter {
 public:
  // Creates `path` (replacing an older file only once the new one has its header). Throws RunError
  // naming the path and the HDF5 or OS reason when it cannot. The scenario text and the glasssim
  // version are stored as root attributes.
  DumpWriter(const std::string& path, const std::string& scenario_yaml, const std::string& version);
  // Opens an existing dump to continue it (--resume): later frames follow the first `keep_frames`
  // complete ones (-1 = all of them); frames after those, and any incomplete one a killed run left,
  // are removed. Throws InputError when `path` is not a dump or has fewer frames than asked to
  // keep.
  static DumpWriter append(const std::string& path, int keep_frames = -1);

  DumpWriter(DumpWriter&& other) noexcept;
  DumpWriter& operator=(DumpWriter&& other) noexcept;
  DumpWriter(const DumpWriter&) = delete;
  DumpWriter& operator=(const DumpWriter&) = delete;
  ~DumpWriter();

  // Writes the snapshot as the next frame, marks it complete, flushes the file and rewrites the
  // sidecar. Throws RunError for an inconsistent snapshot or a failed write.
  void write_frame(const Snapshot& snapshot);
  // Closes the file, reporting a failure (the destructor closes silently).
  void close();

  int frames() const { return static_cast<int>(frames_.size()); }
  const std::string& path() const { return path_; }

 private:
  DumpWriter(std::string path, hid_t file, std::vector<XdmfFrame> frames);

  std::string path_;
  hid_t file_ = H5I_INVALID_HID;
  bool broken_ = false;  // an HDF5 write failed: no more frames, and the file is never closed
  std::vector<XdmfFrame> frames_;  // complete frames, for the sidecar
};

struct DumpContents {
  std::string scenario_yaml;
  std::string version;  // glasssim version that wrote the file
  int frames = 0;       // complete frames
};

// A dump open for reading: opened, and its complete frames counted, once for all the frames then
// read (frames a running writer adds later are not seen; read_dump_info and read_dump_frame open
// the file afresh for each call).
class DumpReader {
 public:
  // Throws InputError naming the file when it is missing, not HDF5, not a glasssim dump or damaged.
  explicit DumpReader(const std::string& path);
  ~DumpReader();
  DumpReader(const DumpReader&) = delete;
  DumpReader& operator=(const DumpReader&) = delete;

  const DumpContents& contents() const { return contents_; }
  // Frame -1 is the last complete frame. Throws InputError naming the file and frame on any
  // problem.
  Snapshot frame(int frame) const;

 private:
  std::string path_;
  hid_t file_ = H5I_INVALID_HID;
  DumpContents contents_;
};

// DumpReader(path).contents().
DumpContents read_dump_info(const std::string& path);
// DumpReader(path).frame(frame).
Snapshot read_dump_frame(const std::string& path, int frame);

}  // namespace gs
