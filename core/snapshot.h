// A host copy of the whole simulation state at one step: what a dump stores and what --resume
// restores. Fields keep the working precision, so a float run round-trips bit for bit.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/sim_spec.h"

namespace gs {

struct SnapshotField {
  std::string name;        // dataset name in the dump: "position", "temperature", ...
  std::string unit;        // "m", "m/s", "degC", "kg/m^3", "Pa", "Pa s", "1", ...
  int components = 1;      // 1 or 3 (xyz interleaved)
  bool restart = false;    // needed to resume (the rest is derived each step)
  std::vector<float> f32;  // exactly one of the three holds n * components values
  std::vector<double> f64;
  std::vector<std::uint32_t> u32;
};

struct Snapshot {
  long long step = 0;  // steps completed
  double time = 0;     // [s] simulated time
  Precision precision = Precision::kFloat;
  int count = 0;  // particles
  std::vector<SnapshotField> fields;
  std::vector<double> tool_state;  // tweezers pull state (start points, active flags), opaque
  // [m/s^2] the largest particle acceleration of the last step: the adaptive dt's body force limit
  // reads it (core/time_step.h), so a resumed run takes the same next dt
  double max_acceleration = 0;

  const SnapshotField* find(const std::string& name) const {
    for (const auto& f : fields)
      if (f.name == name) return &f;
    return nullptr;
  }
};

}  // namespace gs
