#include "io/json_writer.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace gs {

void JsonWriter::value(const char* key, const std::string& text) {
  start(key);
  string(text);
}

void JsonWriter::value(const char* key, double number) {
  start(key);
  if (!std::isfinite(number)) {
    out_ += "null";
    return;
  }
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), number);
  out_.append(buffer, result.ptr);
}

void JsonWriter::value(const char* key, long long number) {
  start(key);
  out_ += std::to_string(number);
}

void JsonWriter::value(const char* key, bool flag) {
  start(key);
  out_ += flag ? "true" : "false";
}

void JsonWriter::open(const char* key, char bracket) {
  start(key);
  out_ += bracket;
  first_.push_back(true);
}

void JsonWriter::close(char bracket) {
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty) newline();
  out_ += bracket;
}

void JsonWriter::start(const char* key) {
  if (!first_.empty()) {
    if (!first_.back()) out_ += ',';
    first_.back() = false;
    newline();
  }
  if (key) {
    string(key);
    out_ += ": ";
  }
}

void JsonWriter::newline() {
  out_ += '\n';
  out_.append(2 * first_.size(), ' ');
}

void JsonWriter::string(const std::string& text) {
  out_ += '"';
  for (const char c : text) {
    switch (c) {
      case '"':
        out_ += "\\\"";
        break;
      case '\\':
        out_ += "\\\\";
        break;
      case '\b':
        out_ += "\\b";
        break;
      case '\f':
        out_ += "\\f";
        break;
      case '\n':
        out_ += "\\n";
        break;
      case '\r':
        out_ += "\\r";
        break;
      case '\t':
        out_ += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char escaped[8];
          std::snprintf(escaped, sizeof(escaped), "\\u%04x", static_cast<unsigned char>(c));
          out_ += escaped;
        } else {
          out_ += c;  // UTF-8 bytes pass through unchanged
        }
    }
  }
  out_ += '"';
}

}  // namespace gs
