// Option checks whose messages say what is allowed in a few words (CLI11's NonNegativeNumber
// prints DBL_MAX in full, and a number beyond long long would be clamped before any check saw it).
#pragma once

#include <CLI/CLI.hpp>

#include <charconv>
#include <string>

namespace gs::app {

// A whole number in 0..max, checked on the text before CLI11 converts it.
inline CLI::Validator whole_number(long long max) {
  return CLI::Validator(
      [max](std::string& text) -> std::string {
        long long value = -1;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, value);
        if (ec == std::errc() && ptr == end && value >= 0 && value <= max) return "";
        const std::string shown = text.size() > 40 ? text.substr(0, 40) + "..." : text;
        return "'" + shown + "' is not a whole number in 0.." + std::to_string(max);
      },
      "0.." + std::to_string(max), "WholeNumber");
}

}  // namespace gs::app
