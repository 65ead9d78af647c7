// Reading what a user hands glasssim (scenarios, their bases, Falcon logs): regular files only and
// of bounded size, so that /dev/zero, a FIFO or a directory is refused instead of read forever; and
// quoting user text in messages as a bounded excerpt with control characters escaped.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace gs {

inline constexpr std::size_t kMaxScenarioBytes = std::size_t{1} << 20;     // a scenario or base
inline constexpr std::size_t kMaxFalconLogBytes = std::size_t{256} << 20;  // ~70 min at 1 kHz

// Reads the whole file into `text` and returns "", or returns why it cannot: the OS reason ("No
// such file or directory"), or what is wrong with an allowed clause ("it is a FIFO (named pipe)
// (allowed: a regular file ...)"): not a regular file (a directory, a FIFO, a device), larger than
// `max_bytes`, or UTF-16/UTF-32 or binary (a NUL byte) rather than UTF-8. Never blocks on a FIFO.
std::string read_input_file(const std::string& path, std::size_t max_bytes, std::string& text);

// Why `text` is not UTF-8 text ("UTF-16 (little-endian byte-order mark)", "a NUL byte at offset
// 3: ..."), or "".
std::string text_encoding_problem(std::string_view text);

// `text` for a message: control characters escaped (\r, \n, \t, \xNN), cut to about `max_chars`
// (never inside a UTF-8 sequence) with "... (N bytes)" appended when longer.
std::string excerpt(std::string_view text, std::size_t max_chars = 60);

// "1 MiB", "256 MiB", "512 KiB" or "N bytes".
std::string byte_size_text(std::size_t bytes);

}  // namespace gs
