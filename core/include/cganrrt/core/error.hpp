#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace cganrrt::core {

// Base of every error cganrrt reports to a user. The message says what went wrong, where, the
// offending value and, where one exists, the fix.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad user input: a file, a command-line value, a map, a start or goal.
class InputError : public Error {
 public:
  using Error::Error;
};

// A configuration value that does not parse or is out of range.
class ConfigError : public Error {
 public:
  using Error::Error;
};

namespace detail {
[[noreturn]] void throw_check_failure(const char* condition, const char* file, int line,
                                      const std::string& message);
}  // namespace detail

}  // namespace cganrrt::core

// Checks an internal or API precondition and throws core::Error with the condition and a message
// built from the stream expression: CGANRRT_CHECK(n > 0, "n = " << n).
#define CGANRRT_CHECK(condition, stream_message)                                   \
  do {                                                                             \
    if (!(condition)) {                                                            \
      std::ostringstream cganrrt_check_stream_;                                    \
      cganrrt_check_stream_ << stream_message;                                     \
      ::cganrrt::core::detail::throw_check_failure(#condition, __FILE__, __LINE__, \
                                                   cganrrt_check_stream_.str());   \
    }                                                                              \
  } while (false)
