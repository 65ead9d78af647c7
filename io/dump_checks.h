// Checks on dumps read back (--resume, render), beyond what HDF5 itself checks: a damaged or
// hostile dump is refused with InputError (exit 2) instead of crashing glasssim or a later step.
#pragma once

#include <string>

#include "core/snapshot.h"
#include "core/vec3.h"

namespace gs {

// What can be checked before libhdf5 sees the file: that it exists, is a regular file (not a
// directory or a FIFO, which would block), and starts with the HDF5 signature and a superblock
// version libhdf5 knows. Returns the problem ("No such file or directory", "not an HDF5 file"), or
// "".
std::string dump_file_problem(const std::string& path);

// Names what makes a frame read from a dump unusable, or returns "": a negative step, a time that
// is not a finite number >= 0, no (n x 3) float32 or float64 'position'. (A dump keeps any values
// of its fields, NaN included, bit for bit; restart_problem is the check for resuming.)
std::string read_frame_problem(const Snapshot& s);

// Names a non-finite value in a restart field or in tool_state, which a resumed run could not
// continue from, or returns "".
std::string restart_problem(const Snapshot& s);

// Names the lowest-id particle whose position lies outside the box [lo, hi] (physics.domain), the
// coordinate, the bound it passes (the largest, or smallest, value that would do) and how many lie
// outside, or returns "". The bounds are compared in the frame's precision, as the walls put them
// (core/domain_box.h), so a particle a wall holds is inside. A resumed run would otherwise put each
// such particle on the wall it is beyond, silently changing the state it was given.
std::string outside_domain_problem(const Snapshot& s, const Vec3d& lo, const Vec3d& hi);

// Reads every complete frame of the dump (read_dump_info, then read_dump_frame for each) in a
// forked child, so that a file damaged in a way that makes libhdf5 itself crash or hang costs the
// child, not this process. Throws InputError naming the file: the child's own error, or that
// reading it crashed (with the signal) or did not finish within `limit_s` seconds (0: 30 s plus
// 1 s per 20 MB).
void check_dump_in_child(const std::string& path, int limit_s = 0);

}  // namespace gs
