#pragma once
// Numbers as people read them in messages, logs, pages and frames: the one formatter of the
// project (every layer includes the engine's headers).
#include <sstream>
#include <string>

namespace granudamp {

// `digits` significant digits, as printf's %g (0.001, 1.5e-06, 11.25).
inline std::string formatValue(double v, int digits = 6) {
  std::ostringstream out;
  out.precision(digits);
  out << v;
  return out.str();
}

// `digits` digits after the decimal point, as printf's %f (5.92).
inline std::string formatFixed(double v, int digits) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(digits);
  out << v;
  return out.str();
}

}  // namespace granudamp
