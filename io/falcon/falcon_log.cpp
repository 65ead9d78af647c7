#include "io/falcon/falcon_log.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <sstream>

#include "core/error.h"
#include "io/falcon/falcon_kinematics_stamper1997.h"
#include "io/input_file.h"

namespace gs::falcon {
namespace {

constexpr int kMaxReportedErrors = 20;

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = line.find(sep, start);
    fields.push_back(
        line.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) return fields;
    start = end + 1;
  }
}

bool parse_double(const std::string& s, double* value) {
  const char* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, *value);
  return ec == std::errc() && ptr == end && std::isfinite(*value);
}

bool parse_int(const std::string& s, int* value) {
  const char* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, *value);
  return ec == std::errc() && ptr == end;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

class Problems {
 public:
  explicit Problems(std::string name) : name_(std::move(name)) {}
  void add(int line, const std::string& what) {
    ++count_;
    if (count_ <= kMaxReportedErrors)
      text_ += name_ + ":" + std::to_string(line) + ": " + what + "\n";
  }
  int count() const { return count_; }
  void throw_if_any() const {
    if (count_ == 0) return;
    std::string text = text_;
    if (count_ > kMaxReportedErrors)
      text += name_ + ": " + std::to_string(count_ - kMaxReportedErrors) + " more problems\n";
    text.pop_back();
    throw InputError(text);
  }

 private:
  std::string name_;
  std::string text_;
  int count_ = 0;
};

// Checks one data line; on success fills `sample`.
bool parse_sample(const std::vector<std::string>& f, bool has_force, int line, Problems& problems,
                  FalconSample* sample) {
  const std::size_t want = has_force ? 9 : 6;
  if (f.size() != want) {
    problems.add(line, "expected " + std::to_string(want) + " comma-separated fields, found " +
                           std::to_string(f.size()) +
                           " (allowed: " + (has_force ? kLogColumnsWithForce : kLogColumns) + ")");
    return false;
  }
  static const char* const kNames[] = {"time", "x", "y", "z", "buttons", "mode", "fx", "fy", "fz"};
  bool ok = true;
  double v[9] = {};
  for (std::size_t i = 0; i < want; ++i) {
    if (i == 4 || i == 5) continue;
    if (!parse_double(f[i], &v[i])) {
      problems.add(line, std::string(kNames[i]) + " '" + f[i] +
                             "' is not a number (allowed: a finite decimal number)");
      ok = false;
    }
  }
  int buttons = 0;
  if (!parse_int(f[4], &buttons) || buttons < 0 || buttons > 15) {
    problems.add(line, "buttons '" + f[4] + "' is not a button mask (allowed: integer 0..15)");
    ok = false;
  }
  FalconMode mode = FalconMode::kPull;
  if (f[5] == "heat") {
    mode = FalconMode::kHeat;
  } else if (f[5] != "pull") {
    problems.add(line, "mode '" + f[5] + "' is not a mode (allowed: pull, heat)");
    ok = false;
  }
  if (!ok) return false;
  if (v[0] < 0) {
    problems.add(line, "time " + num(v[0]) + " is negative (allowed: >= 0 s)");
    return false;
  }
  const Workspace box;
  const Vec3d p = {v[1], v[2], v[3]};
  if (!box.contains(p)) {
    problems.add(line, "position (" + num(p.x) + ", " + num(p.y) + ", " + num(p.z) +
                           ") m is outside the device workspace (allowed: x " + num(box.min.x) +
                           ".." + num(box.max.x) + ", y " + num(box.min.y) + ".." + num(box.max.y) +
                           ", z " + num(box.min.z) + ".." + num(box.max.z) + ")");
    return false;
  }
  for (std::size_t i = 6; i < want; ++i)
    if (std::abs(v[i]) > kMaxDeviceForce) {
      problems.add(line, std::string(kNames[i]) + " " + num(v[i]) +
                             " N is beyond the device's force (allowed: -" + num(kMaxDeviceForce) +
                             ".." + num(kMaxDeviceForce) + " N)");
      return false;
    }
  sample->time = v[0];
  sample->position = p;
  sample->buttons = static_cast<std::uint8_t>(buttons);
  sample->mode = mode;
  sample->force = {v[6], v[7], v[8]};
  return true;
}

}  // namespace

