#pragma once
/// Numbers as text for reports and messages.
#include <string>

namespace autograsp {

/// `v` in fixed notation with `digits` decimals ("%.*f").
std::string FormatFixed(double v, int digits);

}  // namespace autograsp
