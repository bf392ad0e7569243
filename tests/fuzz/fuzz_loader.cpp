// The case and study loaders and --set parsing, fed arbitrary bytes (libFuzzer entry point;
// fuzz_replay.cpp runs a corpus through it without libFuzzer). The first byte picks the
// target: 'c' a case document, 's' a study document, 'o' --set lines on the Table-1 case,
// 'p' --set lines on the Figure 5(a) study. Bad input must end in a CaseError and nothing
// else: any other exception, a crash or a sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "case_loader.hpp"
#include "study_plan.hpp"

namespace {

using nlohmann::json;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> result;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) result.push_back(line);
  return result;
}

// A study naming a base file outside the cases folder (or a path at all) is the loader's
// file handling, not its parsing: /proc and /dev are no place for a fuzzer to read.
bool namesOnlyALocalBase(const json& study) {
  if (!study.is_object() || !study.contains("base") || !study["base"].is_string()) return true;
  const std::string base = study["base"];
  return base.find('/') == std::string::npos && base.find("..") == std::string::npos;
}

void load(char target, const std::string& text) {
  const std::string cases = GRANUDAMP_CASES;
  switch (target) {
    case 's': {
      const json document = json::parse(text, nullptr, false);
      if (document.is_discarded() || !namesOnlyALocalBase(document)) return;
      granudamp::resolveStudy(document, "fuzz.json", cases, {});
      return;
    }
    case 'o': {
      json document = granudamp::readJsonFile(cases + "/table1.json");
      for (const std::string& line : lines(text)) granudamp::applyOverride(document, line, "fuzz.json");
      granudamp::resolveCase(document, "fuzz.json");
      return;
    }
    case 'p': {
      std::vector<std::string> overrides;
      for (const std::string& line : lines(text)) {
        if (line.rfind("base=", 0) != 0) overrides.push_back(line);  // a path: see above
      }
      granudamp::loadStudy(cases + "/fig5a.json", overrides);
      return;
    }
    default: {
      const json document = json::parse(text, nullptr, false);
      if (document.is_discarded()) return;
      granudamp::resolveCase(document, "fuzz.json");
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  try {
    load(static_cast<char>(data[0]), std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  } catch (const granudamp::CaseError&) {
    // refused, with its reasons: what bad input must do
  }
  return 0;
}
