#include "file_io.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace granudamp {

void writeFileAtomically(const std::string& path, const std::string& text) {
  // Unique per process and call: threads of a study write files side by side.
  static std::atomic<unsigned long> serial{0};
  const std::string temporary =
      path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(serial++);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) {
      const std::string reason = std::strerror(errno);  // EFBIG, ENOSPC: the disk or a limit
      std::remove(temporary.c_str());
      throw std::runtime_error(path + ": cannot write the file: " + reason);
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw std::runtime_error(path + ": cannot move the finished file into place");
  }
}

}  // namespace granudamp
