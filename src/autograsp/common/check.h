#pragma once
/// Always-on invariant checks and caller-bug errors (docs/design.md convention 4).
#include <sstream>
#include <stdexcept>
#include <string>

namespace autograsp {

/// Thrown for a caller's bug: says what was expected, what came, and a hint.
class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

[[noreturn]] void FailCheck(const char* file, int line, const char* condition,
                            const std::string& message);

}  // namespace autograsp

/// Always-on check: throws std::logic_error naming the file, line, condition
/// and message when `cond` is false. For internal invariants.
#define AG_CHECK(cond, msg)                                                  \
  do {                                                                       \
    if (!(cond)) {                                                           \
      std::ostringstream ag_check_os_;                                       \
      ag_check_os_ << msg;                                                   \
      ::autograsp::FailCheck(__FILE__, __LINE__, #cond, ag_check_os_.str()); \
    }                                                                        \
  } while (0)
