#include "output_directory.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace granudamp {

namespace fs = std::filesystem;

void prepareOutputDirectory(const std::string& dir) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error || !fs::is_directory(dir)) {
    throw BadInput("--out " + dir + ": cannot create the directory" +
                   (error ? ": " + error.message() : ""));
  }
  const fs::path probe = fs::path(dir) / ".granudamp-write-test";
  std::ofstream(probe).put('x');
  const bool writable = fs::exists(probe);
  fs::remove(probe, error);
  if (!writable) throw BadInput("--out " + dir + ": the directory is not writable");
}

std::string casesDirectory() {
  const char* custom = std::getenv("GRANUDAMP_CASES");
  return custom ? custom : GRANUDAMP_CASES_DIR;
}

}  // namespace granudamp
