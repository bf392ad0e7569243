#include "checkpoint_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>

#include "code_version.hpp"
#include "file_io.hpp"
#include "simulation.hpp"
#include "state_bytes.hpp"

namespace granudamp {

namespace {

constexpr std::uint32_t kCheckpointMagic = 0x4b434447;  // "GDCK"
constexpr std::uint32_t kCheckpointFormat = 1;

std::string text(std::span<const unsigned char> bytes) {
  return std::string(bytes.begin(), bytes.end());
}
std::span<const unsigned char> bytesOf(const std::string& s) {
  return {reinterpret_cast<const unsigned char*>(s.data()), s.size()};
}

}  // namespace

std::string checkpointCode() { return GRANUDAMP_CODE_VERSION; }

long checkpointIntervalSteps(const LoadedCase& loaded) {
  const double interval = loaded.output.checkpointInterval;
  return interval > 0.0 ? std::max(1L, std::lround(interval / loaded.scene.time.step)) : 0;
}

void writeCheckpoint(const std::string& path, const CheckpointFile& file) {
  ByteWriter out;
  out.value(kCheckpointMagic);
  out.value(kCheckpointFormat);
  out.bytes(bytesOf(file.code));
  out.bytes(bytesOf(file.caseKey));
  out.bytes(bytesOf(file.outputs.dump()));
  out.bytes(file.runState);
  out.value(fnv1a(out.data().data(), out.data().size()));
  writeFileAtomically(path, text(out.data()));
}

CheckpointFile readCheckpoint(const std::string& path) {
  std::ifstream stream(path, std::ios::binary);
  if (!stream) throw CheckpointError(path + ": no checkpoint to resume from");
  const std::string content((std::istreambuf_iterator<char>(stream)),
                            std::istreambuf_iterator<char>());
  const std::span<const unsigned char> bytes = bytesOf(content);
  const auto damaged = [&path](const std::string& why) {
    return CheckpointError(path + ": not a checkpoint that can be resumed (" + why +
                           "); run again without --resume");
  };
  if (bytes.size() < 16) throw damaged("too short");
  std::uint64_t checksum;
  std::memcpy(&checksum, bytes.data() + bytes.size() - sizeof checksum, sizeof checksum);
  if (fnv1a(bytes.data(), bytes.size() - sizeof checksum) != checksum) {
    throw damaged("its checksum does not match: damaged");
  }
  try {
    ByteReader in(bytes.first(bytes.size() - sizeof checksum), "the checkpoint");
    if (in.value<std::uint32_t>() != kCheckpointMagic) throw damaged("not a granudamp checkpoint");
    if (in.value<std::uint32_t>() != kCheckpointFormat) throw damaged("another format version");
    CheckpointFile file;
    file.code = text(in.bytes());
    file.caseKey = text(in.bytes());
    file.outputs = nlohmann::json::parse(text(in.bytes()));
    const std::span<const unsigned char> state = in.bytes();
    file.runState.assign(state.begin(), state.end());
    in.expectEnd();
    return file;
  } catch (const std::invalid_argument& e) {
    throw damaged(e.what());
  } catch (const nlohmann::json::exception& e) {
    throw damaged(e.what());
  }
}

CheckpointFile readCheckpointFor(const std::string& path, const std::string& caseKey) {
  CheckpointFile file = readCheckpoint(path);
  if (file.code != checkpointCode()) {
    throw CheckpointError(path + ": written by granudamp " + file.code + ", this is " +
                          checkpointCode() +
                          ": another version may not continue it with the same bits; run "
                          "again without --resume");
  }
  if (file.caseKey != caseKey) {
    throw CheckpointError(path + ": a checkpoint of another case (or other --set values) "
                          "than this one; run again without --resume, or resume with the "
                          "case that wrote it");
  }
  return file;
}

}  // namespace granudamp
