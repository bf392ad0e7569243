#pragma once
// index.html of `granudamp reproduce`: each figure of the paper that DIR holds, with the
// paper's caption, our parameters, fidelity and wall time, our images, and the paper's
// findings checked against our numbers. Offline: images beside the page, no external
// scripts; a small inline script records whether every image loaded and whether anything
// overflows the page (data-images-loaded, data-overflow on <body>), for browser tests.
#include <string>
#include <vector>

#include "claims.hpp"

namespace granudamp {

// The paper's figures that reproduce knows, in the paper's order.
struct PaperFigure {
  const char* name;     // "fig7"
  const char* caption;  // the paper's caption
  bool study;           // a parameter study (else a run with frames: Figure 6)
};
const std::vector<PaperFigure>& paperFigures();

// What DIR holds: DIR/NAME/report.json (studies), DIR/NAME/result.json and
// DIR/NAME/trajectory.json (Figure 6). Missing figures are skipped.
ReproductionData readReproduction(const std::string& dir);

// Writes DIR/index.html from what DIR holds (`data`, read from DIR) and the findings;
// returns its path.
std::string writeReproductionPage(const std::string& dir, const ReproductionData& data,
                                  const std::vector<ClaimCheck>& claims);

// Writes DIR/report.json: the points and curves of every study DIR holds, each with its
// `figure` and PNG paths relative to DIR, the findings, and each figure's own report.
std::string writeReproductionReport(const std::string& dir, const ReproductionData& data,
                                    const std::vector<ClaimCheck>& claims);

}  // namespace granudamp
