// Errors carry what went wrong and where; only app/ turns them into exit codes.
#pragma once

#include <stdexcept>
#include <string>

namespace gs {

// Bad input from the user: a scenario, a log, an option, a dump to resume. Exit code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Failure while running: a backend that cannot start, an unwritable file, an unstable state. Exit 1.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace gs
