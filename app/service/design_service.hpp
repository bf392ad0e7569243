#pragma once
// The service of `granudamp design`: the search into a directory, design.json rewritten after
// every design evaluated (a kill keeps what is finished), then the page.
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "design_plan.hpp"

namespace granudamp {

struct DesignRecord {
  DesignOutcome outcome;
  nlohmann::json report;  // design.json's content
  std::string reportPath;
};

// A loaded design into options.outDir (prepared); `afterEach` sees the outcome after every
// evaluation, design.json then holding it. Throws RunStopped after a stop signal, design.json
// holding the designs done.
DesignRecord runDesignInto(const DesignPlan& plan, const StudyOptions& options,
                           const std::function<void(const DesignOutcome&)>& afterEach);

}  // namespace granudamp
