#pragma once
// The study reader's curves (study_loader): named and by grid, checked against the sweep, and
// every point's case resolved; with the pieces of reading that both files use.
#include <nlohmann/json.hpp>
#include <string>

#include "study_loader.hpp"
#include "validator.hpp"

namespace granudamp {

// The member `key` of an object, or nullptr (also when `object` is none).
const nlohmann::json* memberOf(const nlohmann::json& object, const char* key);
// A {dotted case path: value} object, each path a case key; `at` is its JSON pointer.
nlohmann::json caseSettings(const nlohmann::json& settings, const std::string& at, Validator& v);
// A dotted case path, named at the JSON pointer `at`.
void checkCaseKey(const nlohmann::json& key, const std::string& at, Validator& v);

// Named variants: [{label, set}].
void readCurves(const nlohmann::json& document, StudyPlan& plan, Validator& v);
// Every combination of the grid's values, after the named curves.
void readGrid(const nlohmann::json& document, StudyPlan& plan, Validator& v);
// A characterization: the base case's cavity prescribed (its structure plays no part), and
// its levels: `accelerations` (Gamma = a w^2 / g, one curve each) or curves that set
// excitation.amplitude; `accelerations` in any other study is refused.
void readCharacterization(const nlohmann::json& document, StudyPlan& plan, Validator& v);
// m/s^2, a case document's gravity (the schema's default when it has none).
double gravityOf(const nlohmann::json& document);
// Labels differ. Swept keys belong to the sweep: a --set on one of them (or on its family)
// would be silently lost, and curves must not set the keys the sweep sets itself.
void checkCurvesAgainstSweep(const nlohmann::json& caseOverrides, const StudyPlan& plan,
                             Validator& v);
// Every point's case must resolve before anything runs: each curve at each x and at the
// ends of the frequency search; the first problem of a curve, and how many more points fail.
void checkEveryPoint(const StudyPlan& plan, Validator& v);

}  // namespace granudamp
