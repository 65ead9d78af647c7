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

// `name` + `extension` ("run" + ".h5"). Throws InputError naming the problem when
// file_name_problem(name) is not empty.
std::string output_file_name(const std::string& name, const std::string& extension);

}  // namespace gs
