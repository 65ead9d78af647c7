#include "io/dump_checks.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>

#include "core/error.h"
#include "io/dump_hdf5.h"
#include "io/input_file.h"

namespace gs {
namespace {

template <typename T>
std::string non_finite_at(const std::vector<T>& values, int components) {
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(static_cast<double>(values[i])))
      return std::to_string(static_cast<double>(values[i])) + " at particle " +
             std::to_string(i / static_cast<std::size_t>(components));
  return "";
}

// Reads the whole dump; the child's body.
void read_everything(const std::string& path) {
  const DumpReader dump(path);
  for (int frame = 0; frame < dump.contents().frames; ++frame) dump.frame(frame);
}

// Seconds a sound dump of `bytes` may take to read: generous, it only has to catch a hang.
int read_time_limit(const std::string& path) {
  struct stat info {};
  const double bytes = ::stat(path.c_str(), &info) == 0 ? static_cast<double>(info.st_size) : 0;
  return 30 + static_cast<int>(bytes / 20e6);
}

}  // namespace

std::string dump_file_problem(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return std::strerror(errno);
  struct stat info {};
  unsigned char head[9] = {};
  const bool regular = ::fstat(fd, &info) == 0 && S_ISREG(info.st_mode);
  const bool read_head = regular && ::pread(fd, head, sizeof head, 0) == sizeof head;
  ::close(fd);
  if (!regular) return "not a regular file (allowed: an HDF5 dump written by glasssim run)";
  static constexpr unsigned char kSignature[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1A, '\n'};
  if (!read_head || std::memcmp(head, kSignature, sizeof kSignature) != 0)
    return "not an HDF5 file";
  if (head[8] > 3)
    return "damaged: superblock version " + std::to_string(head[8]) + " (allowed: 0..3)";
  return "";
}

std::string read_frame_problem(const Snapshot& s) {
  if (s.step < 0) return "step " + std::to_string(s.step) + " is negative (allowed: >= 0)";
  if (!std::isfinite(s.time) || s.time < 0)
    return "time " + std::to_string(s.time) + " is not a finite number >= 0 (allowed: >= 0 s)";
  const SnapshotField* position = s.find("position");
  if (position == nullptr || position->components != 3 || !position->u32.empty())
    return "no 'position' dataset of (n x 3) float32 or float64 (allowed: a frame glasssim wrote)";
  return "";
}

std::string restart_problem(const Snapshot& s) {
  for (const SnapshotField& f : s.fields) {
    if (!f.restart) continue;
    const std::string bad =
        f.f32.empty() ? non_finite_at(f.f64, f.components) : non_finite_at(f.f32, f.components);
    if (!bad.empty())
      return std::string("restart field '") + excerpt(f.name) + "' holds " + bad +
             " (allowed: finite numbers)";
  }
  const std::string bad_tool = non_finite_at(s.tool_state, 1);
  if (!bad_tool.empty())
    return "tool_state holds " + bad_tool.substr(0, bad_tool.find(" at ")) +
           " (allowed: finite numbers)";
  return "";
}

namespace {

// Coordinates as they are stored (9 significant digits tell floats apart).
std::string coordinate(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", v);
  return text;
}

template <typename T>
std::string outside_at(const std::vector<T>& x, const Vec3d& lo, const Vec3d& hi) {
  const double low[3] = {lo.x, lo.y, lo.z}, high[3] = {hi.x, hi.y, hi.z};
  std::string first;
  long long outside = 0;
  for (std::size_t i = 0; i + 2 < x.size(); i += 3) {
    bool out = false;
    for (int c = 0; c < 3; ++c) {
      const T v = x[i + c];
      const bool below = v<static_cast<T>(low[c]), above = v> static_cast<T>(high[c]);
      if (!below && !above) continue;
      out = true;
      if (!first.empty()) continue;
      const std::string axis = c == 0 ? "x" : c == 1 ? "y" : "z";
      first = "particle " + std::to_string(i / 3) + ": position " + axis + " = " + coordinate(v) +
              " m is outside physics.domain (" + axis + " = " + coordinate(low[c]) + ".." +
              coordinate(high[c]) + " m; the " + (below ? "smallest " : "largest ") + axis +
              " that works is " + coordinate(below ? low[c] : high[c]) + " m)";
    }
    outside += out ? 1 : 0;
  }
  if (first.empty()) return "";
  return first + "; " + std::to_string(outside) +
         " particle(s) outside in all (allowed: every particle inside the box; move them in)";
}

}  // namespace

std::string outside_domain_problem(const Snapshot& s, const Vec3d& lo, const Vec3d& hi) {
  const SnapshotField* position = s.find("position");
  if (position == nullptr) return "";
  return position->f32.empty() ? outside_at(position->f64, lo, hi)
                               : outside_at(position->f32, lo, hi);
}

void check_dump_in_child(const std::string& path, int limit_s) {
  // What can be checked before libhdf5 sees the file needs no child.
  const std::string problem = dump_file_problem(path);
  if (!problem.empty()) throw InputError("cannot read dump '" + path + "': " + problem);
  int channel[2];
  if (::pipe(channel) != 0)
    throw RunError("cannot check dump '" + path + "': pipe: " + std::strerror(errno));
  const pid_t child = ::fork();
  if (child < 0) {
    ::close(channel[0]);
    ::close(channel[1]);
    throw RunError("cannot check dump '" + path + "': fork: " + std::strerror(errno));
  }
  if (child == 0) {
    ::close(channel[0]);
    int code = 0;
    std::string message;
    try {
      read_everything(path);
    } catch (const InputError& e) {
      message = e.what();
      code = 2;
    } catch (const std::exception& e) {
      message = e.what();  // std::bad_alloc from a damaged size, say
      code = 3;
    }
    for (std::size_t sent = 0; sent < message.size();) {
      const ssize_t n = ::write(channel[1], message.data() + sent, message.size() - sent);
      if (n <= 0) break;
      sent += static_cast<std::size_t>(n);
    }
    ::_exit(code);  // no atexit handlers, no flushing of the parent's stdio buffers
  }
  ::close(channel[1]);
  if (limit_s <= 0) limit_s = read_time_limit(path);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(limit_s);
  std::string message;
  bool timed_out = false;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    pollfd readable{channel[0], POLLIN, 0};
    const int ready = ::poll(&readable, 1, static_cast<int>(std::max<long long>(0, left.count())));
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) {
      timed_out = true;
      ::kill(child, SIGKILL);
      break;
    }
    char buffer[4096];
    const ssize_t n = ::read(channel[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    message.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(channel[0]);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  const std::string context = "cannot read dump '" + path + "': ";
  if (timed_out)
    throw InputError(context + "reading it did not finish within " + std::to_string(limit_s) +
                     " s; the file is damaged");
  if (WIFSIGNALED(status))
    throw InputError(context + "the file is damaged: libhdf5 crashed reading it (" +
                     strsignal(WTERMSIG(status)) + ")");
  if (WIFEXITED(status) && WEXITSTATUS(status) == 2) throw InputError(message);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 3)
    throw InputError(context + "the file is damaged: " + message);
  if (WIFEXITED(status) && WEXITSTATUS(status) != 0)
    throw InputError(context + "the file is damaged: reading it failed (exit code " +
                     std::to_string(WEXITSTATUS(status)) + ")");
}

}  // namespace gs
