#pragma once
// What a run of the drives beyond the paper's shaker adds to its directory: a free decay's
// peaks and damping against amplitude, a random drive's spectra and transfer function, each
// in result.json, as CSV and as a plot (docs/excitations.md).
#include <nlohmann/json.hpp>
#include <string>

#include "case_loader.hpp"
#include "simulation.hpp"

namespace granudamp {

// result.json's "decay" of a free decay (null otherwise).
nlohmann::json decayJson(const RunResult& result, const LoadedCase& loaded);
// result.json's "random" of a random drive (null otherwise).
nlohmann::json randomJson(const RunResult& result, const LoadedCase& loaded);

// DIR/decay.csv and decay.png, DIR/spectra.csv, spectra.png and transfer.png, where the run
// has them. The CSVs are written first: a missing gnuplot throws PlotError after them.
void writeDriveFiles(const RunResult& result, const LoadedCase& loaded, const std::string& dir);

}  // namespace granudamp
