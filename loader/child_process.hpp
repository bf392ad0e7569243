#pragma once
// A program run as a child process (gnuplot for the plots, ffmpeg for the videos): found on
// PATH, its stdout and stderr into a log file, optionally fed through a pipe on its stdin.
#include <sys/types.h>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace granudamp {

struct SpawnError : std::runtime_error {
  SpawnError(const std::string& what, int code) : std::runtime_error(what), error(code) {}
  int error;  // errno of the failed start: ENOENT when the program is not installed
};

class ChildProcess {
 public:
  // Starts `program args...` in `workingDirectory` (empty: this one); throws SpawnError.
  ChildProcess(const std::string& program, const std::vector<std::string>& args,
               const std::string& logPath, const std::string& workingDirectory = "",
               bool pipeStdin = false);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Writes all of `data` to the child's stdin; false when the child stopped reading.
  bool write(const void* data, std::size_t size);
  // Closes its stdin and waits: its exit status, or -1 when a signal ended it.
  int finish();
  // What it wrote to stdout and stderr.
  std::string log() const;

 private:
  std::string logPath_;
  pid_t pid_ = -1;
  int stdin_ = -1;
  bool finished_ = false;
  int status_ = 0;
};

}  // namespace granudamp
