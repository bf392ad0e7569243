#pragma once
// Runs the built executable in a scratch directory per test: exit code, stdout, stderr.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace granudamp_test {

namespace fs = std::filesystem;

struct Outcome {
  int exitCode;
  std::string out, err;
};

inline std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct PngSize {
  std::uint32_t width = 0, height = 0;  // 0 x 0: not a PNG
  bool operator==(const PngSize&) const = default;
};

// A PNG's size from its header (the IHDR chunk follows the 8-byte signature).
inline PngSize pngSize(const fs::path& path) {
  const std::string bytes = slurp(path);
  if (bytes.size() < 24 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) return {};
  const auto bigEndian = [&bytes](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 4; ++k) v = v << 8 | static_cast<unsigned char>(bytes[at + k]);
    return v;
  };
  return {bigEndian(16), bigEndian(20)};
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("granudamp-cli-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add);
    fs::remove_all(dir_);
  }

  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }

  // `environment`: assignments put before the command, e.g. "NAME=value"; `launcher`: what
  // starts the executable, e.g. "mpirun -np 3".
  Outcome granudamp(const std::string& args, const std::string& environment = "",
                    const std::string& launcher = "") {
    const std::string out = (dir_ / "stdout.txt").string(), err = (dir_ / "stderr.txt").string();
    const std::string command = environment + " " + launcher + " " + std::string(GRANUDAMP_EXE) +
                                " " + args + " >" + out + " 2>" + err;
    const int status = std::system(command.c_str());
    return Outcome{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  }

  fs::path dir_;
};

// The end-to-end tests are named for the verb each is about; they share the one fixture.
using RunVerb = CliTest;
using ValidateVerb = CliTest;
using StudyVerb = CliTest;
using DesignVerb = CliTest;
using ReproduceVerb = CliTest;
using BenchVerb = CliTest;
using RenderVerb = CliTest;

}  // namespace granudamp_test
