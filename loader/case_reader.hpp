#pragma once
// Reading a case document by dotted path (the case loader's parts share it).
#include <nlohmann/json.hpp>
#include <string>

#include "case_document.hpp"

namespace granudamp {

inline const nlohmann::json* findPath(const nlohmann::json& document, const std::string& dotted) {
  return locateKey(const_cast<nlohmann::json&>(document), dotted, false);
}

// Reads a case whose defaults are all filled in, by dotted path.
class CaseReader {
 public:
  explicit CaseReader(const nlohmann::json& resolved) : resolved_(resolved) {}
  const nlohmann::json& get(const std::string& path) const { return *findPath(resolved_, path); }
  double number(const std::string& path) const { return get(path).get<double>(); }
  bool has(const std::string& path) const { return findPath(resolved_, path) != nullptr; }

 private:
  const nlohmann::json& resolved_;
};

}  // namespace granudamp
