// The case schema and its documentation stay in step.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "case_loader.hpp"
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

// Each default is written once: the loader fills in the schema's, and the schema's engine
// numbers are a default-made Scene's.
TEST(Schema, AnEmptyCaseResolvesToTheSchemasDefaults) {
  const LoadedCase loaded = resolveCase(nlohmann::json::object(), "empty.json");
  for (const KeySpec& k : caseSchema()) {
    const nlohmann::json& fallback =
        k.fallback.is_null() ? k.fallbackWithoutAlternative : k.fallback;
    if (fallback.is_null() || k.path.find(".material.") != std::string::npos) continue;
    const nlohmann::json::json_pointer at(jsonPointer(k.path));
    ASSERT_TRUE(loaded.resolved.contains(at)) << k.path;
    EXPECT_EQ(loaded.resolved.at(at), fallback) << k.path;
  }
  const Scene defaults;
  const Scene& s = loaded.scene;
  EXPECT_EQ(s.primary.mass, defaults.primary.mass);
  EXPECT_EQ(s.excitation.frequency, defaults.excitation.frequency);
  EXPECT_EQ(s.cavity.length, defaults.cavity.length);
  EXPECT_EQ(s.contact.alpha, defaults.contact.alpha);
  EXPECT_EQ(s.contact.friction, defaults.contact.friction);
  EXPECT_EQ(s.gravity, defaults.gravity);
  EXPECT_EQ(s.time.duration, defaults.time.duration);
  EXPECT_EQ(s.time.window, defaults.time.window);
  EXPECT_EQ(s.seed, defaults.seed);
  EXPECT_EQ(loaded.output.rendering.width, RenderSettings{}.width);
  // Neither particles.count nor mass_ratio given: 200 spheres, as docs/case_reference.md says
  // (a literal: the schema's fallback and the resolved case come from the same constant).
  EXPECT_EQ(loaded.derived.particleCount, 200);
  EXPECT_EQ(loaded.resolved["particles"]["count"], 200);
}

// Softer contacts last longer, so the auto step grows with them: 3^(2/5) for a third.
TEST(Schema, StiffnessScaleLengthensTheContactAndTheAutoStep) {
  nlohmann::json doc = {{"contact", {{"stiffness_particle", 1e7}, {"stiffness_wall", 1.3e7}}}};
  const LoadedCase full = resolveCase(doc, "full.json");
  doc["contact"]["stiffness_scale"] = 1.0 / 3.0;
  const LoadedCase softer = resolveCase(doc, "softer.json");
  EXPECT_NEAR(softer.derived.stiffnessParticle, 1e7 / 3.0, 1e-6);
  EXPECT_NEAR(softer.derived.stiffnessWall, 1.3e7 / 3.0, 1e-6);
  EXPECT_NEAR(softer.derived.contactTime / full.derived.contactTime, std::pow(3.0, 0.4), 1e-12);
  EXPECT_NEAR(softer.derived.timeStep / full.derived.timeStep, std::pow(3.0, 0.4), 1e-12);
  EXPECT_EQ(softer.derived.restitution, full.derived.restitution);
  doc["contact"]["stiffness_scale"] = 1.5;
  EXPECT_THROW(resolveCase(doc, "stiffer.json"), CaseError);
}

TEST(Schema, MisspelledCaseKeyGetsTheNearestKey) {
  EXPECT_EQ(caseSchema().unknownKeyHint("lenght", "cavity"), "did you mean 'cavity.length'?");
  EXPECT_EQ(caseSchema().unknownKeyHint("zzzzzzzz", "primary"),
            "known keys here: mass, stiffness, damping, modes, initial_displacement, "
            "initial_velocity");
}

}  // namespace
}  // namespace granudamp
