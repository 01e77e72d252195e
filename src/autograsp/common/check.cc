#include "autograsp/common/check.h"

namespace autograsp {

void FailCheck(const char* file, int line, const char* condition, const std::string& message) {
  std::ostringstream os;
  os << file << ":" << line << ": check failed: " << condition;
  if (!message.empty()) os << ": " << message;
  throw std::logic_error(os.str());
}

}  // namespace autograsp
