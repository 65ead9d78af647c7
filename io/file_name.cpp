#include "io/file_name.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>

#include "core/error.h"
#include "io/input_file.h"

namespace gs {

std::string file_name_problem(std::string_view name) {
  const std::string allowed = " (allowed: 1.." + std::to_string(kMaxFileNameStem) +
                              " bytes, no '/' or '\\', not starting with '.', no control "
                              "characters; it names the output files)";
  if (name.empty()) return "the name is empty" + allowed;
  if (name.size() > kMaxFileNameStem)
    return std::string("the name has ") + std::to_string(name.size()) + " bytes" + allowed;
  if (name.find_first_of("/\\") != std::string_view::npos)
    return std::string("'") + excerpt(name) + "' contains a path separator" + allowed;
  if (name.front() == '.') return std::string("'") + excerpt(name) + "' starts with '.'" + allowed;
  const bool control = std::any_of(name.begin(), name.end(), [](char c) {
    return static_cast<unsigned char>(c) < 0x20 || c == 0x7F;
  });
  if (control) return std::string("'") + excerpt(name) + "' contains a control character" + allowed;
  return "";
}

std::string output_directory_problem(std::string_view directory) {
  const std::string allowed =
      " (allowed: a folder below the working directory, without '..'; --out gives any other)";
  const std::filesystem::path path{std::string(directory)};
  if (path.is_absolute())
    return std::string("'") + excerpt(directory) + "' is an absolute path" + allowed;
  for (const std::filesystem::path& part : path)
    if (part == "..") return std::string("'") + excerpt(directory) + "' has a '..' part" + allowed;
  return "";
}

std::string sanitized_file_name(std::string_view text) {
  std::string name(text);
  for (char& c : name) {
    const bool plain = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                       c == '.' || c == '_' || c == '=' || c == '+' || c == '-';
    if (!plain) c = '_';
  }
  if (!name.empty() && name[0] == '.') name[0] = '_';
  if (name.size() <= kMaxFileNameStem) return name;
  std::uint64_t hash = 14695981039346656037ull;  // FNV-1a, 64 bits
  for (const char c : text) hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  char tail[18];
  std::snprintf(tail, sizeof tail, "~%016llx", static_cast<unsigned long long>(hash));
  return name.substr(0, kMaxFileNameStem - 17) + tail;
}

std::string output_file_name(const std::string& name, const std::string& extension) {
  const std::string problem = file_name_problem(name);
  if (!problem.empty()) throw InputError("name: " + problem);
  return name + extension;
}

}  // namespace gs
