#pragma once
// Named materials for case files (`"material": "lead"`); sources in docs/materials.md.
#include <optional>
#include <string>
#include <vector>

#include "material.hpp"

namespace granudamp {

struct NamedMaterial {
  std::string name;
  Material material;
};

const std::vector<NamedMaterial>& materialLibrary();
std::optional<Material> findMaterial(const std::string& name);

}  // namespace granudamp
