// A minimal JSON emitter for the reports glasssim writes (run report, compare, sweep): objects and
// arrays nest through begin/end, every value is preceded by the separator and indentation its
// position needs, keys keep the order they are written in, and non-finite numbers become null.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace gs {

class JsonWriter {
 public:
  std::string take() { return std::move(out_) + "\n"; }

  void begin_object(const char* key = nullptr) { open(key, '{'); }
  void end_object() { close('}'); }
  void begin_array(const char* key = nullptr) { open(key, '['); }
  void end_array() { close(']'); }

  void value(const char* key, const std::string& text);
  void value(const char* key, const char* text) { value(key, std::string(text)); }
  void value(const char* key, double number);
  void value(const char* key, long long number);
  void value(const char* key, int number) { value(key, static_cast<long long>(number)); }
  void value(const char* key, bool flag);

 private:
  void open(const char* key, char bracket);
  void close(char bracket);
  void start(const char* key);
  void newline();
  void string(const std::string& text);

  std::string out_;
  std::vector<bool> first_;  // per open container: no member written yet
};

}  // namespace gs
