#include "interval.hpp"

#include <cmath>
#include <sstream>

namespace granudamp {

double Interval::relativeHalfWidth() const {
  return value != 0.0 ? halfWidth() / std::abs(value) : 0.0;
}

std::string confidenceLabel(double confidence) {
  std::ostringstream label;
  const double percent = 100.0 * confidence;
  if (std::abs(percent - std::round(percent)) < 1e-9) {
    label << static_cast<long>(std::round(percent));
  } else {
    label << percent;
  }
  label << '%';
  return label.str();
}

}  // namespace granudamp
