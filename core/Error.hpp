#pragma once
#include <stdexcept>
#include <string>

namespace spall {

// User-facing error: bad input or configuration. Its message is one line that says what is wrong
// and how to fix it; executables print it and exit non-zero.
class ConfigError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// The run itself failed (an unstable step, a non-finite state): one line, like ConfigError.
class RunError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

} // namespace spall
