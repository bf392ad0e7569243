#include "child_process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fstream>
#include <sstream>

extern char** environ;

namespace granudamp {

ChildProcess::ChildProcess(const std::string& program, const std::vector<std::string>& args,
                           const std::string& logPath, const std::string& workingDirectory,
                           bool pipeStdin)
    : logPath_(logPath) {
  int pipeEnds[2] = {-1, -1};
  if (pipeStdin) {
    // A child that dies must fail our write with EPIPE, not end this process.
    std::signal(SIGPIPE, SIG_IGN);
    if (::pipe2(pipeEnds, O_CLOEXEC) != 0) {
      throw SpawnError("cannot make a pipe for " + program + ": " + std::strerror(errno), errno);
    }
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!workingDirectory.empty()) posix_spawn_file_actions_addchdir_np(&actions, workingDirectory.c_str());
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, logPath.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  if (pipeStdin) posix_spawn_file_actions_adddup2(&actions, pipeEnds[0], STDIN_FILENO);
  std::vector<std::string> words{program};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const int spawned = posix_spawnp(&pid_, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (pipeStdin) ::close(pipeEnds[0]);
  if (spawned != 0) {
    if (pipeStdin) ::close(pipeEnds[1]);
    throw SpawnError("cannot start " + program + ": " + std::strerror(spawned), spawned);
  }
  stdin_ = pipeEnds[1];
}

ChildProcess::~ChildProcess() {
  if (!finished_) finish();
}

bool ChildProcess::write(const void* data, std::size_t size) {
  const char* bytes = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(stdin_, bytes, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    bytes += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

int ChildProcess::finish() {
  if (finished_) return status_;
  if (stdin_ >= 0) ::close(stdin_);
  stdin_ = -1;
  int status = 0;
  pid_t waited;
  while ((waited = ::waitpid(pid_, &status, 0)) < 0 && errno == EINTR) {
  }
  finished_ = true;
  status_ = waited == pid_ && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return status_;
}

std::string ChildProcess::log() const {
  std::ifstream in(logPath_);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace granudamp
