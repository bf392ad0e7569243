#include "case_document.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "case_schema.hpp"
#include "material_library.hpp"
#include "validator.hpp"

namespace granudamp {

using nlohmann::json;

json* locateKey(json& document, const std::string& dotted, bool create) {
  json* node = &document;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = dotted.find('.', start);
    const std::string key =
        dotted.substr(start, dot == std::string::npos ? dotted.npos : dot - start);
    if (!node->is_object()) {
      if (!create) return nullptr;
      *node = json::object();
    }
    if (!node->contains(key)) {
      if (!create) return nullptr;
    }
    node = &(*node)[key];
    if (dot == std::string::npos) return node;
    start = dot + 1;
  }
}

json readJsonFile(const std::string& path) {
  std::error_code error;
  if (std::filesystem::exists(path, error) && !std::filesystem::is_regular_file(path, error)) {
    throw CaseError({path + ": not a regular file"});
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CaseError({path + ": cannot open the file for reading"});
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    // Line and column of the byte where parsing stopped.
    std::size_t line = 1, column = 1;
    const std::size_t stop = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
    for (std::size_t i = 0; i < stop; ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    std::string reason = e.what();
    const std::size_t colon = reason.find(": ", reason.find("column"));
    if (colon != std::string::npos) reason = reason.substr(colon + 2);
    throw CaseError({path + ":" + std::to_string(line) + ":" + std::to_string(column) +
                     ": JSON syntax error: " + reason});
  } catch (const json::out_of_range& e) {  // e.g. 1e999: not a finite double
    std::string reason = e.what();
    reason = reason.substr(reason.find(']') + 2);
    throw CaseError({path + ": JSON number out of range: " + reason});
  }
}

const char* alternativeKey(const std::string& path) {
  const KeySpec* k = findKey(path);
  return k && !k->alternative.empty() ? k->alternative.c_str() : nullptr;
}

namespace {

void eraseKey(json& document, const std::string& path) {
  const std::size_t dot = path.rfind('.');
  json* parent =
      dot == std::string::npos ? &document : locateKey(document, path.substr(0, dot), false);
  if (parent && parent->is_object()) {
    parent->erase(dot == std::string::npos ? path : path.substr(dot + 1));
  }
}

}  // namespace

void setCaseValue(json& document, const std::string& path, const json& value,
                  const std::string& where) {
  if (!findKey(path)) {
    const std::size_t dot = path.rfind('.');
    const std::string section = dot == std::string::npos ? "" : path.substr(0, dot);
    const std::string key = dot == std::string::npos ? path : path.substr(dot + 1);
    const std::string hint = caseSchema().isSection(path)
                                 ? "is a section; set one of its keys"
                                 : "unknown key; " + caseSchema().unknownKeyHint(key, section);
    throw CaseError({where + "'" + path + "' " + hint});
  }
  // A material sub-key on a named (or default) material starts from the library entry.
  for (const std::string base : {"cavity.material", "particles.material"}) {
    if (path.rfind(base + ".", 0) != 0) continue;
    json* current = locateKey(document, base, false);
    const json name = current ? *current : findKey(base)->fallback;
    if (!name.is_string()) continue;
    if (const auto m = findMaterial(name.get<std::string>())) {
      *locateKey(document, base, true) = json{{"density", m->density},
                                              {"youngs_modulus", m->youngsModulus},
                                              {"poisson_ratio", m->poissonRatio}};
    }
  }
  // Setting one of a pair of alternatives replaces the other.
  if (const char* other = alternativeKey(path)) eraseKey(document, other);
  if (value.is_null()) {  // null: back to the default
    eraseKey(document, path);
    return;
  }
  *locateKey(document, path, true) = value;
}

std::pair<std::string, json> parseAssignment(const std::string& assignment,
                                             const std::string& where) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) throw CaseError({where + "expected PATH=VALUE"});
  // Case files pass the JSON parser's UTF-8 check; --set arrives from the shell as raw bytes,
  // and a bare word is kept as it is: check it here, or writing the case out would fail.
  try {
    (void)json(assignment).dump();
  } catch (const json::type_error&) {
    throw CaseError({where + "not valid UTF-8"});
  }
  const std::string text = assignment.substr(eq + 1);
  json value;
  try {
    value = json::parse(text);
  } catch (const json::parse_error&) {
    value = text;  // a bare word such as lead or auto
  } catch (const json::out_of_range&) {
    throw CaseError({where + "the value is not a finite number"});
  }
  return {assignment.substr(0, eq), value};
}

void applyOverride(json& document, const std::string& assignment, const std::string& source) {
  const std::string where = source + ": --set " + assignment + ": ";
  const auto [path, value] = parseAssignment(assignment, where);
  setCaseValue(document, path, value, where);
}

}  // namespace granudamp