FalconLog parse_falcon_log(const std::string& text, const std::string& display_name) {
  FalconLog log;
  log.path = display_name;
  Problems problems(display_name);
  std::istringstream in(text);
  std::string line;
  int number = 0;
  bool have_version = false, have_columns = false, previous_valid = false;
  double previous_time = 0;
  int previous_line = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!have_version) {
      if (line == "# glasssim-falcon-log 1") {
        problems.add(number,
                     "a version 1 log, whose device frame had z up and its origin at "
                     "0.1125 m (allowed: '" +
                         std::string(kLogVersionLine) +
                         "', libnifalcon's frame: y up, z toward the user, origin "
                         "0.150 m; record or generate the session again)");
        problems.throw_if_any();
      }
      if (line != kLogVersionLine) {
        problems.add(number, "first line '" + line + "' is not the log version (allowed: '" +
                                 kLogVersionLine + "')");
        problems.throw_if_any();
      }
      have_version = true;
      continue;
    }
    if (!line.empty() && line[0] == '#') continue;
    if (!have_columns) {
      if (line == kLogColumnsWithForce) {
        log.has_force = true;
      } else if (line != kLogColumns) {
        problems.add(number, "column header '" + line + "' is not known (allowed: '" + kLogColumns +
                                 "' or '" + kLogColumnsWithForce + "')");
        problems.throw_if_any();
      }
      have_columns = true;
      continue;
    }
    if (line.empty()) {
      problems.add(number, "empty line (allowed: a sample line or a '#' comment)");
      continue;
    }
    FalconSample sample;
    // A bad line does not reset the time check: later lines are compared with the last good one.
    if (!parse_sample(split(line, ','), log.has_force, number, problems, &sample)) continue;
    if (previous_valid && sample.time <= previous_time) {
      problems.add(number, "time " + num(sample.time) + " s does not increase (allowed: > " +
                               num(previous_time) + " s, the time on line " +
                               std::to_string(previous_line) + ")");
    }
    previous_valid = true;
    previous_time = sample.time;
    previous_line = number;
    log.samples.push_back(sample);
  }
  if (!have_version)
    problems.add(1,
                 std::string("the log is empty (allowed: starts with '") + kLogVersionLine + "')");
  else if ((!have_columns || log.samples.empty()) && problems.count() == 0)
    problems.add(number, "the log has no samples (allowed: at least one sample line)");
  problems.throw_if_any();
  return log;
}

FalconLog read_falcon_log(const std::string& path) {
  std::string text;
  const std::string reason = read_input_file(path, kMaxFalconLogBytes, text);
  if (!reason.empty()) throw InputError(path + ": cannot open the Falcon log: " + reason);
  return parse_falcon_log(text, path);
}

std::string format_sample(const FalconSample& s, bool with_force) {
  char buf[256];
  int n = std::snprintf(buf, sizeof buf, "%.9f,%.9f,%.9f,%.9f,%d,%s", s.time, s.position.x,
                        s.position.y, s.position.z, s.buttons,
                        s.mode == FalconMode::kHeat ? "heat" : "pull");
  if (with_force)
    std::snprintf(buf + n, sizeof buf - n, ",%.6f,%.6f,%.6f", s.force.x, s.force.y, s.force.z);
  return buf;
}

FalconLogWriter::FalconLogWriter(const std::string& path, bool with_force)
    : path_(path), with_force_(with_force) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw RunError(path + ": cannot write the Falcon log: " + std::strerror(errno));
  put(kLogVersionLine);
  put(with_force ? kLogColumnsWithForce : kLogColumns);
}

FalconLogWriter::~FalconLogWriter() {
  if (file_) std::fclose(file_);
}

void FalconLogWriter::write(const FalconSample& sample) {
  put(format_sample(sample, with_force_));
}

void FalconLogWriter::put(const std::string& line) {
  if (std::fputs(line.c_str(), file_) < 0 || std::fputc('\n', file_) == EOF ||
      std::fflush(file_) != 0)
    throw RunError(path_ + ": cannot write the Falcon log: " + std::strerror(errno));
}

}  // namespace gs::falcon
