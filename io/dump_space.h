// Disk space for a dump frame, taken before HDF5 writes any of it: a write that fails inside HDF5
// part-way through a flush can leave a file no reader can open, one refused up front cannot.
#pragma once

#include <hdf5.h>

#include <cstddef>
#include <string>

#include "core/snapshot.h"

namespace gs {

// Bytes to reserve for writing `s` as a frame: twice its data plus room for the metadata.
std::size_t frame_reserve_bytes(const Snapshot& s);

// Allocates frame_reserve_bytes(s) beyond the end of `file` (fallocate, so later writes there
// cannot fail for want of space). Returns "" or the reason ("no space left for the next frame:
// No space left on device"). Filesystems without fallocate reserve nothing and return "".
std::string reserve_frame_space(hid_t file, const Snapshot& s);

// Closes `file` (at `path`) and cuts off what is left of the reserve beyond its data (HDF5 does
// not, as it never wrote there). Returns H5Fclose's status.
herr_t close_releasing_reserve(hid_t file, const std::string& path);

}  // namespace gs
