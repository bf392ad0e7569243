#pragma once
// Finished work kept on disk under content keys (DIR/KEY.json, and KEY.state for an end
// state), each file written atomically: a killed study or bench loses nothing it finished,
// and a rerun reuses it. The study's points (DIR/points) and the bench's scene runs
// (DIR/scene) are both kept here.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace granudamp {

class RecordCache {
 public:
  explicit RecordCache(std::filesystem::path dir);  // creates the folder

  // KEY.json when it is there and is JSON; nullopt otherwise (a damaged record is redone).
  std::optional<nlohmann::json> record(const std::string& key) const;
  bool hasState(const std::string& key) const;
  // KEY.state's bytes (empty when it cannot be read).
  std::vector<unsigned char> state(const std::string& key) const;

  void writeRecord(const std::string& key, const nlohmann::json& record) const;
  void writeState(const std::string& key, const std::vector<unsigned char>& bytes) const;

  std::filesystem::path recordPath(const std::string& key) const;
  std::filesystem::path statePath(const std::string& key) const;
  // KEY.checkpoint: the run of a point in flight (checkpoint_file.hpp).
  std::filesystem::path checkpointPath(const std::string& key) const;

 private:
  std::filesystem::path dir_;
};

}  // namespace granudamp
