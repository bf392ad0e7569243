// `run --resume`, as users meet it: a run killed (kill -9) at random moments three times and
// resumed each time ends with the files of an uninterrupted run; SIGTERM checkpoints and
// exits 143; a checkpoint of another case or code version, a damaged one or none at all is
// refused with exit 2 and nothing written; a full disk while checkpointing names the file.
#include <gtest/gtest.h>

#include <cstdint>
#include <nlohmann/json.hpp>
#include <random>

#include "cli_fixture.hpp"

namespace {

using namespace granudamp_test;

// 25,000 settling and 750,000 excited steps (about 5 s here), a checkpoint every 10,000, a
// trajectory of the last two periods and the time series.
std::string killableCase() {
  std::string arguments = GRANUDAMP_CASES;  // appended, not chained: GCC 12 warns on the chain
  arguments +=
      "/table1.json --set time.settle=0.05 --set time.duration=1.5 --set time.window=0.3"
      " --set output.checkpoint.interval=0.02 --set output.trajectory.enabled=true"
      " --set output.trajectory.periods=2 --set output.trajectory.frames_per_period=8";
  return arguments;
}

// result.json without what timing changes.
nlohmann::json physics(const fs::path& dir) {
  nlohmann::json r = nlohmann::json::parse(slurp(dir / "result.json"));
  for (const char* timing : {"wall_seconds", "excited_wall_seconds", "particle_steps_per_second",
                             "stage_seconds"}) {
    r.erase(timing);
  }
  return r;
}

class Checkpoints : public CliTest {
 protected:
  static void TearDownTestSuite() { fs::remove_all(referenceDir()); }

  // The uninterrupted run of killableCase(), run once for the suite.
  static const fs::path& reference() {
    static const fs::path dir = [] {
      fs::remove_all(referenceDir());
      const std::string command = std::string(GRANUDAMP_EXE) + " run " + killableCase() +
                                  " --out " + referenceDir().string() + " 2>/dev/null >/dev/null";
      EXPECT_EQ(std::system(command.c_str()), 0);
      EXPECT_FALSE(fs::exists(referenceDir() / "checkpoint.bin")) << "a finished run keeps none";
      return referenceDir();
    }();
    return dir;
  }
  void expectSameFiles(const fs::path& dir) {
    EXPECT_EQ(physics(dir), physics(reference()));
    for (const char* file : {"timeseries.csv", "trajectory.bin", "trajectory.json"}) {
      EXPECT_EQ(slurp(dir / file), slurp(reference() / file)) << file;
    }
    EXPECT_FALSE(fs::exists(dir / "checkpoint.bin"));
  }

