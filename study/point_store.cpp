#include <filesystem>
#include <stdexcept>

#include "study_jobs.hpp"

namespace granudamp {

using nlohmann::json;
namespace fs = std::filesystem;

DirectoryStore::DirectoryStore(const std::string& outDir, Progress& progress)
    : points_(fs::path(outDir) / "points"), progress_(progress) {}

std::optional<PointOutcome> DirectoryStore::finished(const std::string& key) {
  if (!points_.hasState(key)) return std::nullopt;
  if (std::optional<json> cached = points_.record(key)) {
    try {
      return cached->get<PointOutcome>();
    } catch (const json::exception&) {
    }
  }
  return std::nullopt;  // an unreadable or foreign point file is run again (and rewritten)
}

std::vector<unsigned char> DirectoryStore::endState(const std::string& key) {
  std::vector<unsigned char> bytes = points_.state(key);
  try {
    (void)ContinuationState::fromBytes(bytes);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(points_.statePath(key).string() + ": " + e.what() +
                             "; delete it and its .json to run that point again");
  }
  return bytes;
}

void DirectoryStore::done(const std::string& key, const PointOutcome& outcome,
                          const std::vector<unsigned char>* endState,
                          const std::string& description, bool reused) {
  if (!reused && !outcome.failed()) {
    // The state first: a point file promises that its state is there.
    if (endState) points_.writeState(key, *endState);
    points_.writeRecord(key, outcome);
  }
  ++(reused ? reused_ : ran_);
  progress_.pointDone(description, reused);
}

}  // namespace granudamp
