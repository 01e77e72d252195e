#pragma once
/// Expected-failure values (docs/design.md convention 4): a Status says whether an
/// operation succeeded and, if not, which kind of failure and why. Result<T>
/// carries a payload on success. Callers' bugs throw instead (see check.h).
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace autograsp {

/// Kinds of expected failure. Stable names (StatusCodeName) appear in reports.
enum class StatusCode {
  kOk = 0,
  kInvalidInput,   ///< a file or argument is malformed (message names file/field)
  kNotFound,       ///< the thing looked for is not there (object, file, corner set)
  kNoSolution,     ///< IK or planning found no answer
  kTimeout,        ///< a time budget or end condition ran out
  kLimitExceeded,  ///< a joint, force or workspace limit would be violated
  kSensorFailure,  ///< a sensor frame is missing or unusable
  kFailed,         ///< an action ran but did not achieve its goal
  kInternal,       ///< a broken invariant or library error
};

/// Stable lowercase name of a code, e.g. "no_solution".
const char* StatusCodeName(StatusCode code);

/// Success, or a failure code with a human-readable message.
class Status {
 public:
  Status() = default;
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}
  static Status Ok() { return Status(); }

  bool ok() const { return code_ == StatusCode::kOk; }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }
  /// "code_name: message", or "ok".
  std::string ToString() const;

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

inline Status InvalidInput(std::string m) { return {StatusCode::kInvalidInput, std::move(m)}; }
inline Status NotFound(std::string m) { return {StatusCode::kNotFound, std::move(m)}; }
inline Status NoSolution(std::string m) { return {StatusCode::kNoSolution, std::move(m)}; }
inline Status Timeout(std::string m) { return {StatusCode::kTimeout, std::move(m)}; }
inline Status LimitExceeded(std::string m) { return {StatusCode::kLimitExceeded, std::move(m)}; }
inline Status SensorFailure(std::string m) { return {StatusCode::kSensorFailure, std::move(m)}; }
inline Status Failed(std::string m) { return {StatusCode::kFailed, std::move(m)}; }
inline Status Internal(std::string m) { return {StatusCode::kInternal, std::move(m)}; }

/// A value or a failure Status. Accessing value() of a failed Result throws
/// std::logic_error (a caller's bug).
template <typename T>
class Result {
 public:
  Result(T value) : value_(std::move(value)) {}  // NOLINT: implicit by design
  Result(Status status) : status_(std::move(status)) {  // NOLINT
    if (status_.ok()) throw std::logic_error("Result: constructed from an ok Status without a value");
  }
  bool ok() const { return status_.ok(); }
  const Status& status() const { return status_; }
  const T& value() const& {
    if (!ok()) throw std::logic_error("Result::value() on failure: " + status_.ToString());
    return *value_;
  }
  T& value() & {
    if (!ok()) throw std::logic_error("Result::value() on failure: " + status_.ToString());
    return *value_;
  }
  T&& value() && {
    if (!ok()) throw std::logic_error("Result::value() on failure: " + status_.ToString());
    return std::move(*value_);
  }
  const T& operator*() const& { return value(); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }

 private:
  Status status_;
  std::optional<T> value_;
};

}  // namespace autograsp

/// Returns the Status of `expr` from the enclosing function if it is not ok.
#define AG_RETURN_IF_ERROR(expr)                 \
  do {                                           \
    ::autograsp::Status ag_status_ = (expr);     \
    if (!ag_status_.ok()) return ag_status_;     \
  } while (0)
