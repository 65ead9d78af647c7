// Recorded Falcon sessions (docs/falcon-log.md): a CSV that `glasssim live --record` writes and
// `glasssim replay` reads. Positions are in the device frame (falcon_kinematics_stamper1997.h).
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "core/vec3.h"

namespace gs::falcon {

// Version 2: libnifalcon's device frame (y up, z toward the user, origin 0.150 m). Version 1 had
// z up and its origin at 0.1125 m; its logs are refused with a word on why.
inline constexpr const char* kLogVersionLine = "# glasssim-falcon-log 2";
inline constexpr const char* kLogColumns = "time,x,y,z,buttons,mode";
inline constexpr const char* kLogColumnsWithForce = "time,x,y,z,buttons,mode,fx,fy,fz";
inline constexpr double kMaxDeviceForce = 9.0;  // [N] per axis; the Falcon peaks near 9 N (2 lbf)

enum class FalconMode { kPull, kHeat };

struct FalconSample {
  double time = 0;           // [s] since the session started
  Vec3d position;            // [m] device frame
  std::uint8_t buttons = 0;  // grip buttons, bits 0..3
  FalconMode mode = FalconMode::kPull;
  Vec3d force;  // [N] device frame, sent to the device (zero when not recorded)
};

struct FalconLog {
  std::string path;
  bool has_force = false;             // the fx fy fz columns are present
  std::vector<FalconSample> samples;  // strictly increasing time, at least one
};

// Reads and validates the whole log. Throws InputError listing every bad line, one per line, as
// "FILE:LINE: what (allowed: ...)".
FalconLog read_falcon_log(const std::string& path);
FalconLog parse_falcon_log(const std::string& text, const std::string& display_name);

// Writes a log one line per sample, flushed at once, so that a kill or an unplug loses at most the
// line being written. Throws RunError when the file cannot be written.
class FalconLogWriter {
 public:
  FalconLogWriter(const std::string& path, bool with_force);
  ~FalconLogWriter();
  FalconLogWriter(const FalconLogWriter&) = delete;
  FalconLogWriter& operator=(const FalconLogWriter&) = delete;

  void write(const FalconSample& sample);
  const std::string& path() const { return path_; }

 private:
  void put(const std::string& line);

  std::string path_;
  bool with_force_;
  std::FILE* file_ = nullptr;
};

std::string format_sample(const FalconSample& sample, bool with_force);

}  // namespace gs::falcon
