#include "io/run_report.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <utility>

#include "io/atomic_file.h"

namespace gs {

namespace {

// A minimal JSON emitter: objects and arrays nest through begin/end, and every value is preceded
// by the separator and indentation its position needs.
class JsonWriter {
 public:
  std::string take() { return std::move(out_) + "\n"; }

  void begin_object(const char* key = nullptr) { open(key, '{'); }
  void end_object() { close('}'); }
  void begin_array(const char* key = nullptr) { open(key, '['); }
  void end_array() { close(']'); }

  void value(const char* key, const std::string& text) {
    start(key);
    string(text);
  }
  void value(const char* key, double number) {
    start(key);
    if (!std::isfinite(number)) {
      out_ += "null";
      return;
    }
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof(buffer), number);
    out_.append(buffer, result.ptr);
  }
  void value(const char* key, long long number) {
    start(key);
    out_ += std::to_string(number);
  }
  void value(const char* key, int number) { value(key, static_cast<long long>(number)); }

 private:
  void open(const char* key, char bracket) {
    start(key);
    out_ += bracket;
    first_.push_back(true);
  }
  void close(char bracket) {
    const bool empty = first_.back();
    first_.pop_back();
    if (!empty) newline();
    out_ += bracket;
  }
  void start(const char* key) {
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
  void newline() {
    out_ += '\n';
    out_.append(2 * first_.size(), ' ');
  }
  void string(const std::string& text) {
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

  std::string out_;
  std::vector<bool> first_;  // per open container: no member written yet
};

}  // namespace

std::string run_report_json(const RunReport& report) {
  JsonWriter json;
  json.begin_object();
  json.value("scenario", report.scenario);
  json.value("backend", report.backend);
  json.value("command_line", report.command_line);
  json.value("status", report.status);
  json.value("particles", report.particles);
  json.value("steps", report.steps);
  json.value("total_steps", report.total_steps);
  json.value("simulated_time_s", report.simulated_time_s);
  json.value("wall_time_s", report.wall_time_s);
  json.value("steps_per_s", report.steps_per_s);
  json.value("particle_steps_per_s", report.particle_steps_per_s);
  json.begin_array("warnings");
  for (const auto& warning : report.warnings) json.value(nullptr, warning);
  json.end_array();
  json.value("min_temperature_degC", report.min_temperature);
  json.value("max_temperature_degC", report.max_temperature);
  json.value("min_viscosity_Pa_s", report.min_viscosity);
  json.value("max_viscosity_Pa_s", report.max_viscosity);
  json.value("kinetic_energy_J", report.kinetic_energy);
  if (report.viscosity_solves > 0) {
    json.begin_object("implicit_viscosity");
    json.value("solves", report.viscosity_solves);
    json.value("iterations_per_step_mean", report.viscosity_iterations_mean);
    json.value("iterations_per_step_max", report.viscosity_iterations_max);
    json.value("final_residual", report.viscosity_residual);
    json.value("final_residual_max", report.viscosity_residual_max);
    json.value("unconverged", report.viscosity_unconverged);
    json.end_object();
  }
  json.begin_array("pass_seconds");
  for (const auto& [name, seconds] : report.pass_seconds) {
    json.begin_object();
    json.value("name", name);
    json.value("seconds", seconds);
    json.end_object();
  }
  json.end_array();
  json.begin_object("outputs");
  json.value("dump_path", report.dump_path);
  json.value("dump_frames", report.dump_frames);
  json.value("png_frames", report.frames_written);
  json.end_object();
  json.end_object();
  return json.take();
}

void write_run_report(const std::string& path, const RunReport& report) {
  write_file_atomically(path, run_report_json(report));
}

}  // namespace gs
