// The case schema and its documentation stay in step.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "case_schema.hpp"
#include "material_library.hpp"

namespace granudamp {
namespace {

std::string readDoc(const std::string& name) {
  std::ifstream in(std::string(GRANUDAMP_DOCS) + "/" + name);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Schema, EveryKeyIsDocumentedWithItsDefault) {
  const std::string doc = readDoc("case_reference.md");
  ASSERT_FALSE(doc.empty());
  for (const KeySpec& k : caseSchema()) {
    const std::string row = "| `" + k.path + "` |";
    const std::size_t at = doc.find(row);
    ASSERT_NE(at, std::string::npos) << k.path << " is not in docs/case_reference.md";
    if (!k.fallback.is_null()) {
      const std::string line = doc.substr(at, doc.find('\n', at) - at);
      const std::string quoted = '`' + k.fallback.dump() + '`';
      EXPECT_NE(line.find(quoted), std::string::npos)
          << k.path << ": the documented default differs from " << k.fallback.dump();
    }
  }
}

TEST(Schema, EveryLibraryMaterialIsDocumented) {
  const std::string doc = readDoc("materials.md");
  for (const NamedMaterial& m : materialLibrary()) {
    EXPECT_NE(doc.find("| `" + m.name + "` |"), std::string::npos) << m.name;
  }
}

}  // namespace
}  // namespace granudamp
