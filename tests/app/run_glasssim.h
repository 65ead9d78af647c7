// Runs the glasssim executable in tests and captures its exit code and output.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace gs::test {

struct Result {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// `launcher` goes before the executable ("mpirun -n 2 ").
inline Result run_glasssim_with(const std::string& launcher, const std::string& args) {
  const std::string command = launcher + std::string(GS_GLASSSIM_EXE) + " " + args + " 2>&1";
  Result result;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer;
  std::size_t got;
  while ((got = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    result.output.append(buffer.data(), got);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

inline Result run_glasssim(const std::string& args) {
  return run_glasssim_with("", args);
}

// A fresh, empty directory for one test's outputs.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("glasssim-test-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string write_file(const std::filesystem::path& path, const std::string& text) {
  FILE* f = std::fopen(path.c_str(), "w");
  std::fwrite(text.data(), 1, text.size(), f);
  std::fclose(f);
  return path.string();
}

}  // namespace gs::test
