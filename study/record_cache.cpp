#include "record_cache.hpp"

#include <fstream>
#include <iterator>

#include "case_loader.hpp"
#include "file_io.hpp"

namespace granudamp {

namespace fs = std::filesystem;

RecordCache::RecordCache(fs::path dir) : dir_(std::move(dir)) { fs::create_directories(dir_); }

fs::path RecordCache::recordPath(const std::string& key) const { return dir_ / (key + ".json"); }
fs::path RecordCache::statePath(const std::string& key) const { return dir_ / (key + ".state"); }
fs::path RecordCache::checkpointPath(const std::string& key) const {
  return dir_ / (key + ".checkpoint");
}

std::optional<nlohmann::json> RecordCache::record(const std::string& key) const {
  const fs::path file = recordPath(key);
  if (!fs::exists(file)) return std::nullopt;
  try {
    return readJsonFile(file.string());
  } catch (const CaseError&) {
    return std::nullopt;
  }
}

bool RecordCache::hasState(const std::string& key) const { return fs::exists(statePath(key)); }

std::vector<unsigned char> RecordCache::state(const std::string& key) const {
  std::ifstream in(statePath(key), std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void RecordCache::writeRecord(const std::string& key, const nlohmann::json& record) const {
  writeFileAtomically(recordPath(key).string(), record.dump(1) + "\n");
}

void RecordCache::writeState(const std::string& key,
                             const std::vector<unsigned char>& bytes) const {
  writeFileAtomically(statePath(key).string(), std::string(bytes.begin(), bytes.end()));
}

}  // namespace granudamp
