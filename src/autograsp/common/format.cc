#include "autograsp/common/format.h"

#include <cstdio>

namespace autograsp {

std::string FormatFixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

}  // namespace autograsp
