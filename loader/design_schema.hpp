#pragma once
// Every key of a design file, the case keys a design may vary and the members of one
// variable: the design's counterpart of case_schema and study_schema, checked by the same
// Validator. What the keys mean: docs/design.md.
#include <string>

#include "schema.hpp"

namespace granudamp {

const Schema& designSchema();
// The case keys a design may vary (issue 17): the cavity, the particles' amount, size, material.
const Schema& designVariableSchema();
// Why a key is no design variable: the nearest one, or all of them.
std::string unknownVariableHint(const std::string& key);
// The members of one variable: {from, to} or {levels}.
const Schema& designRangeSchema();

}  // namespace granudamp
