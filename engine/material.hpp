#pragma once
// Elastic solid described by the three numbers the contact laws need.

namespace granudamp {

struct Material {
  double density = 0.0;        // kg/m^3
  double youngsModulus = 0.0;  // Pa
  double poissonRatio = 0.0;   // -
};

}  // namespace granudamp
