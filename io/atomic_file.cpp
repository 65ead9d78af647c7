#include "io/atomic_file.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "core/error.h"

namespace gs {

namespace {

RunError directory_error(const std::string& directory, int error_number) {
  return RunError("cannot write output directory '" + directory +
                  "': " + std::strerror(error_number));
}

}  // namespace

void ensure_output_directory(const std::string& directory) {
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec) throw directory_error(directory, ec.value());
  if (!std::filesystem::is_directory(directory, ec)) throw directory_error(directory, ENOTDIR);
  if (::access(directory.c_str(), W_OK | X_OK) != 0) throw directory_error(directory, errno);
}

std::string parent_directory(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

std::string temporary_path(const std::string& path) {
  const std::filesystem::path p(path);
  // Appending to a named string rather than `"." + std::string&&`, which trips GCC 12's -Wrestrict.
  std::string name = ".";
  name += p.filename().string();
  name += '.';
  name += std::to_string(::getpid());
  name += ".tmp";
  return (p.parent_path() / name).string();
}

void remove_stale_temporaries(const std::string& directory) {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(directory, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() < 6 || name.front() != '.' || !name.ends_with(".tmp")) continue;
    const std::string head = name.substr(0, name.size() - 4);
    const std::size_t dot = head.rfind('.');
    if (dot == std::string::npos || dot + 1 == head.size()) continue;
    const std::string pid_text = head.substr(dot + 1);
    if (pid_text.find_first_not_of("0123456789") != std::string::npos || pid_text.size() > 9)
      continue;
    const pid_t pid = static_cast<pid_t>(std::stol(pid_text));
    if (pid <= 0 || (::kill(pid, 0) != 0 && errno == ESRCH))
      std::filesystem::remove(entry.path(), ec);
  }
}

AtomicFile::AtomicFile(const std::string& path) : path_(path), temporary_(temporary_path(path)) {
  const std::string directory = parent_directory(path);
  ensure_output_directory(directory);
  stream_ = std::fopen(temporary_.c_str(), "wb");
  if (!stream_) throw directory_error(directory, errno);
}

AtomicFile::~AtomicFile() {
  if (!stream_) return;
  std::fclose(stream_);
  std::remove(temporary_.c_str());
}

void AtomicFile::commit() {
  std::FILE* stream = stream_;
  stream_ = nullptr;
  // fsync before rename: otherwise a power cut can leave the new name pointing at empty data.
  const bool written = std::fflush(stream) == 0 && ::fsync(::fileno(stream)) == 0;
  const int write_errno = errno;
  const bool closed = std::fclose(stream) == 0;
  const int close_errno = errno;
  if (!written || !closed) {
    std::remove(temporary_.c_str());
    throw RunError("cannot write '" + path_ +
                   "': " + std::strerror(written ? close_errno : write_errno));
  }
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0) {
    const int rename_errno = errno;
    std::remove(temporary_.c_str());
    throw RunError("cannot write '" + path_ + "': rename from '" + temporary_ +
                   "' failed: " + std::strerror(rename_errno));
  }
}

void write_file_atomically(const std::string& path, const std::string& contents) {
  AtomicFile file(path);
  if (std::fwrite(contents.data(), 1, contents.size(), file.stream()) != contents.size())
    throw RunError("cannot write '" + path + "': " + std::strerror(errno));
  file.commit();
}

}  // namespace gs
