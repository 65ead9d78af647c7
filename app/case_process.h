// One sweep case in a child glasssim process, so that several cases run at once (`sweep --jobs N`),
// each with its own CUDA context, OpenMP thread pool and signal handlers.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace gs::app {

// The running glasssim's own executable (/proc/self/exe), to start the children with.
std::string own_executable();

// Starts argv[0] with `argv` and the environment plus `env` (name, value; replacing), in a process
// group of its own (a Ctrl-C reaches only this process, which forwards it once) that gets SIGTERM
// should the calling thread end first. Waits for it, sending it the first signal that
// `interrupt_signal` returns non-zero. Returns its exit code, or 128 + the signal that ended it.
// Throws RunError when it cannot be started.
int run_child_process(const std::vector<std::string>& argv,
                      const std::vector<std::pair<std::string, std::string>>& env,
                      const std::function<int()>& interrupt_signal);

}  // namespace gs::app
