#include "io/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace gs {
namespace {

const char* file_kind(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

}  // namespace

std::string byte_size_text(std::size_t bytes) {
  if (bytes >= (std::size_t{1} << 20) && bytes % (std::size_t{1} << 20) == 0)
    return std::to_string(bytes >> 20) + " MiB";
  if (bytes >= 1024 && bytes % 1024 == 0) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}

std::string read_input_file(const std::string& path, std::size_t max_bytes, std::string& text) {
  const std::string allowed =
      " (allowed: a regular file of at most " + byte_size_text(max_bytes) + " of UTF-8 text)";
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer.
  const Descriptor file(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
  if (file.get() < 0) return std::strerror(errno);
  struct stat info {};
  if (::fstat(file.get(), &info) != 0) return std::strerror(errno);
  if (!S_ISREG(info.st_mode)) return std::string("it is ") + file_kind(info.st_mode) + allowed;
  const auto size = static_cast<std::size_t>(info.st_size);
  if (size > max_bytes) return "it has " + std::to_string(size) + " bytes" + allowed;
  text.assign(size, '\0');
  std::size_t got = 0;
  char extra = 0;  // one byte past the size seen, to notice a file that grows while read
  while (true) {
    char* into = got < size ? text.data() + got : &extra;
    const ssize_t n = ::read(file.get(), into, got < size ? size - got : 1);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return std::strerror(errno);
    if (n == 0) break;
    if (got >= size) return "it grew past " + std::to_string(size) + " bytes while read" + allowed;
    got += static_cast<std::size_t>(n);
  }
  text.resize(got);
  const std::string encoding = text_encoding_problem(text);
  if (!encoding.empty()) return "it is " + encoding + allowed;
  return "";
}

std::string text_encoding_problem(std::string_view text) {
  auto starts = [&](std::string_view prefix) { return text.substr(0, prefix.size()) == prefix; };
  using namespace std::string_view_literals;
  if (starts("\xFF\xFE\0\0"sv)) return "UTF-32 (little-endian byte-order mark)";
  if (starts("\0\0\xFE\xFF"sv)) return "UTF-32 (big-endian byte-order mark)";
  if (starts("\xFF\xFE"sv)) return "UTF-16 (little-endian byte-order mark)";
  if (starts("\xFE\xFF"sv)) return "UTF-16 (big-endian byte-order mark)";
  const std::size_t nul = text.find('\0');
  if (nul == std::string_view::npos) return "";
  // ASCII text in UTF-16 without a byte-order mark has every other byte NUL.
  const bool utf16_like = text.size() >= 2 && (text[0] == '\0') != (text[1] == '\0');
  return std::string(utf16_like ? "UTF-16 or UTF-32 without a byte-order mark"
                                : "binary, not text") +
         " (a NUL byte at offset " + std::to_string(nul) + ")";
}

std::string excerpt(std::string_view text, std::size_t max_chars) {
  std::string out;
  std::size_t used = 0;
  for (; used < text.size(); ++used) {
    const auto c = static_cast<unsigned char>(text[used]);
    std::string piece;
    if (c == '\n') {
      piece = "\\n";
    } else if (c == '\r') {
      piece = "\\r";
    } else if (c == '\t') {
      piece = "\\t";
    } else if (c == '\\') {
      piece = "\\\\";
    } else if (c < 0x20 || c == 0x7F) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      piece = hex;
    } else {
      piece = std::string(1, static_cast<char>(c));
    }
    // Never cut inside a UTF-8 sequence (continuation bytes are 10xxxxxx).
    if (out.size() + piece.size() > max_chars && (c & 0xC0) != 0x80) break;
    out += piece;
  }
  if (used < text.size()) out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}

}  // namespace gs
