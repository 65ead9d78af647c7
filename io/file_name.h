// The one way a name from input (the scenario's `name`) becomes a file name: it must stay inside
// the output directory, so no separators, no leading dot (hidden files, "." and ".."), no control
// characters and a bounded length.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace gs {

inline constexpr std::size_t kMaxFileNameStem = 100;  // bytes, leaving room for an extension

// Why `name` cannot be a file name in the output directory, with what is allowed; "" when it can.
std::string file_name_problem(std::string_view name);

// Why a scenario's outputs.directory could reach outside the working directory (absolute, or a
// '..' part), with what is allowed; "" when it cannot. A folder elsewhere is the user's to give,
// with --out, not a shared scenario's.
std::string output_directory_problem(std::string_view directory);

// `text` as a file name that file_name_problem accepts: every byte outside [A-Za-z0-9._=+-]
// becomes '_', a leading '.' becomes '_', and a name longer than kMaxFileNameStem keeps its first
// bytes and ends in '~' and 16 hex digits of a hash of the whole text (so long names stay
// distinct).
// "" stays "" (not a file name).
std::string sanitized_file_name(std::string_view text);

// `name` + `extension` ("run" + ".h5"). Throws InputError naming the problem when
// file_name_problem(name) is not empty.
std::string output_file_name(const std::string& name, const std::string& extension);

}  // namespace gs
