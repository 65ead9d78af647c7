// XDMF 3 sidecar of a dump: a temporal collection of Polyvertex grids whose data items point into
// the .h5 file, so ParaView opens the whole series (File > Open > run.xdmf, Xdmf3 reader). Each
// topology lists its vertices 0..n-1 (xdmf_connectivity_dataset): without that item ParaView's
// Xdmf3 readers find no cells and meshio no topology.
#pragma once

#include <string>
#include <vector>

namespace gs {

enum class XdmfNumber { kFloat32, kFloat64, kUInt32 };

struct XdmfField {
  std::string name;    // dataset name in the frame group
  int components = 1;  // 1 (scalar) or 3 (vector)
  XdmfNumber number = XdmfNumber::kFloat32;
};

// One dump frame as the sidecar describes it. The field named "position" is the geometry.
struct XdmfFrame {
  std::string group;  // "/frames/000000"
  double time = 0;    // [s]
  int count = 0;      // particles
  std::vector<XdmfField> fields;
};

// The dump's dataset holding 0..count-1 (uint32), shared by every frame of `count` particles.
std::string xdmf_connectivity_dataset(int count);

// "run.h5" -> "run.xdmf", beside the dump.
std::string xdmf_path(const std::string& dump_path);

// The XML text; `h5_name` is the dump's file name as the sidecar refers to it (same directory).
std::string xdmf_document(const std::string& h5_name, const std::vector<XdmfFrame>& frames);

// Writes the sidecar of `dump_path` atomically, so a viewer never reads a half-written one.
void write_xdmf(const std::string& dump_path, const std::vector<XdmfFrame>& frames);

}  // namespace gs