 private:
  static fs::path referenceDir() {
    return fs::temp_directory_path() /
           ("granudamp-checkpoint-reference-" + std::to_string(::getpid()));
  }
};

TEST_F(Checkpoints, KilledThreeTimesAndResumedEndsBitIdentical) {
  std::random_device device;
  std::mt19937 random(device());
  std::uniform_real_distribution<double> moment(0.3, 1.2);  // s after each start
  const fs::path out = dir_ / "killed";
  std::string moments;
  for (int kill = 0; kill < 3; ++kill) {
    const double after = moment(random);
    moments += ' ';
    moments += std::to_string(after);
    std::string arguments = "run " + killableCase();
    arguments += " --out " + out.string();
    if (kill > 0) arguments += " --resume";
    const Outcome o = granudamp(arguments,
                                "", "timeout -s KILL " + std::to_string(after));
    ASSERT_EQ(o.exitCode, 137) << "killed after" << moments << " s: " << o.err;
    ASSERT_TRUE(fs::exists(out / "checkpoint.bin")) << "killed after" << moments;
    EXPECT_FALSE(fs::exists(out / "result.json"));
  }
  const Outcome o = granudamp("run " + killableCase() + " --out " + out.string() + " --resume");
  ASSERT_EQ(o.exitCode, 0) << "killed after" << moments << " s: " << o.err;
  EXPECT_NE(o.err.find("resumed from its checkpoint"), std::string::npos) << o.err;
  SCOPED_TRACE("killed after" + moments + " s");
  expectSameFiles(out);
}

TEST_F(Checkpoints, SigtermCheckpointsAndExits143AndResumeCompletes) {
  const fs::path out = dir_ / "terminated";
  const Outcome o = granudamp("run " + killableCase() + " --out " + out.string(), "",
                              "timeout --preserve-status -s TERM 0.8");
  ASSERT_EQ(o.exitCode, 143) << o.err;
  EXPECT_NE(o.err.find("stopped by signal 15"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("checkpoint.bin holds the run"), std::string::npos) << o.err;
  ASSERT_TRUE(fs::exists(out / "checkpoint.bin"));
  const Outcome resumed = granudamp("run " + killableCase() + " --out " + out.string() + " --resume");
  ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
  expectSameFiles(out);
}

// FNV-1a, as the checkpoint's checksum: a test that edits a checkpoint must seal it again.
std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t hash = 1469598103934665603ULL;
  for (const char c : bytes) hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  return hash;
}

TEST_F(Checkpoints, ForeignDamagedOrMissingCheckpointsAreRefusedWithNothingWritten) {
  const fs::path out = dir_ / "foreign";
  ASSERT_EQ(granudamp("run " + killableCase() + " --out " + out.string(), "",
                      "timeout -s KILL 0.6").exitCode, 137);
  ASSERT_TRUE(fs::exists(out / "checkpoint.bin"));
  const std::string checkpoint = slurp(out / "checkpoint.bin");
  const auto refused = [&](const std::string& args, const std::string& message) {
    const Outcome o = granudamp("run " + args + " --out " + out.string() + " --resume");
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_NE(o.err.find(message), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("checkpoint.bin"), std::string::npos) << o.err;
    EXPECT_FALSE(fs::exists(out / "result.json"));
    EXPECT_EQ(slurp(out / "checkpoint.bin"), checkpoint) << "the refused checkpoint is kept";
  };
  refused(killableCase() + " --set excitation.frequency=12", "a checkpoint of another case");

  // Another code version: the version string is the first field after the header.
  std::string other = checkpoint.substr(0, checkpoint.size() - 8);
  const std::size_t version = 16;  // magic, format, the field's length
  ASSERT_GT(other.size(), version + 1);
  other[version] = other[version] == '0' ? '9' : '0';
  const std::uint64_t sealed = fnv1a(other);
  other.append(reinterpret_cast<const char*>(&sealed), sizeof sealed);
  std::ofstream(out / "checkpoint.bin", std::ios::binary | std::ios::trunc) << other;
  {
    const Outcome o = granudamp("run " + killableCase() + " --out " + out.string() + " --resume");
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_NE(o.err.find("another version may not continue it"), std::string::npos) << o.err;
  }
  // Damaged: one byte flipped in the middle.
  std::string damaged = checkpoint;
  damaged[damaged.size() / 2] ^= 0x10;
  std::ofstream(out / "checkpoint.bin", std::ios::binary | std::ios::trunc) << damaged;
  {
    const Outcome o = granudamp("run " + killableCase() + " --out " + out.string() + " --resume");
    EXPECT_EQ(o.exitCode, 2) << o.err;
    EXPECT_NE(o.err.find("checksum does not match"), std::string::npos) << o.err;
  }
  fs::remove(out / "checkpoint.bin");
  const Outcome none = granudamp("run " + killableCase() + " --out " + out.string() + " --resume");
  EXPECT_EQ(none.exitCode, 2) << none.err;
  EXPECT_NE(none.err.find("checkpoint.bin: no checkpoint to resume from"), std::string::npos)
      << none.err;
}

// The disk fills while a checkpoint is written: the file is named, nothing is left half
// written, and once there is room the run completes.
TEST_F(Checkpoints, FullDiskWhileCheckpointingNamesTheFileAndARerunCompletes) {
  const fs::path out = dir_ / "full";
  // 100 kB a file: the time series fits, a checkpoint (some 170 kB) does not.
  const Outcome o = granudamp("run " + killableCase() + " --out " + out.string(), "",
                              "ulimit -f 100;");
  ASSERT_EQ(o.exitCode, 1) << o.err;
  EXPECT_NE(o.err.find("checkpoint.bin: cannot write the file: File too large"),
            std::string::npos) << o.err;
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  }
  EXPECT_FALSE(fs::exists(out / "checkpoint.bin"));
  EXPECT_FALSE(fs::exists(out / "result.json"));
  const Outcome rerun = granudamp("run " + killableCase() + " --out " + out.string());
  ASSERT_EQ(rerun.exitCode, 0) << rerun.err;
  expectSameFiles(out);
}

}  // namespace
