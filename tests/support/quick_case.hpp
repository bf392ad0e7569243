#pragma once
// A short valid case for the end-to-end tests of `run`, `validate` and `render` (Table 1 from
// GRANUDAMP_CASES, the cases folder).
#include <string>

namespace granudamp_test {

// A few particles, a few periods.
inline std::string quickCase() {
  std::string arguments = GRANUDAMP_CASES;  // appended, not chained: GCC 12 warns on the chain
  arguments += "/table1.json --set particles.count=20";
  arguments += " --set time.settle=0.02 --set time.duration=0.2 --set time.window=0.1";
  return arguments;
}

}  // namespace granudamp_test
