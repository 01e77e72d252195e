#include "autograsp/common/status.h"

namespace autograsp {

const char* StatusCodeName(StatusCode code) {
  switch (code) {
    case StatusCode::kOk: return "ok";
    case StatusCode::kInvalidInput: return "invalid_input";
    case StatusCode::kNotFound: return "not_found";
    case StatusCode::kNoSolution: return "no_solution";
    case StatusCode::kTimeout: return "timeout";
    case StatusCode::kLimitExceeded: return "limit_exceeded";
    case StatusCode::kSensorFailure: return "sensor_failure";
    case StatusCode::kFailed: return "failed";
    case StatusCode::kInternal: return "internal";
  }
  return "unknown";
}

std::string Status::ToString() const {
  if (ok()) return "ok";
  return std::string(StatusCodeName(code_)) + ": " + message_;
}

}  // namespace autograsp
