#pragma once
// Files that a reader (or a killed run) never sees half-written.
#include <string>

namespace granudamp {

// Writes to a temporary file beside `path`, then renames it over `path`, so a reader (or a
// killed run) never sees a half-written file. Throws std::runtime_error on failure.
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace granudamp
