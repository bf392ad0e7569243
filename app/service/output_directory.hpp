#pragma once
// Where the services write and read: --out, proved usable before any work starts, and the
// case files of the paper's figures and the bench.
#include <stdexcept>
#include <string>

namespace granudamp {

// Bad input that is no case's or trajectory's: --out, a figure's name (exit 2).
struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Creates DIR if needed and proves it writable, before any work starts (BadInput if not).
void prepareOutputDirectory(const std::string& dir);

// cases/ of the source tree, or $GRANUDAMP_CASES.
std::string casesDirectory();

}  // namespace granudamp
