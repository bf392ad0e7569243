#pragma once
// The drive's keys (excitation.*, primary.initial_*): read into the scene and checked against
// the mode, the signal and the rest of the case (docs/excitations.md).
#include <nlohmann/json.hpp>

#include "case_loader.hpp"
#include "case_reader.hpp"
#include "validator.hpp"

namespace granudamp {

// The mode, axis, signal and their numbers; a key the mode has no use for is an error (a
// force amplitude given to a base drive), as is a free decay released from rest.
void readExcitation(const nlohmann::json& document, const CaseReader& r, Scene& s, Validator& v);

// Once the time step, the window and the time series are known: a random band inside the
// spectra's reach (below the time series' Nyquist frequency, above a segment's resolution,
// segments that fit in the window), and a vertical cavity tall enough for its bed to settle.
void checkExcitation(const LoadedCase& out, Validator& v);

}  // namespace granudamp
