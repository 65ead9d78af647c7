#include "core/cuda/cuda_check.h"

#include <string>
#include <string_view>

#include "core/error.h"

namespace gs::cuda {

namespace {

// __FILE__ is absolute in CMake builds; the path from the source root reads better in a message.
std::string_view source_relative(std::string_view file) {
  const std::size_t at = file.rfind("/core/cuda/");
  return at == std::string_view::npos ? file : file.substr(at + 1);
}

}  // namespace

void throw_cuda_error(cudaError_t error, const char* what, const char* file, int line) {
  throw RunError("CUDA error at " + std::string(source_relative(file)) + ":" +
                 std::to_string(line) + " in " + what + ": " + cudaGetErrorString(error) + " (" +
                 cudaGetErrorName(error) + ")");
}

}  // namespace gs::cuda
