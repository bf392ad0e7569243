#include "material_library.hpp"

namespace granudamp {

const std::vector<NamedMaterial>& materialLibrary() {
  // density kg/m^3, Young's modulus Pa, Poisson ratio; see docs/materials.md for sources.
  static const std::vector<NamedMaterial> library = {
      {"acrylic", {1190.0, 3.2e9, 0.35}},   // PMMA; density from the paper's Table 1
      {"lead", {11340.0, 16.0e9, 0.44}},
      {"sus304", {7930.0, 193.0e9, 0.29}},  // austenitic stainless steel
      {"steel", {7850.0, 206.0e9, 0.30}},   // carbon / bearing steel
  };
  return library;
}

std::optional<Material> findMaterial(const std::string& name) {
  for (const NamedMaterial& m : materialLibrary()) {
    if (m.name == name) return m.material;
  }
  return std::nullopt;
}

}  // namespace granudamp
