#include "app/openmp_wait.h"

#include <unistd.h>

#include <cstdlib>

namespace gs::app {

void ensure_openmp_wait_policy(char** argv) {
  // An empty value is no choice (libgomp rejects it), so it gets the default too.
  const char* policy = std::getenv("OMP_WAIT_POLICY");
  if (policy != nullptr && *policy != '\0') return;
  if (::setenv("OMP_WAIT_POLICY", "passive", 1) != 0) return;
  const char* spin = std::getenv("GOMP_SPINCOUNT");
  if ((spin == nullptr || *spin == '\0') && ::setenv("GOMP_SPINCOUNT", "3000", 1) != 0) return;
  ::execv("/proc/self/exe", argv);
}

}  // namespace gs::app
